package viscomp.grading;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.BadInputException;
import viscomp.cli.Main;

/** The skeleton maker on a small made-up project (no git: the file walk). */
@Tag("instructor")
class SkeletonMakerTest {
    @TempDir
    Path dir;

    Path project;

    static final String LAB = String.join("\n",
            "package demo;",
            "class DemoLab {",
            "    int answer() {",
            "        // BEGIN SOLUTION",
            "        // STUB: throw new UnsupportedOperationException(\"Lab 9 (demo) step 1: compute the answer\");",
            "        return 42;",
            "        // END SOLUTION",
            "    }",
            "    int other() {",
            "        // BEGIN SOLUTION",
            "        // STUB: return 0;",
            "        return 7;",
            "        // END SOLUTION",
            "    }",
            "}", "");
    static final String FRAG = String.join("\n",
            "#version 330 core",
            "out vec4 fColor;",
            "void main()",
            "{",
            "    // BEGIN SOLUTION",
            "    // STUB: fColor = vec4(1.0, 0.0, 1.0, 1.0); // Lab 9 (demo) step 2: the colour",
            "    fColor = vec4(0.5);",
            "    // END SOLUTION",
            "}", "");
    static final byte[] PNG = {(byte) 0x89, 'P', 'N', 'G', 0, 1, 2, (byte) 0xff};

    @BeforeEach
    void makeProject() throws IOException {
        project = dir.resolve("project");
        write("pom.xml", "<project/>\n");
        write("README.md", "# Demo\n\nThe markers in prose, // BEGIN SOLUTION, are not markers here.\n");
        write("labs/01-demo.md", "# Lab 1\n");
        write("src/main/java/demo/DemoLab.java", LAB);
        write("src/main/resources/shaders/demo/quad.frag", FRAG);
        write("src/test/java/demo/DemoLabTest.java", "package demo;\nclass DemoLabTest { }\n");
        write("src/test/java/demo/InstructorOnlyTest.java",
                "package demo;\n@org.junit.jupiter.api.Tag(\"hidden\")\nclass InstructorOnlyTest { }\n");
        write("src/test/resources/hidden/answers.txt", "42\n");
        write("src/test/java/demo/KitTest.java", "package demo;\n@org.junit.jupiter.api.Tag(\"instructor\")\nclass KitTest { }\n");
        write("docs/instructor/grading.md", "# How the grading works\n");
        write("docs/sampling.md", "# Sampling\n");
        Files.createDirectories(project.resolve("textures"));
        Files.write(project.resolve("textures/tiny.png"), PNG);
        write(".ci/run", "#!/usr/bin/env bash\necho ci\n");
        Files.setPosixFilePermissions(project.resolve(".ci/run"), Set.of(PosixFilePermission.OWNER_READ,
                PosixFilePermission.OWNER_WRITE, PosixFilePermission.OWNER_EXECUTE));
        write("target/classes/demo/DemoLab.class", "compiled");
        write("out/labs/demo.png", "rendered");
    }

    private void write(String file, String text) throws IOException {
        Path p = project.resolve(file);
        Files.createDirectories(p.getParent());
        Files.writeString(p, text, StandardCharsets.UTF_8);
    }

    private SkeletonMaker.Report make(Path out, boolean withHidden, List<String> only) {
        return SkeletonMaker.make(new SkeletonMaker.Options(project, out, withHidden, only));
    }

    @Test
    void solutionRegionsBecomeStubsAndEverythingElseIsCopiedByteForByte() throws IOException {
        Path out = dir.resolve("student");
        SkeletonMaker.Report report = make(out, false, List.of());
        assertEquals(3, report.regions(), "regions replaced");
        assertEquals(2, report.filesWithRegions());

        String lab = Files.readString(out.resolve("src/main/java/demo/DemoLab.java"));
        assertTrue(lab.contains("        throw new UnsupportedOperationException(\"Lab 9 (demo) step 1: compute the answer\");\n"), lab);
        assertTrue(lab.contains("        return 0;\n"), lab);
        assertFalse(lab.contains("42") || lab.contains("return 7") || lab.contains("SOLUTION") || lab.contains("STUB"), lab);
        String frag = Files.readString(out.resolve("src/main/resources/shaders/demo/quad.frag"));
        assertTrue(frag.contains("    fColor = vec4(1.0, 0.0, 1.0, 1.0); // Lab 9 (demo) step 2: the colour\n"), frag);
        assertFalse(frag.contains("vec4(0.5)"), frag);

        for (String same : List.of("pom.xml", "README.md", "labs/01-demo.md", "src/test/java/demo/DemoLabTest.java", "textures/tiny.png",
                ".ci/run")) {
            assertArrayEquals(Files.readAllBytes(project.resolve(same)), Files.readAllBytes(out.resolve(same)), same + " is the same");
        }
        assertTrue(Files.isExecutable(out.resolve(".ci/run")), ".ci/run stays executable");
    }

    @Test
    void instructorOnlyTestsAreLeftOutUnlessAsked() {
        Path out = dir.resolve("student");
        SkeletonMaker.Report report = make(out, false, List.of());
        assertEquals(List.of("src/test/java/demo/InstructorOnlyTest.java", "src/test/resources/hidden/answers.txt"),
                report.hiddenLeftOut());
        assertFalse(Files.exists(out.resolve("src/test/java/demo/InstructorOnlyTest.java")));
        assertFalse(Files.exists(out.resolve("src/test/resources/hidden")));

        Path autograder = dir.resolve("autograder");
        make(autograder, true, List.of());
        assertTrue(Files.exists(autograder.resolve("src/test/java/demo/InstructorOnlyTest.java")));
        assertTrue(Files.exists(autograder.resolve("src/test/resources/hidden/answers.txt")));
    }

    @Test
    void instructorOnlyTestsAndDocsAreInNoSkeletonNotEvenTheAutogradersOne() {
        for (boolean withHidden : List.of(false, true)) {
            Path out = dir.resolve("skeleton-" + withHidden);
            SkeletonMaker.Report report = make(out, withHidden, List.of());
            assertEquals(List.of("docs/instructor/grading.md", "src/test/java/demo/KitTest.java"), report.instructorLeftOut());
            assertFalse(Files.exists(out.resolve("src/test/java/demo/KitTest.java")), "the kit's test");
            assertFalse(Files.exists(out.resolve("docs/instructor")), "docs/instructor/");
            assertTrue(Files.exists(out.resolve("docs/sampling.md")), "the other docs stay");
        }
    }

    @Test
    void theStudentReadmeIsTheSkeletonsReadmeWhenThereIsOne() throws IOException {
        Path plain = dir.resolve("plain");
        assertFalse(make(plain, false, List.of()).studentReadme());
        assertEquals(Files.readString(project.resolve("README.md")), Files.readString(plain.resolve("README.md")));

        write("docs/student/README.md", "# Your labs\n\nmvn test -Dgroups=textured-quad\n");
        Path out = dir.resolve("student");
        SkeletonMaker.Report report = make(out, false, List.of());
        assertTrue(report.studentReadme());
        assertEquals("# Your labs\n\nmvn test -Dgroups=textured-quad\n", Files.readString(out.resolve("README.md")));
        assertFalse(Files.exists(out.resolve("docs/student/README.md")), "one README, at the root");
    }

    @Test
    void buildOutputAndRenderedImagesAreNotCopied() {
        Path out = dir.resolve("student");
        make(out, false, List.of());
        assertFalse(Files.exists(out.resolve("target")), "target/");
        assertFalse(Files.exists(out.resolve("out")), "out/");
    }

    @Test
    void onlyTheChosenRegionIsStubbed() throws IOException {
        Path out = dir.resolve("one-region");
        SkeletonMaker.Report report = make(out, true, List.of("src/main/java/demo/DemoLab.java:10"));
        assertEquals(1, report.regions());
        String lab = Files.readString(out.resolve("src/main/java/demo/DemoLab.java"));
        assertTrue(lab.contains("return 42;") && !lab.contains("return 7;") && lab.contains("        return 0;\n"), lab);
        assertTrue(Files.readString(out.resolve("src/main/resources/shaders/demo/quad.frag")).contains("vec4(0.5)"),
                "regions of other files keep their solution");
    }

    @Test
    void onlyALineWithoutARegionIsBadInput() {
        BadInputException e = assertThrows(BadInputException.class,
                () -> make(dir.resolve("x"), true, List.of("src/main/java/demo/DemoLab.java:3")));
        assertTrue(e.getMessage().contains("src/main/java/demo/DemoLab.java:3"), e.getMessage());
    }

    @Test
    void unpairedMarkersAreBadInputNamingEveryFileAndLineAndNothingIsWritten() throws IOException {
        write("src/main/java/demo/Broken.java", "class Broken {\n// BEGIN SOLUTION\n}\n");
        write("src/main/resources/shaders/demo/broken.vert", "void main() {\n}\n// END SOLUTION\n");
        Path out = dir.resolve("student");
        BadInputException e = assertThrows(BadInputException.class, () -> make(out, false, List.of()));
        assertTrue(e.getMessage().contains("src/main/java/demo/Broken.java:2: BEGIN SOLUTION is never closed"), e.getMessage());
        assertTrue(e.getMessage().contains("src/main/resources/shaders/demo/broken.vert:3: END SOLUTION without a BEGIN"), e.getMessage());
        assertFalse(Files.exists(out), "no partial skeleton");
        try (Stream<Path> left = Files.list(dir)) {
            assertEquals(List.of(project), left.toList(), "no temporary folder left beside --out");
        }
    }

    @Test
    void aHiddenTestClassStillUsedByAVisibleTestIsBadInput() throws IOException {
        write("src/test/java/demo/UsesTheAnswersTest.java", "package demo;\nclass UsesTheAnswersTest { InstructorOnlyTest t; }\n");
        BadInputException e = assertThrows(BadInputException.class, () -> make(dir.resolve("student"), false, List.of()));
        assertTrue(e.getMessage().contains("src/test/java/demo/UsesTheAnswersTest.java: uses InstructorOnlyTest"), e.getMessage());
    }

    @Test
    void anOutputFolderThatIsNotEmptyIsRefused() throws IOException {
        Path out = dir.resolve("student");
        Files.createDirectories(out);
        Files.writeString(out.resolve("mine.txt"), "keep me");
        BadInputException e = assertThrows(BadInputException.class, () -> make(out, false, List.of()));
        assertTrue(e.getMessage().contains("not empty"), e.getMessage());
        assertEquals("keep me", Files.readString(out.resolve("mine.txt")));
    }

    @Test
    void theCommandLineWritesTheSkeletonAndReportsBadMarkersWithExitCodeTwo() throws IOException {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int code = Main.run(new String[] {"skeleton", "--project", project.toString(), "--out", dir.resolve("s1").toString()},
                new PrintWriter(out), new PrintWriter(err));
        assertEquals(0, code, err.toString());
        assertTrue(out.toString().contains("3 solution regions in 2 files"), out.toString());

        write("src/main/java/demo/Broken.java", "class Broken {\n// END SOLUTION\n}\n");
        err = new StringWriter();
        code = Main.run(new String[] {"skeleton", "--project", project.toString(), "--out", dir.resolve("s2").toString()},
                new PrintWriter(new StringWriter()), new PrintWriter(err));
        assertEquals(2, code, "bad input");
        assertTrue(err.toString().contains("src/main/java/demo/Broken.java:2"), err.toString());
    }
}
