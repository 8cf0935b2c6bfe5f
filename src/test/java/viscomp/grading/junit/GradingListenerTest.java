package viscomp.grading.junit;

import static java.util.concurrent.TimeUnit.MILLISECONDS;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;
import static org.junit.platform.engine.discovery.DiscoverySelectors.selectClass;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Disabled;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.platform.engine.TestExecutionResult;
import org.junit.platform.launcher.Launcher;
import org.junit.platform.launcher.TestExecutionListener;
import org.junit.platform.launcher.TestIdentifier;
import org.junit.platform.launcher.core.LauncherConfig;
import org.junit.platform.launcher.core.LauncherDiscoveryRequestBuilder;
import org.junit.platform.launcher.core.LauncherFactory;

import viscomp.Stubs;
import viscomp.grading.GradedMark;
import viscomp.grading.GradescopeResults;
import viscomp.grading.PointsTable;

/**
 * The grading listener and extension on a run of made-up tests (the static classes below: Surefire does
 * not run nested classes by itself, and the points table skips them), checked against Gradescope's
 * documented results.json fields.
 */
@Tag("instructor")
class GradingListenerTest {
    @TempDir
    static Path dir;

    static JsonNode results;
    static Map<String, JsonNode> byName = new HashMap<>();
    static Map<String, TestExecutionResult.Status> ungraded = new HashMap<>();
    static Map<String, Throwable> thrownInTheRun = new HashMap<>();
    static String console;

    /** Set while the fixtures run, for the test that looks at the file in the middle of the run. */
    static volatile Path resultsDuringRun;
    static final java.util.concurrent.CountDownLatch runawayStopped = new java.util.concurrent.CountDownLatch(1);
    static volatile JsonNode seenDuringRun;
    static Path imagesDir;

    // ---- the made-up tests -----------------------------------------------------------------------------

    static class Fixture {
        @Test
        @Graded(lab = "fixture-a", points = 2, hint = "Step 1: pass")
        void passes() {}

        @Test
        @Graded(lab = "fixture-a", points = 1, hint = "Step 2: the answer")
        void failsAnAssertion() {
            assertEquals(42, 41, "the answer at pixel (3, 4)");
        }

        @Test
        @Graded(lab = "fixture-b", points = 3)
        void throwsAnError() {
            throw new IllegalStateException("boom");
        }

        @Test
        @Graded(lab = "fixture-b", points = 1, hint = "Step 4: the loop ends")
        @Timeout(value = 300, unit = MILLISECONDS, threadMode = Timeout.ThreadMode.SEPARATE_THREAD)
        void loopsForever() {
            long giveUp = System.nanoTime() + 20_000_000_000L; // a safety net: the timeout interrupts it long before
            while (System.nanoTime() < giveUp && !Thread.currentThread().isInterrupted()) {
                Math.sqrt(giveUp); // busy, as runaway student code is
            }
            runawayStopped.countDown();
        }

        @Test
        @Graded(lab = "fixture-b", points = 1)
        void isAborted() {
            assumeTrue(false, "no display here");
        }

        @Test
        @Graded(lab = "fixture-b", points = 1)
        @Disabled("not this term")
        void isDisabled() {}

        @Test
        @Graded(lab = "fixture-c", points = 2, hint = "Step 3: write it")
        void runsIntoAStub() {
            throw new UnsupportedOperationException("Lab 9 (fixture-c) step 3: write the step");
        }

        @Test
        @Graded(lab = "fixture-c", points = 1, hint = "Step 5: the shader")
        void failsOnAPlaceholder() {
            Stubs.reached("Lab 9 (fixture-c) step 5: the shader's colour"); // as Shaders.read does for a GLSL stub
            assertEquals("#808080", "#ff00ff", "the centre pixel");
        }

        @Test
        void ungradedFailsOnAPlaceholder() {
            Stubs.reached("Lab 9 (fixture-c) step 5: the shader's colour");
            fail("the reference image differs");
        }

        @ParameterizedTest
        @ValueSource(ints = {1, 2, 3})
        @Graded(lab = "fixture-c", points = 2)
        void hasOneBadCase(int n) {
            assertNotEquals(2, n, "case 2 is wrong");
        }

        @ParameterizedTest
        @ValueSource(ints = {1, 2})
        @Graded(lab = "fixture-c", points = 1)
        void hasOnlyGoodCases(int n) {}

        @TestFactory
        @Graded(lab = "fixture-c", points = 1)
        List<DynamicTest> makesAFailingCase() {
            return List.of(DynamicTest.dynamicTest("good", () -> {}),
                    DynamicTest.dynamicTest("bad", () -> fail("the dynamic case failed")));
        }

        @TestFactory
        @Graded(lab = "fixture-c", points = 1)
        List<DynamicTest> makesNoCases() {
            return List.of();
        }

        @Test
        @Graded(lab = "fixture-a", points = 1)
        void seesItselfUnfinishedInTheFile() throws IOException {
            // Written at the start of the run and after every test: a crash now would leave this file.
            seenDuringRun = new ObjectMapper().readTree(resultsDuringRun.toFile());
        }

        @Test
        @Graded(lab = "fixture-c", points = 1, hint = "Step 2: the colour, once the texture exists")
        void runsIntoAnEarlierStepsStub() {
            throw new UnsupportedOperationException("Lab 9 (fixture-c) step 1: create the texture");
        }

        @Test
        @Graded(lab = "fixture-a", points = 1, hint = "Step 3: the picture")
        void writesItsImagesAndFails() throws IOException {
            for (String kind : List.of("expected", "actual", "diff")) {
                javax.imageio.ImageIO.write(new java.awt.image.BufferedImage(4, 4, java.awt.image.BufferedImage.TYPE_INT_RGB), "png",
                        imagesDir.resolve("fixture-picture-" + kind + ".png").toFile());
            }
            fail("fixture-picture: 16 pixels differ");
        }

        @Test
        void ungradedRunsIntoAStub() {
            throw new UnsupportedOperationException("Lab 9 (fixture-c) step 3: write the step");
        }

        @Test
        void ungradedFailsForAnotherReason() {
            fail("a real failure");
        }
    }

    @Tag(Graded.HIDDEN) // not the literal: the skeleton would leave this whole file out
    static class HiddenFixture {
        @Test
        @Graded(lab = "fixture-a", points = 1)
        void instructorOnlyPasses() {}
    }

    static class BrokenFixture {
        @BeforeAll
        static void cannotStart() {
            throw new IllegalStateException("no GL context");
        }

        @Test
        @Graded(lab = "fixture-d", points = 1)
        void neverRuns() {}
    }

    // ---- the run ---------------------------------------------------------------------------------------

    /** The whole labs as the catalog would find them: the fixtures' graded tests, and one more of fixture-a's that this run leaves out. */
    static List<PointsTable.GradedTest> catalog() {
        List<PointsTable.GradedTest> all = new java.util.ArrayList<>();
        for (Class<?> c : List.of(Fixture.class, HiddenFixture.class, BrokenFixture.class)) {
            for (java.lang.reflect.Method m : c.getDeclaredMethods()) {
                Graded g = m.getAnnotation(Graded.class);
                if (g != null) all.add(new PointsTable.GradedTest(g.lab(), g.points(), g.hint(), c.getName(), m.getName(), false));
            }
        }
        all.add(new PointsTable.GradedTest("fixture-a", 2, "Step 9: elsewhere", "demo.ElsewhereTest", "notInThisRun", false));
        return all;
    }

    @BeforeAll
    static void runTheFixtures() throws IOException {
        Path out = dir.resolve("grading");
        resultsDuringRun = out.resolve("results.json");
        imagesDir = dir.resolve("image-failures");
        java.nio.file.Files.createDirectories(imagesDir);
        java.nio.file.Files.writeString(imagesDir.resolve("stale-from-an-earlier-run-actual.png"), "old");
        ByteArrayOutputStream text = new ByteArrayOutputStream();
        GradingListener listener = new GradingListener(out, dir, imagesDir, new PrintStream(text, true, StandardCharsets.UTF_8),
                GradingListenerTest::catalog, true, null);
        TestExecutionListener outcomes = new TestExecutionListener() {
            @Override
            public void executionFinished(TestIdentifier id, TestExecutionResult result) {
                if (id.isTest()) ungraded.put(id.getDisplayName(), result.getStatus());
                if (id.isTest()) result.getThrowable().ifPresent(t -> thrownInTheRun.put(id.getDisplayName(), t));
            }
        };
        // Not the service-loaded listener: that one writes this build's own results.json.
        Launcher launcher = LauncherFactory.create(LauncherConfig.builder().enableTestExecutionListenerAutoRegistration(false).build());
        launcher.execute(LauncherDiscoveryRequestBuilder.request()
                .selectors(selectClass(Fixture.class), selectClass(HiddenFixture.class), selectClass(BrokenFixture.class))
                .build(), listener, outcomes);
        console = text.toString(StandardCharsets.UTF_8);
        results = new ObjectMapper().readTree(out.resolve("results.json").toFile());
        for (JsonNode t : results.get("tests")) byName.put(t.get("name").asText(), t);
    }

    private static JsonNode test(String method) {
        for (Map.Entry<String, JsonNode> e : byName.entrySet()) {
            if (e.getKey().endsWith("." + method)) return e.getValue();
        }
        throw new AssertionError("no graded test " + method + " in results.json; there are " + byName.keySet());
    }

    private static void assertOutcome(String method, String outcome, double score) {
        JsonNode t = test(method);
        assertEquals(outcome, t.get("extra_data").get("outcome").asText(), method + ": " + t);
        assertEquals(score, t.get("score").asDouble(), method + " score");
        assertEquals(score > 0 ? "passed" : "failed", t.get("status").asText(), method + " status");
    }

    // ---- what it must say ----------------------------------------------------------------------------

    @Test
    void resultsJsonHasOnlyGradescopesDocumentedFieldsWithTheirTypes() {
        Set<String> top = Set.of("score", "execution_time", "output", "visibility", "stdout_visibility", "extra_data", "tests",
                "leaderboard", "output_format", "test_output_format", "test_name_format");
        Set<String> perTest = Set.of("score", "max_score", "status", "name", "name_format", "number", "output", "output_format",
                "tags", "visibility", "extra_data");
        for (Iterator<String> it = results.fieldNames(); it.hasNext();) {
            String f = it.next();
            assertTrue(top.contains(f), "top-level field " + f + " is not in Gradescope's specification");
        }
        assertTrue(results.get("score").isNumber(), "score is a number");
        assertTrue(results.get("execution_time").isIntegralNumber(), "execution_time is a number of seconds");
        assertTrue(results.get("output").isTextual(), "output is text");
        assertTrue(results.get("tests").isArray(), "tests is an array");
        double sum = 0;
        for (JsonNode t : results.get("tests")) {
            for (Iterator<String> it = t.fieldNames(); it.hasNext();) {
                String f = it.next();
                assertTrue(perTest.contains(f), "test field " + f + " is not in Gradescope's specification: " + t);
            }
            assertTrue(t.get("name").isTextual() && !t.get("name").asText().isBlank(), "name: " + t);
            assertTrue(t.get("score").isNumber() && t.get("max_score").isNumber(), "score and max_score are numbers: " + t);
            assertTrue(t.get("score").asDouble() >= 0 && t.get("score").asDouble() <= t.get("max_score").asDouble(),
                    "0 <= score <= max_score: " + t);
            assertTrue(Set.of("passed", "failed").contains(t.get("status").asText()), "status is passed or failed: " + t);
            assertTrue(t.get("output").isTextual(), "output is text: " + t);
            assertTrue(GradescopeResults.VISIBILITIES.contains(t.get("visibility").asText()), "visibility: " + t);
            assertTrue(t.get("tags").isArray() && t.get("tags").get(0).isTextual(), "tags are strings: " + t);
            assertTrue(t.get("extra_data").isObject(), "extra_data is an object: " + t);
            sum += t.get("score").asDouble();
        }
        assertEquals(sum, results.get("score").asDouble(), 1e-9, "the top-level score is the sum of the tests'");
    }

    @Test
    void everyGradedTestOfTheRunIsInTheFileAndNoUngradedOne() {
        assertEquals(17, byName.size(), "graded tests: " + byName.keySet());
        assertFalse(byName.keySet().stream().anyMatch(n -> n.contains("ungraded")), byName.keySet().toString());
        assertEquals("fixture-a: GradingListenerTest.Fixture.passes", test("passes").get("name").asText());
    }

    @Test
    void onlyAPassingTestEarnsItsPoints() {
        assertOutcome("passes", "passed", 2);
        assertOutcome("failsAnAssertion", "failed", 0);
        assertOutcome("throwsAnError", "errored", 0);
        assertOutcome("loopsForever", "timed-out", 0);
        assertOutcome("isAborted", "aborted", 0);
        assertOutcome("isDisabled", "skipped", 0);
        assertOutcome("runsIntoAStub", "not-done", 0);
        assertOutcome("neverRuns", "errored", 0);
        assertEquals(2.0, test("passes").get("max_score").asDouble());
        assertEquals(3.0, test("throwsAnError").get("max_score").asDouble(), "a test that errs keeps its max_score");
    }

    @Test
    void aFailureSaysWhatWasExpectedWhatWasSeenWhereAndWhichStepToLookAt() {
        String output = test("failsAnAssertion").get("output").asText();
        assertTrue(output.startsWith("FAILED (0 of 1 point): the answer at pixel (3, 4)\nexpected: 42\nseen:     41"), output);
        assertTrue(output.contains("where: in the test, GradingListenerTest.Fixture.failsAnAssertion (GradingListenerTest.java:"), output);
        assertTrue(output.contains("hint: Step 2: the answer"), output);
        assertEquals("Step 2: the answer", test("failsAnAssertion").get("extra_data").get("hint").asText());
    }

    @Test
    void anErrorTimeoutAndStubSayWhatHappened() {
        assertTrue(test("throwsAnError").get("output").asText().startsWith("ERROR (0 of 3 points): java.lang.IllegalStateException: boom"),
                test("throwsAnError").get("output").asText());
        String timeout = test("loopsForever").get("output").asText();
        assertTrue(timeout.startsWith("TIMED OUT (0 of 1 point):") && timeout.contains("300 milliseconds")
                && timeout.contains("hint: Step 4"), timeout);
        String stub = test("runsIntoAStub").get("output").asText();
        assertTrue(stub.startsWith("NOT DONE YET (0 of 2 points): Lab 9 (fixture-c) step 3: write the step"), stub);
        assertTrue(test("isDisabled").get("output").asText().contains("not this term"));
        assertOutcome("failsOnAPlaceholder", "not-done", 0);
        String placeholder = test("failsOnAPlaceholder").get("output").asText();
        assertTrue(placeholder.startsWith("NOT DONE YET (0 of 1 point): Lab 9 (fixture-c) step 5: the shader's colour\n"
                + "the centre pixel ==> expected: <#808080> but was: <#ff00ff>"), placeholder);
        assertTrue(test("neverRuns").get("output").asText()
                .contains("the test class could not run: java.lang.IllegalStateException: no GL context"),
                test("neverRuns").get("output").asText());
    }

    @Test
    void theTimeLimitInterruptsTheRunawayLoopOnItsOwnThread() throws InterruptedException {
        // SEPARATE_THREAD: the run went on after 300 ms, and the loop's thread was told to stop.
        assertTrue(runawayStopped.await(5, java.util.concurrent.TimeUnit.SECONDS), "the timed-out loop saw its interrupt");
    }

    @Test
    void aGradedContainerPassesOnlyIfEveryCasePasses() {
        assertOutcome("hasOneBadCase", "failed", 0);
        String output = test("hasOneBadCase").get("output").asText();
        assertTrue(output.contains("1 of 3 cases did not pass") && output.contains("case 2 is wrong"), output);
        assertOutcome("hasOnlyGoodCases", "passed", 1);
        assertOutcome("makesAFailingCase", "failed", 0);
        assertTrue(test("makesAFailingCase").get("output").asText().contains("the dynamic case failed"));
        assertOutcome("makesNoCases", "failed", 0);
        assertTrue(test("makesNoCases").get("output").asText().contains("made no test cases"));
    }

    @Test
    void instructorOnlyTestsAreShownAfterTheDueDate() {
        assertEquals("after_due_date", test("instructorOnlyPasses").get("visibility").asText());
        assertEquals("visible", test("passes").get("visibility").asText());
    }

    @Test
    void theFileIsValidWhileTheRunIsStillGoingWithUnfinishedTestsAtZero() {
        assertTrue(seenDuringRun != null, "the fixture read the file");
        JsonNode self = null;
        for (JsonNode t : seenDuringRun.get("tests")) if (t.get("name").asText().endsWith(".seesItselfUnfinishedInTheFile")) self = t;
        assertTrue(self != null, "the running test is already listed: " + seenDuringRun);
        assertEquals(0.0, self.get("score").asDouble(), "a test starts at zero");
        assertEquals("not-run", self.get("extra_data").get("outcome").asText());
        assertEquals(17, seenDuringRun.get("tests").size(), "every graded test of the plan is listed from the start");
        assertOutcome("seesItselfUnfinishedInTheFile", "passed", 1);
    }

    @Test
    void theTotalAndTheTablePerLabAddUpAndComeLast() {
        // passes 2 + seesItself 1 + instructorOnly 1 + hasOnlyGoodCases 1
        assertEquals(5.0, results.get("score").asDouble());
        assertEquals(22.0, results.get("extra_data").get("max_score").asDouble());
        JsonNode a = results.get("extra_data").get("labs").get("fixture-a");
        assertEquals(4.0, a.get("score").asDouble());
        assertEquals(5, a.get("tests").asInt());
        assertEquals(6, a.get("lab_tests").asInt(), "the catalog's fixture-a has a test this run left out");
        assertEquals(8.0, a.get("lab_points").asDouble());
        assertTrue(console.contains("[grading] 5 of 24 points in a partial run: some graded tests of these labs did not run"), console);
        assertTrue(console.matches("(?s).*\n  fixture-a +4 of 8 points +5 of 6 tests run, 3 passed\n.*"), console);
        assertTrue(console.matches("(?s).*\n  fixture-b +0 of 6 points +all 4 tests run, 0 passed\n.*"), console);
        assertTrue(console.contains("graded tests that did not pass:") && console.contains("hint: Step 2: the answer"), console);
        List<String> lines = console.strip().lines().toList();
        assertTrue(lines.get(lines.size() - 1).matches("  total +5 of 24 points"), "the total is the last line: " + console);
        assertTrue(results.get("output").asText().contains("fixture-c"), "the table is the submission's output too");
    }

    @Test
    void aTestThatRunsIntoAnotherStepsStubNeedsThatStepFirst() {
        assertOutcome("runsIntoAnEarlierStepsStub", "needs-step", 0);
        JsonNode t = test("runsIntoAnEarlierStepsStub");
        assertEquals("fixture-c step 1", t.get("extra_data").get("needs").asText());
        String output = t.get("output").asText();
        assertTrue(
                output.startsWith(
                        "NEEDS ANOTHER STEP (0 of 1 point): needs fixture-c step 1 first: Lab 9 (fixture-c) step 1: create the texture"),
                output);
        assertTrue(output.contains("hint, once that step is written: Step 2: the colour"), output);
        assertOutcome("runsIntoAStub", "not-done", 0); // its own step 3: not done yet, no other step to blame
    }

    @Test
    void theImagesATestWroteAreListedWithItAndTheReportShowsThemSideBySide() throws IOException {
        JsonNode images = test("writesItsImagesAndFails").get("extra_data").get("images");
        assertEquals(List.of("image-failures/fixture-picture-actual.png", "image-failures/fixture-picture-diff.png",
                "image-failures/fixture-picture-expected.png"),
                List.of(images.get(0).asText(), images.get(1).asText(), images.get(2).asText()));
        assertFalse(java.nio.file.Files.exists(imagesDir.resolve("stale-from-an-earlier-run-actual.png")), "stale images are cleared");
        assertTrue(test("failsAnAssertion").get("extra_data").get("images") == null, "a test that wrote none lists none");
        String html = java.nio.file.Files.readString(dir.resolve("grading/report.html"));
        int expected = html.indexOf("src=\"../image-failures/fixture-picture-expected.png\"");
        int actual = html.indexOf("src=\"../image-failures/fixture-picture-actual.png\"");
        int diff = html.indexOf("src=\"../image-failures/fixture-picture-diff.png\"");
        assertTrue(expected > 0 && expected < actual && actual < diff, "expected, actual, diff in that order: " + html);
        assertTrue(html.contains("hint: ") && html.contains("Step 2: the answer") && html.contains("fixture-picture: 16 pixels differ"),
                html);
        assertTrue(html.contains("<title>viscomp-labs: 5 of 24 points</title>"), html);
    }

    @Test
    void theRunSaysHowEveryTestWentGradedOrNotAndEachClassGetsALine() {
        JsonNode run = results.get("extra_data").get("run");
        assertTrue(run.get("finished").asBoolean());
        assertEquals(run.get("tests").asInt(), run.get("passed").asInt() + run.get("failed").asInt() + run.get("skipped").asInt());
        JsonNode ungradedFailures = run.get("ungraded_failures");
        assertEquals(1, ungradedFailures.size(), ungradedFailures.toString());
        assertEquals("GradingListenerTest.Fixture.ungradedFailsForAnotherReason", ungradedFailures.get(0).get("name").asText());
        assertTrue(ungradedFailures.get(0).get("where").asText().contains("GradingListenerTest.java:"), ungradedFailures.toString());
        assertTrue(console.contains("tests that are not graded and failed") && console.contains("a real failure"), console);
        assertTrue(
                console.matches(
                        "(?s).*  GradingListenerTest.Fixture +\\d+ tests: \\d+ passed, \\d+ FAILED, \\d+ not done yet, \\d+ skipped\n.*"),
                console);
    }

    @Test
    void aTestThatIsNotGradedIsSkippedWhenItRunsIntoAStubAndFailsOtherwise() {
        assertEquals(TestExecutionResult.Status.ABORTED, ungraded.get("ungradedRunsIntoAStub()"));
        assertEquals(TestExecutionResult.Status.FAILED, ungraded.get("ungradedFailsForAnotherReason()"),
                "a placeholder met by an earlier test is not this test's");
        assertEquals(TestExecutionResult.Status.ABORTED, ungraded.get("ungradedFailsOnAPlaceholder()"));
    }

    @Test
    void aGradedFailureCarriesItsHintIntoTheConsoleMessage() {
        Map<String, Throwable> thrown = new HashMap<>();
        LauncherFactory.create(LauncherConfig.builder().enableTestExecutionListenerAutoRegistration(false).build())
                .execute(LauncherDiscoveryRequestBuilder.request().selectors(selectClass(Fixture.class)).build(),
                        new TestExecutionListener() {
                            @Override
                            public void executionFinished(TestIdentifier id, TestExecutionResult result) {
                                result.getThrowable().ifPresent(t -> thrown.put(id.getDisplayName(), t));
                            }
                        });
        Throwable t = thrown.get("failsAnAssertion()");
        assertTrue(t instanceof org.opentest4j.AssertionFailedError, "still an assertion: " + t);
        assertTrue(t.getMessage().contains("expected: <42> but was: <41>")
                && t.getMessage().contains("[graded: fixture-a, 1 point] hint: Step 2: the answer"),
                t.getMessage());
        assertEquals(42, ((org.opentest4j.AssertionFailedError) t).getExpected().getValue(), "expected value kept for IDEs");
    }

    @Test
    void theHonestyCheckTellsAGradedFailureFromAnyOtherByItsMark() {
        for (String graded : List.of("failsAnAssertion()", "throwsAnError()", "runsIntoAStub()", "failsOnAPlaceholder()")) {
            String message = thrownInTheRun.get(graded).getMessage();
            assertTrue(GradedMark.isIn(message), graded + ": " + message);
        }
        String ungradedMessage = thrownInTheRun.get("ungradedFailsForAnotherReason()").getMessage();
        assertFalse(GradedMark.isIn(ungradedMessage), ungradedMessage);
    }
}
