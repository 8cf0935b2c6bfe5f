package viscomp.grading;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import viscomp.BadInputException;
import viscomp.grading.GradescopeResults.Run;

/**
 * The last step of {@code mvn test} (pom.xml runs it with exec:java right after Surefire): prints the run's
 * score from {@code target/grading/results.json} as the last lines of the build ({@link ScoreText}), writes the
 * report if the run could not ({@link HtmlReport}), and fails the build when a test failed, none ran, or the run
 * did not finish. Surefire itself is told to ignore test failures so that this comes after its summary.
 *
 * <p>{@code java -cp target/viscomp-labs.jar viscomp.grading.ConsoleScore --results F --project DIR [--since 2026-12-16T18:00:00Z]}:
 * exit code 0 when every test passed or was skipped, 1 otherwise, 2 when results.json is missing or older than
 * {@code --since} (the tests did not start).
 */
public final class ConsoleScore {
    private ConsoleScore() {}

    /** What the build should do after the score is printed. */
    public enum Verdict {
        PASSED, FAILED, NO_RESULTS
    }

    /** The score as the listener printed it when the run ended ({@link #write}): its first line is the verdict. */
    public static final String SCORE_FILE = "score.txt";

    private static final String VERDICT = "verdict: ";

    /** Writes {@code score.txt} beside results.json: the verdict and a one-line summary of it, then the text to print. */
    public static void write(Path results, GradescopeResults r, String text) {
        viscomp.AtomicFiles.writeString(results.resolveSibling(SCORE_FILE),
                VERDICT + verdictOf(r) + "\n" + SUMMARY + summary(r) + "\n" + text);
    }

    private static final String SUMMARY = "summary: ";

    /** The build's one line: "3 graded tests did not pass (2 of 7 points)", "no test ran", "2 tests failed". */
    public static String summary(GradescopeResults r) {
        Run run = r.run();
        if (run != null && run.tests() == 0)
            return "no test ran" + (run.selection() == null ? "" : ": " + run.selection() + " selects none");
        long missed = r.tests() == null ? 0 : r.tests().stream().filter(t -> !GradescopeResults.PASSED.equals(t.status())).count();
        long ungraded = run == null || run.ungradedFailures() == null ? 0 : run.ungradedFailures().size();
        List<String> parts = new ArrayList<>();
        if (missed > 0) parts.add(missed + (missed == 1 ? " graded test" : " graded tests") + " did not pass");
        if (ungraded > 0) parts.add(ungraded + (ungraded == 1 ? " test that is not graded failed" : " tests that are not graded failed"));
        if (run != null && !run.finished()) parts.add("the run did not finish");
        String points = ScoreText.ofPoints(r.score(),
                r.labs().values().stream().mapToDouble(l -> Math.max(l.labPoints(), l.maxScore())).sum());
        return (parts.isEmpty() ? "every test passed" : String.join(", ", parts)) + " (" + points + ")";
    }

    /** The verdict a run's results give: passed when it finished, ran tests, and none failed (graded or not). */
    public static Verdict verdictOf(GradescopeResults r) {
        Run run = r.run();
        boolean allGradedPassed = r.tests() == null || r.tests().stream().allMatch(t -> GradescopeResults.PASSED.equals(t.status()));
        if (run == null) return allGradedPassed ? Verdict.PASSED : Verdict.FAILED;
        return run.finished() && run.tests() > 0 && run.failed() == 0 && allGradedPassed ? Verdict.PASSED : Verdict.FAILED;
    }

    /** The summary of the run {@link #print} printed last, for the build's failure line. */
    private static String lastSummary = "";

    public static Verdict print(Path results, Path project, long sinceMillis, PrintStream out) {
        GradescopeResults r;
        try {
            if (sinceMillis > 0 && Files.isRegularFile(results) && Files.getLastModifiedTime(results).toMillis() < sinceMillis) {
                out.println("\n[grading] no results from this run: " + results + " is from an earlier one (did the tests start?)");
                return Verdict.NO_RESULTS;
            }
            // The quick way (no JSON to read): the text the listener wrote when the run ended, if it is the latest.
            Path score = results.resolveSibling(SCORE_FILE);
            if (Files.isRegularFile(score) && Files.isRegularFile(results)
                    && Files.getLastModifiedTime(score).compareTo(Files.getLastModifiedTime(results)) >= 0) {
                List<String> lines = Files.readAllLines(score, java.nio.charset.StandardCharsets.UTF_8);
                if (lines.size() >= 2 && lines.get(0).startsWith(VERDICT) && lines.get(1).startsWith(SUMMARY)) {
                    for (String line : lines.subList(2, lines.size())) out.println(line);
                    out.flush();
                    lastSummary = lines.get(1).substring(SUMMARY.length());
                    return Verdict.valueOf(lines.get(0).substring(VERDICT.length()).strip());
                }
            }
            r = GradescopeResults.read(results);
        } catch (BadInputException | IOException | IllegalArgumentException e) {
            out.println("\n[grading] no results: " + e.getMessage());
            return Verdict.NO_RESULTS;
        }
        Path report = results.resolveSibling(HtmlReport.FILE);
        try {
            if (!Files.isRegularFile(report) || Files.getLastModifiedTime(report).compareTo(Files.getLastModifiedTime(results)) < 0) {
                HtmlReport.write(r, project, report);
            }
        } catch (IOException | RuntimeException e) {
            out.println("[grading] could not write " + report + ": " + e.getMessage());
        }
        out.print(ScoreText.of(r, PointsTable.sheets(project), where(project, results)));
        out.flush();
        lastSummary = summary(r);
        return verdictOf(r);
    }

    /** The line under the score that says where the report and results are. */
    public static String where(Path project, Path results) {
        return "report: " + shown(project, results.resolveSibling(HtmlReport.FILE)) + " (results: " + shown(project, results) + ")";
    }

    /** A path as the student finds it: relative to the project when inside it. */
    static String shown(Path project, Path file) {
        Path p = project.toAbsolutePath().normalize(), f = file.toAbsolutePath().normalize();
        return f.startsWith(p) ? p.relativize(f).toString() : f.toString();
    }

    /** exec:java calls this: an exception fails the build (System.exit would end Maven itself). */
    public static void main(String[] args) {
        Path results = Path.of("target/grading/results.json"), project = Path.of(".");
        long since = 0;
        for (int i = 0; i + 1 < args.length; i += 2) {
            switch (args[i]) {
                case "--results" -> results = Path.of(args[i + 1]);
                case "--project" -> project = Path.of(args[i + 1]);
                case "--since" -> since = parseSince(args[i + 1]);
                default -> throw new IllegalArgumentException("usage: ConsoleScore --results F --project DIR [--since INSTANT]");
            }
        }
        if (Boolean.getBoolean("skipTests") || Boolean.getBoolean("maven.test.skip")) return;
        Verdict verdict = print(results, project, since, System.out);
        if (verdict == Verdict.PASSED || Boolean.getBoolean("maven.test.failure.ignore")) return;
        throw new TestsFailed(verdict == Verdict.NO_RESULTS ? "the tests left no results (see above)" : lastSummary + ": see above");
    }

    /**
     * The build's start ({@code ${maven.build.timestamp}}, an instant to the second) less a second, so that a results.json
     * written in the same second counts; 0 (no check) when it is not an instant.
     */
    static long parseSince(String value) {
        try {
            return java.time.Instant.parse(value).toEpochMilli() - 1000;
        } catch (java.time.format.DateTimeParseException e) {
            return 0;
        }
    }

    /** The build's failure, with the one line Maven prints for it. */
    static final class TestsFailed extends RuntimeException {
        private static final long serialVersionUID = 1L;

        TestsFailed(String message) {
            super(message, null, false, false);
        }
    }
}
