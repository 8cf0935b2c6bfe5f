package viscomp.grading;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Collectors;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.grading.PointsTable.GradedTest;

/** The autograder's intake of a submission and its score from Surefire's reports (docs/instructor/autograder.md). */
@Tag("instructor")
class AutograderTest {
    @TempDir
    Path dir;

    static final List<String> MANIFEST = List.of("src/main/java/demo/geometry/Sphere.java", "src/main/java/demo/texture/WrapLab.java",
            "src/main/resources/shaders/wrap/quad.frag", "src/main/resources/shaders/shade/quad.frag");
    static final Set<String> PROJECT = Set.of("pom.xml", "src/test/java/demo/texture/WrapLabTest.java", "src/main/java/demo/Main.java",
            MANIFEST.get(0), MANIFEST.get(1), MANIFEST.get(2), MANIFEST.get(3));

    private Path write(String file, String text) throws IOException {
        Path p = dir.resolve("submission").resolve(file);
        Files.createDirectories(p.getParent());
        Files.writeString(p, text);
        return p;
    }

    private SubmissionIntake.Result take() throws IOException {
        Path project = dir.resolve("project");
        for (String f : PROJECT) {
            Files.createDirectories(project.resolve(f).getParent());
            Files.writeString(project.resolve(f), "pristine");
        }
        return SubmissionIntake.take(dir.resolve("submission"), MANIFEST, PROJECT, project);
    }

    private static Map<String, String> taken(SubmissionIntake.Result r) {
        return r.taken().stream().collect(Collectors.toMap(SubmissionIntake.Taken::submitted, SubmissionIntake.Taken::file));
    }

    private static Map<String, String> ignored(SubmissionIntake.Result r) {
        return r.ignored().stream().collect(Collectors.toMap(SubmissionIntake.Ignored::submitted, SubmissionIntake.Ignored::why));
    }

    @Test
    void aProjectFolderInsideAFolderGivesItsStudentFilesAndNothingElse() throws IOException {
        write("mine/src/main/java/demo/geometry/Sphere.java", "package demo.geometry; class Sphere {}");
        write("mine/src/main/resources/shaders/wrap/quad.frag", "void main() {}");
        write("mine/src/test/java/demo/texture/WrapLabTest.java", "class WrapLabTest {}");
        write("mine/pom.xml", "<project/>");
        write("mine/target/classes/x.class", "x");
        SubmissionIntake.Result r = take();
        assertEquals(
                Map.of("mine/src/main/java/demo/geometry/Sphere.java", MANIFEST.get(0), "mine/src/main/resources/shaders/wrap/quad.frag",
                        MANIFEST.get(2)),
                taken(r));
        assertEquals("package demo.geometry; class Sphere {}", Files.readString(dir.resolve("project").resolve(MANIFEST.get(0))));
        assertEquals("pristine", Files.readString(dir.resolve("project/src/test/java/demo/texture/WrapLabTest.java")));
        Map<String, String> ignored = ignored(r);
        assertTrue(ignored.get("mine/src/test/java/demo/texture/WrapLabTest.java").startsWith("a test"), ignored.toString());
        assertTrue(ignored.get("mine/pom.xml").startsWith("the build"), ignored.toString());
        assertTrue(ignored.containsKey("mine/target/"), ignored.toString());
    }

    @Test
    void javaFilesAloneAreFoundByTheirPackageAndAnAmbiguousShaderIsRefused() throws IOException {
        write("WrapLab.java", "// mine\npackage demo.texture;\nclass WrapLab {}");
        write("Sphere.java", "package demo.other;\nclass Sphere {}"); // a package no student file has: by its name alone
        write("quad.frag", "void main() {}");
        write("notes.txt", "hello");
        SubmissionIntake.Result r = take();
        assertEquals(Map.of("WrapLab.java", MANIFEST.get(1), "Sphere.java", MANIFEST.get(0)), taken(r));
        Map<String, String> ignored = ignored(r);
        assertTrue(ignored.get("quad.frag").contains("several"), ignored.toString());
        assertTrue(ignored.get("notes.txt").startsWith("not a file of the project"), ignored.toString());
        String page = r.text(MANIFEST.size());
        assertTrue(page.contains("WrapLab.java  ->  src/main/java/demo/texture/WrapLab.java"), page);
        assertTrue(page.contains("quad.frag"), page);
    }

    @Test
    void symbolicLinksLargeFilesAndSecondCopiesAreNotTaken() throws IOException {
        Path outside = Files.writeString(dir.resolve("secret.txt"), "secret");
        Files.createDirectories(dir.resolve("submission/src/main/java/demo/geometry"));
        Files.createSymbolicLink(dir.resolve("submission/src/main/java/demo/geometry/Sphere.java"), outside);
        write("src/main/java/demo/texture/WrapLab.java", "x".repeat(SubmissionIntake.MAX_BYTES + 1));
        write("src/main/resources/shaders/shade/quad.frag", "full path");
        write("copy/shaders/shade/quad.frag", "second copy");
        SubmissionIntake.Result r = take();
        assertEquals(Map.of("src/main/resources/shaders/shade/quad.frag", MANIFEST.get(3)), taken(r));
        Map<String, String> ignored = ignored(r);
        assertTrue(ignored.get("src/main/java/demo/geometry/Sphere.java").contains("symbolic link"), ignored.toString());
        assertTrue(ignored.get("src/main/java/demo/texture/WrapLab.java").contains("larger"), ignored.toString());
        assertTrue(ignored.get("copy/shaders/shade/quad.frag").startsWith("another copy"), ignored.toString());
        assertEquals("pristine", Files.readString(dir.resolve("project").resolve(MANIFEST.get(0))));
    }

    // ---- the score -------------------------------------------------------------------------------------------------

    static final List<GradedTest> CATALOG = List.of(new GradedTest("wrap", 2, "Step 1: the wrap", "demo.WrapLabTest", "repeat", false),
            new GradedTest("wrap", 3, "Step 2: the border", "demo.WrapLabTest", "border", false),
            new GradedTest("sphere", 1, "Step 1: the roots", "demo.SphereTest", "roots", true),
            new GradedTest("sphere", 2, "Step 2: the cases", "demo.SphereTest", "cases", false));

    private Path report(String className, String cases) throws IOException {
        Path reports = Files.createDirectories(dir.resolve("reports"));
        Files.writeString(reports.resolve("TEST-" + className + ".xml"), "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\""
                + className + "\">" + cases + "</testsuite>", StandardCharsets.UTF_8);
        return reports;
    }

    @Test
    void pointsComeFromTheReportsOnlyAndATestWithoutAReportDidNotRun() throws IOException {
        report("demo.WrapLabTest", "<testcase name=\"repeat(GlThread)\" classname=\"demo.WrapLabTest\"/>"
                + "<testcase name=\"border(GlThread)\" classname=\"demo.WrapLabTest\"><failure message=\"expected red\"/></testcase>");
        Path reports = report("demo.SphereTest", "<testcase name=\"cases(double)[1]\" classname=\"demo.SphereTest\"/>"
                + "<testcase name=\"cases(double)[2]\" classname=\"demo.SphereTest\"><skipped/></testcase>");
        // The test JVM's own file claims everything passed: it gives words only, never points.
        GradescopeResults forged = new GradescopeResults(1000, 0, "", List.of(new GradescopeResults.Test("wrap: WrapLabTest.border", 3, 3,
                "passed", "passed", "visible", List.of(), null)), null);
        GradescopeResults r = AutograderScore.score(CATALOG, Set.of(), AutograderScore.readReports(List.of(reports)), forged, "notes\n", 5);
        assertEquals(2, r.score());
        Map<String, GradescopeResults.Test> byName = r.tests().stream().collect(Collectors.toMap(GradescopeResults.Test::name, t -> t));
        assertEquals(2, byName.get("wrap: WrapLabTest.repeat").score());
        GradescopeResults.Test border = byName.get("wrap: WrapLabTest.border");
        assertEquals(0, border.score());
        assertTrue(border.output().contains("expected red") && border.output().contains("hint: Step 2: the border"), border.output());
        GradescopeResults.Test roots = byName.get("sphere: SphereTest.roots");
        assertTrue(roots.output().startsWith("DID NOT RUN"), roots.output());
        assertEquals("after_due_date", roots.visibility());
        assertEquals(0, byName.get("sphere: SphereTest.cases").score(), "a container with a skipped case");
        assertTrue(r.output().contains("wrap                   2 of 5"), r.output());
        assertEquals(Set.of("demo.SphereTest"),
                AutograderScore.classesWithoutReports(CATALOG, Set.of(), List.of(dir.resolve("none"))).stream()
                        .filter(c -> c.equals("demo.SphereTest")).collect(Collectors.toSet()));
        assertEquals(Set.of(), AutograderScore.classesWithoutReports(CATALOG, Set.of(), List.of(reports)));
    }

    @Test
    void aLabSubsetScoresOnlyItsLabs() throws IOException {
        Path reports = report("demo.SphereTest", "<testcase name=\"roots\" classname=\"demo.SphereTest\"/>");
        GradescopeResults r = AutograderScore.score(CATALOG, Set.of("sphere"), AutograderScore.readReports(List.of(reports)), null, "", 1);
        assertEquals(2, r.tests().size());
        assertEquals(1, r.score());
        assertEquals(3, r.maxScore());
    }

    @Test
    void aSubmissionThatDoesNotCompileGetsItsErrorsAndZero() {
        String log = String.join("\n", "[INFO] Compiling 3 source files", "[ERROR] COMPILATION ERROR : ",
                "[ERROR] " + dir + "/src/main/java/demo/Sphere.java:[12,9] cannot find symbol", "  symbol:   variable rr",
                "  location: class demo.Sphere", "[ERROR] Failed to execute goal");
        List<String> errors = Autograder.compilerErrors(log, dir);
        assertEquals(List
                .of("src/main/java/demo/Sphere.java:12:9: cannot find symbol\n    symbol:   variable rr\n    location: class demo.Sphere"),
                errors);
        GradescopeResults r = AutograderScore.compileFailed(CATALOG, Set.of(), errors, "", 3);
        assertEquals(0, r.score());
        assertEquals(8, r.maxScore());
        assertTrue(
                r.output().startsWith("0 of 8 points") && r.output().contains("did not compile") && r.output().contains("Sphere.java:12:9"),
                r.output());
        assertTrue(r.tests().stream().allMatch(t -> t.output().startsWith("DID NOT COMPILE")));
    }

    @Test
    void theCheckNamesALabWithPointsItShouldNotHave() {
        GradescopeResults r = AutograderScore.score(CATALOG, Set.of(),
                List.of(new AutograderScore.Case("demo.SphereTest", "roots", true, null)),
                null, "", 1);
        assertEquals(List.of(), Autograder.check(r, CATALOG, Set.of("sphere-none"), Set.of("wrap", "sphere")).stream()
                .filter(p -> !p.startsWith("sphere scored")).toList());
        assertFalse(Autograder.check(r, CATALOG, Set.of(), Set.of("wrap", "sphere")).isEmpty());
        assertFalse(Autograder.check(r, CATALOG, Set.of("all"), Set.of("wrap", "sphere")).isEmpty());
        assertNotNull(AutograderScore.visibility(CATALOG.get(0)));
    }
}
