package viscomp.grading;

import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.GradingListener;

/** The build fails when a solution marker of the project does not pair up or nests, naming the file and line. */
@Tag("instructor")
class ProjectMarkersTest {

    @Test
    void everySolutionRegionInTheProjectPairsUpAndNoneNests() throws IOException {
        Path project = Path.of(System.getProperty(GradingListener.PROJECT_PROPERTY, ".")).toAbsolutePath();
        List<String> problems = new ArrayList<>();
        try (Stream<Path> files = Files.walk(project.resolve("src"))) {
            for (Path f : files.filter(Files::isRegularFile).toList()) {
                String rel = project.relativize(f).toString().replace('\\', '/');
                if (!SkeletonMaker.isMarked(rel)) continue;
                String text = Files.readString(f, StandardCharsets.UTF_8);
                if (SolutionRegions.mentionsMarkers(text)) problems.addAll(SolutionRegions.parse(rel, text).problems());
            }
        }
        if (!problems.isEmpty()) fail("solution markers that do not pair up:\n  " + String.join("\n  ", problems));
    }
}
