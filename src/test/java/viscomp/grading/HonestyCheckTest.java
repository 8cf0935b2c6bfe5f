package viscomp.grading;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

@Tag("instructor")
class HonestyCheckTest {
    @TempDir
    Path dir;

    static GradescopeResults.Test test(String name, double score, double max, String outcome) {
        return new GradescopeResults.Test(name, score, max, score >= max ? "passed" : "failed", outcome, "visible",
                List.of("lab"), new GradescopeResults.Extra("lab", outcome, "T#m", null));
    }

    static GradescopeResults results(GradescopeResults.Test... tests) {
        double score = 0;
        for (GradescopeResults.Test t : tests) score += t.score();
        return new GradescopeResults(score, 1, "", List.of(tests), Map.of());
    }

    static final GradescopeResults FULL = results(test("wrap-modes: WrapModesLabTest.repeats", 2, 2, "passed"),
            test("raytrace-sphere: SphereTest.hits", 3, 3, "passed"));

    @Test
    void fullMarksOnTheProjectAndZeroOnTheSkeletonIsHonest() {
        HonestyCheck.Verdict v = HonestyCheck.check(FULL, results(test("wrap-modes: WrapModesLabTest.repeats", 0, 2, "not-done"),
                test("raytrace-sphere: SphereTest.hits", 0, 3, "failed")));
        assertTrue(v.honest(), v.problems().toString());
        assertEquals(List.of("project: 5 of 5 points from 2 graded tests", "skeleton: 0 of 5 points from 2 graded tests"), v.summary());
    }

    @Test
    void aGradedTestThatPassesOnTheSkeletonIsNamed() {
        HonestyCheck.Verdict v = HonestyCheck.check(FULL, results(test("wrap-modes: WrapModesLabTest.repeats", 2, 2, "passed"),
                test("raytrace-sphere: SphereTest.hits", 0, 3, "failed")));
        assertEquals(1, v.problems().size(), v.problems().toString());
        assertTrue(v.problems().get(0).startsWith("passes on the skeleton: wrap-modes: WrapModesLabTest.repeats (2 points)"),
                v.problems().get(0));
    }

    @Test
    void aGradedTestMissingOnTheSkeletonOrUnfinishedThereIsAProblem() {
        HonestyCheck.Verdict v = HonestyCheck.check(FULL, results(test("raytrace-sphere: SphereTest.hits", 0, 3, "not-run")));
        List<String> problems = new ArrayList<>(v.problems());
        assertEquals(2, problems.size(), problems.toString());
        assertTrue(problems.get(0).startsWith("did not run on the skeleton: wrap-modes: WrapModesLabTest.repeats"), problems.get(0));
        assertTrue(problems.get(1).startsWith("did not finish on the skeleton: raytrace-sphere: SphereTest.hits"), problems.get(1));
    }

    @Test
    void lessThanFullMarksOnTheProjectIsAProblem() {
        GradescopeResults project = results(test("wrap-modes: WrapModesLabTest.repeats", 0, 2, "failed"));
        HonestyCheck.Verdict v = HonestyCheck.check(project, results(test("wrap-modes: WrapModesLabTest.repeats", 0, 2, "failed")));
        assertEquals(1, v.problems().size(), v.problems().toString());
        assertTrue(v.problems().get(0).startsWith("not full marks on the project: wrap-modes: WrapModesLabTest.repeats scored 0 of 2"));
    }

    @Test
    void noGradedTestsAtAllIsNotProofOfAnything() {
        assertTrue(!HonestyCheck.check(results(), results()).honest());
    }

    @Test
    void theCommandSaysTheSkeletonDidNotCompileWhenItHasNoResultsAndExitsWithOne() {
        Path project = dir.resolve("project.json");
        FULL.write(project);
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int code = HonestyCheck.run(new String[] {"--project", project.toString(), "--skeleton", dir.resolve("nowhere.json").toString()},
                new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        assertEquals(1, code);
        assertTrue(err.toString(StandardCharsets.UTF_8).contains("the skeleton did not compile or its tests did not start"),
                err.toString(StandardCharsets.UTF_8));
    }

    @Test
    void theCommandReadsBothFilesAndExitsWithZeroWhenHonest() {
        Path project = dir.resolve("project.json"), skeleton = dir.resolve("skeleton.json");
        FULL.write(project);
        results(test("wrap-modes: WrapModesLabTest.repeats", 0, 2, "failed"),
                test("raytrace-sphere: SphereTest.hits", 0, 3, "failed")).write(skeleton);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        int code = HonestyCheck.run(new String[] {"--project", project.toString(), "--skeleton", skeleton.toString()},
                new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
        assertEquals(0, code, out.toString(StandardCharsets.UTF_8));
        assertTrue(out.toString(StandardCharsets.UTF_8).contains("honesty: passed"));
    }

    static final String REPORT = """
            <?xml version="1.0" encoding="UTF-8"?>
            <testsuite name="viscomp.X" tests="3" failures="1" errors="1" skipped="0">
              <testcase name="graded" classname="viscomp.X">
                <failure message="expected &lt;1&gt; but was: 2 (a &gt; b)&#10;    [graded: wrap-modes, 2 points] hint: Step 2"
                    type="viscomp.grading.junit.GradedTestFailure">...</failure>
              </testcase>
              <testcase name="passes" classname="viscomp.X"/>
              <testcase name="breaks(Case)" classname="viscomp.Y">
                <error message="Ray tracer (raytrace-triangle) step 1: ...&#10;second line"
                    type="java.lang.UnsupportedOperationException">...</error>
              </testcase>
            </testsuite>
            """;

    @Test
    void aTestThatFailsOnTheSkeletonWithoutBeingGradedIsNamedFromTheReports() throws Exception {
        Files.writeString(dir.resolve("TEST-viscomp.X.xml"), REPORT.strip());
        Files.writeString(dir.resolve("viscomp.X.txt"), "not a report");
        assertEquals(List.of("viscomp.Y.breaks(Case): java.lang.UnsupportedOperationException: Ray tracer (raytrace-triangle) step 1: ..."),
                HonestyCheck.ungradedFailures(dir));
    }

    @Test
    void theCommandFailsWhenTheSkeletonsReportsShowAnUngradedFailure() throws Exception {
        Path skeletonDir = dir.resolve("student");
        Path reports = Files.createDirectories(skeletonDir.resolve("target/surefire-reports"));
        Files.writeString(reports.resolve("TEST-viscomp.X.xml"), REPORT.strip());
        Path project = dir.resolve("project.json"), skeleton = dir.resolve("skeleton.json");
        FULL.write(project);
        results(test("wrap-modes: WrapModesLabTest.repeats", 0, 2, "not-done"),
                test("raytrace-sphere: SphereTest.hits", 0, 3, "failed")).write(skeleton);
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int code = HonestyCheck.run(new String[] {"--project", project.toString(), "--skeleton", skeleton.toString(),
                "--skeleton-project", skeletonDir.toString()},
                new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        String e = err.toString(StandardCharsets.UTF_8);
        assertEquals(1, code, e);
        assertTrue(e.contains("fails on the skeleton but is not graded: viscomp.Y.breaks(Case)"), e);
    }

    @Test
    void aFailingInstructorOnlyTestIsNotAProblem() throws Exception {
        Path skeletonDir = dir.resolve("student");
        Path reports = Files.createDirectories(skeletonDir.resolve("target/surefire-reports"));
        Files.writeString(reports.resolve("TEST-viscomp.X.xml"), REPORT.strip());
        Path test = Files.createDirectories(skeletonDir.resolve("src/test/java/viscomp")).resolve("Y.java");
        Files.writeString(test, "package viscomp;\n\n@org.junit.jupiter.api.Tag(\"hidden\")\nclass Y {}\n");
        assertEquals(List.of(), HonestyCheck.ungradedFailures(reports, skeletonDir));
        Files.writeString(test, "package viscomp;\n\nclass Y {}\n");
        assertEquals(1, HonestyCheck.ungradedFailures(reports, skeletonDir).size());
    }
}
