package viscomp.grading;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.apache.commons.compress.archivers.zip.ZipArchiveEntry;
import org.apache.commons.compress.archivers.zip.ZipFile;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.grading.junit.GradingListener;

/** This project's autograder bundle: its manifest is every file with a solution region, and the zip is Gradescope's layout. */
@Tag("instructor")
class AutograderBundleTest {
    static final Path PROJECT = Path.of(System.getProperty(GradingListener.PROJECT_PROPERTY, ".")).toAbsolutePath();

    @TempDir
    Path dir;

    /** Every main file (Java or GLSL) with a line "// BEGIN SOLUTION", found without the grading kit's parser. */
    static List<String> filesWithRegions() throws IOException {
        List<String> files = new ArrayList<>();
        try (Stream<Path> walk = Files.walk(PROJECT.resolve("src/main"))) {
            for (Path f : walk.filter(Files::isRegularFile).sorted().toList()) {
                String name = f.getFileName().toString();
                if (!name.matches(".*\\.(java|vert|frag|geom|comp|tesc|tese|glsl)")) continue;
                if (Files.readAllLines(f, StandardCharsets.UTF_8).stream().anyMatch(l -> l.strip().equals("// BEGIN SOLUTION"))) {
                    files.add(PROJECT.relativize(f).toString().replace('\\', '/'));
                }
            }
        }
        return files;
    }

    @Test
    void theManifestIsEveryFileWithASolutionRegionShadersIncluded() throws IOException {
        List<String> manifest = AutograderBundle.studentFiles(PROJECT);
        assertEquals(filesWithRegions(), manifest);
        assertTrue(manifest.stream().anyMatch(f -> f.endsWith(".frag")), manifest.toString());
        assertTrue(manifest.contains("src/main/java/viscomp/texture/TextureObjectLab.java"), manifest.toString());
    }

    /** A lab sheet that names a file the project does not have is telling students to add it: it belongs in ADDED_FILES. */
    @Test
    void everySourceFileALabSheetNamesIsInTheProjectOrInTheManifest() throws IOException {
        Pattern path = Pattern.compile("(src/main/[\\w/.-]+\\.(?:java|vert|frag|geom|glsl))");
        List<String> missing = new ArrayList<>();
        try (Stream<Path> sheets = Files.list(PROJECT.resolve("labs"))) {
            for (Path sheet : sheets.filter(p -> p.toString().endsWith(".md")).sorted().toList()) {
                Matcher m = path.matcher(Files.readString(sheet));
                while (m.find()) {
                    if (!Files.exists(PROJECT.resolve(m.group(1))) && !AutograderBundle.ADDED_FILES.contains(m.group(1))) {
                        missing.add(sheet.getFileName() + ": " + m.group(1));
                    }
                }
            }
        }
        assertEquals(List.of(), missing);
    }

    @Test
    void theZipHasTheScriptsAtItsRootExecutableThePristineProjectAndTheManifest() throws IOException {
        AutograderBundle.Report report = AutograderBundle.make(PROJECT, dir.resolve("out"));
        Map<String, ZipArchiveEntry> entries = new HashMap<>();
        try (ZipFile zip = ZipFile.builder().setPath(report.zip()).get()) {
            zip.getEntries().asIterator().forEachRemaining(e -> entries.put(e.getName(), e));
            for (String script : AutograderBundle.SCRIPTS) {
                assertTrue(entries.containsKey(script), script);
                assertEquals(0755, entries.get(script).getUnixMode() & 0777, script);
            }
            assertEquals(new String(zip.getInputStream(entries.get(AutograderBundle.MANIFEST)).readAllBytes(), StandardCharsets.UTF_8),
                    String.join("\n", AutograderBundle.studentFiles(PROJECT)) + "\n");
        }
        assertTrue(entries.containsKey("project/pom.xml"));
        // The hidden tests are in it; the instructor-only ones and the solutions are not.
        assertTrue(entries.containsKey("project/src/test/java/viscomp/raytrace/stress/RefractionProperties.java"));
        assertFalse(entries.containsKey("project/src/test/java/viscomp/grading/AutograderBundleTest.java"));
        assertFalse(entries.keySet().stream().anyMatch(e -> e.startsWith("project/docs/instructor/")));
        String lab = Files.readString(report.unpacked().resolve("project/src/main/java/viscomp/texture/TextureObjectLab.java"));
        assertFalse(lab.contains("// BEGIN SOLUTION"), "the pristine project is the skeleton: a file not uploaded scores nothing");
        assertEquals(entries.size(), report.files());
        assertTrue(Files.isExecutable(report.unpacked().resolve("run_autograder")));
    }
}
