package viscomp.grading;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.grading.ConsoleScore.Verdict;

/** The last step of mvn test: the score from results.json, the verdict, and no score from an earlier run. */
@Tag("instructor")
class ConsoleScoreTest {
    @TempDir
    Path dir;

    private Path results(boolean finished, int tests, int failed, GradescopeResults.Test... graded) {
        Map<String, GradescopeResults.Lab> labs = new LinkedHashMap<>();
        double score = 0;
        for (GradescopeResults.Test t : graded) score += t.score();
        if (graded.length > 0) labs.put("raytrace-sphere", new GradescopeResults.Lab(score, 4, graded.length, 1, 4, 7));
        Map<String, Object> extra = new LinkedHashMap<>();
        extra.put("labs", labs);
        List<GradescopeResults.Failure> ungraded = failed == 0
                ? List.of()
                : List.of(new GradescopeResults.Failure("SphereTest.tangent", "a real failure",
                        "in the test, SphereTest.tangent (SphereTest.java:9)"));
        extra.put("run",
                new GradescopeResults.Run(finished, "-Dtest=SphereTest", tests, tests - failed, failed, 0, List.of("raytrace-sphere"),
                        ungraded));
        Path file = dir.resolve("grading/results.json");
        new GradescopeResults(score, 1, "", List.of(graded), extra).write(file);
        return file;
    }

    private static GradescopeResults.Test test(String method, boolean passed) {
        return new GradescopeResults.Test("raytrace-sphere: SphereTest." + method, passed ? 2 : 0, 2,
                passed ? GradescopeResults.PASSED : GradescopeResults.FAILED,
                passed
                        ? "passed: 2 points"
                        : "FAILED (0 of 2 points): the far root\nexpected: 3.0\nseen:     1.0\nwhere: Sphere.hit (Sphere.java:40)\nhint: Step 1: t",
                "visible", List.of("raytrace-sphere"),
                new GradescopeResults.Extra("raytrace-sphere", passed ? "passed" : "failed", "T#m", "Step 1: t"));
    }

    private String print(Path results, long since, Verdict expected) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        Verdict verdict = ConsoleScore.print(results, dir, since, new PrintStream(bytes, true, StandardCharsets.UTF_8));
        String text = bytes.toString(StandardCharsets.UTF_8);
        assertEquals(expected, verdict, text);
        return text;
    }

    @Test
    void aPartialRunEndsWithItsLabsPointsOfTheWholeLabAndTheFailuresBeforeThem() {
        Path file = results(true, 7, 1, test("near", true), test("far", false));
        String text = print(file, 0, Verdict.FAILED);
        assertTrue(
                text.contains("    FAILED  SphereTest.far (2 points)\n        the far root\n        expected: 3.0\n        seen:     1.0\n"
                        + "        where: Sphere.hit (Sphere.java:40)\n        hint: Step 1: t\n"),
                text);
        assertTrue(text.contains("[grading] 2 of 7 points in a partial run (-Dtest=SphereTest)"), text);
        List<String> lines = text.strip().lines().toList();
        assertEquals("  raytrace-sphere  2 of 7 points  2 of 4 tests run, 1 passed", lines.get(lines.size() - 2));
        assertEquals("  total            2 of 7 points", lines.get(lines.size() - 1));
        assertTrue(Files.exists(dir.resolve("grading/report.html")), "the report is written when the run could not: " + text);
    }

    private static GradescopeResults.Test unfinished(String method, String outcome, String message) {
        return new GradescopeResults.Test("raytrace-sphere: SphereTest." + method, 0, 2, GradescopeResults.FAILED,
                outcome.toUpperCase() + " (0 of 2 points): " + message, "visible", List.of("raytrace-sphere"),
                new GradescopeResults.Extra("raytrace-sphere", outcome, "T#m", "Step 2: t"));
    }

    @Test
    void aLabsLineCountsItsTestsThatAreNotDoneYetOrNeedAnotherStep() {
        Path file = results(true, 3, 0, test("near", true), unfinished("far", "not-done", "Ray tracer (raytrace-sphere) step 2: t"),
                unfinished("inside", "needs-step", "needs raytrace-camera step 1 first: ..."));
        List<String> lines = print(file, 0, Verdict.FAILED).strip().lines().toList();
        assertEquals("  raytrace-sphere  2 of 7 points  3 of 4 tests run, 1 passed, 1 not done yet, 1 needs another step first",
                lines.get(lines.size() - 2));
    }

    @Test
    void everyTestPassingIsTheOnlyPass() {
        assertEquals(Verdict.PASSED,
                ConsoleScore.print(results(true, 2, 0, test("near", true)), dir, 0, new PrintStream(new ByteArrayOutputStream())));
        assertEquals(Verdict.FAILED,
                ConsoleScore.print(results(true, 2, 1, test("near", true)), dir, 0, new PrintStream(new ByteArrayOutputStream())),
                "a test that is not graded failed");
        assertEquals(Verdict.FAILED,
                ConsoleScore.print(results(false, 2, 0, test("near", true)), dir, 0, new PrintStream(new ByteArrayOutputStream())),
                "the run did not finish");
    }

    @Test
    void aRunThatSelectsNoTestFailsNamingTheLabs() {
        String text = print(results(true, 0, 0), 0, Verdict.FAILED);
        assertTrue(text.contains("[grading] no test ran: -Dtest=SphereTest selects none"), text);
        assertTrue(text.contains("[grading] the labs: raytrace-sphere"), text);
    }

    @Test
    void resultsFromAnEarlierRunAreNoResults() throws IOException {
        Path file = results(true, 2, 0, test("near", true));
        Files.setLastModifiedTime(file, FileTime.fromMillis(System.currentTimeMillis() - 60_000));
        String text = print(file, System.currentTimeMillis() - 10_000, Verdict.NO_RESULTS);
        assertTrue(text.contains("is from an earlier one"), text);
        assertEquals(Verdict.NO_RESULTS,
                ConsoleScore.print(dir.resolve("none.json"), dir, 0, new PrintStream(new ByteArrayOutputStream())));
    }

    @Test
    void theScoreTheListenerWroteIsPrintedAsItIsWithoutReadingTheResults() throws IOException {
        Path file = results(true, 2, 1, test("near", true));
        ConsoleScore.write(file, GradescopeResults.read(file), "\n[grading] as the run ended\n");
        Files.writeString(file, "not json any more"); // the quick way does not read it...
        Files.setLastModifiedTime(file, FileTime.fromMillis(System.currentTimeMillis() - 60_000)); // ...as long as it is older
        assertEquals("\n[grading] as the run ended\n", print(file, 0, Verdict.FAILED));
        assertEquals("1 test that is not graded failed (2 of 7 points)", ConsoleScore.summary(GradescopeResults.read(results(true, 2, 1,
                test("near", true)))));
    }

    @Test
    void theBuildsStartIsAnInstantToTheSecond() {
        assertEquals(java.time.Instant.parse("2026-12-16T18:00:00Z").toEpochMilli() - 1000,
                ConsoleScore.parseSince("2026-12-16T18:00:00Z"));
        assertEquals(0, ConsoleScore.parseSince("${maven.build.timestamp}"), "not resolved: no check");
    }
}
