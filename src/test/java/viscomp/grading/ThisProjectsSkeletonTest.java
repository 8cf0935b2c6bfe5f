package viscomp.grading;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.grading.junit.GradingListener;

/** The skeleton of this project itself (instructor-only: the skeleton has no solution regions left to strip). */
@Tag("instructor")
class ThisProjectsSkeletonTest {
    @TempDir
    Path dir;

    @Test
    void theSkeletonOfThisProjectChangesOnlyFilesWithSolutionRegions() throws IOException {
        Path self = Path.of(System.getProperty(GradingListener.PROJECT_PROPERTY, ".")).toAbsolutePath();
        Path out = dir.resolve("viscomp-student");
        SkeletonMaker.Report report = SkeletonMaker.make(new SkeletonMaker.Options(self, out, false, List.of()));
        assertTrue(report.regions() > 0, "this project has solution regions");
        assertTrue(Files.isRegularFile(out.resolve("pom.xml")) && Files.isRegularFile(out.resolve("README.md")));
        assertFalse(Files.exists(out.resolve("target")));
        try (Stream<Path> files = Files.walk(out)) {
            for (Path f : files.filter(Files::isRegularFile).toList()) {
                String rel = out.relativize(f).toString();
                // The skeleton's README is the student README (docs/student/README.md), byte for byte.
                String from = rel.equals("README.md") && Files.exists(self.resolve(SkeletonMaker.STUDENT_README))
                        ? SkeletonMaker.STUDENT_README
                        : rel;
                byte[] original = Files.readAllBytes(self.resolve(from));
                String text = new String(original, StandardCharsets.UTF_8);
                boolean marked = SkeletonMaker.isMarked(rel) && !SolutionRegions.parse(rel, text).regions().isEmpty();
                if (!marked) assertArrayEquals(original, Files.readAllBytes(f), rel + " is " + from + " unchanged");
                else assertFalse(Files.readString(f).contains("END SOLUTION"), rel + " has its regions replaced");
            }
        }
    }
}
