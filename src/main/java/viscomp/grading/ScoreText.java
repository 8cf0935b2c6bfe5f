package viscomp.grading;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import viscomp.grading.GradescopeResults.Lab;
import viscomp.grading.GradescopeResults.Run;
import viscomp.grading.PointsTable.Sheet;

/**
 * The text that ends a test run, from its results.json: the graded tests that did not pass (what was expected,
 * what was seen, where, the hint), the tests that are not graded and failed, then the points per lab, last. A lab
 * of which only some graded tests ran says so ("raytrace-sphere  4 of 7 points  2 of 4 tests run").
 */
public final class ScoreText {
    private ScoreText() {}

    /** The indent of a failure's detail lines, under its outcome and name. */
    private static final String DETAIL = "        ";

    /** A lab's points as the table shows them: "4 of 7 points". */
    static String ofPoints(double earned, double of) {
        return PointsTable.points(earned) + " of " + PointsTable.pointsWord(of);
    }

    /**
     * @param results what the run wrote
     * @param sheets  the lab sheets, for the labs' order
     * @param where   the results and report files, as the student should read them (e.g. "target/grading/report.html")
     */
    public static String of(GradescopeResults results, List<Sheet> sheets, String where) {
        StringBuilder out = new StringBuilder("\n");
        Run run = results.run();
        Map<String, Lab> labs = results.labs();
        List<GradescopeResults.Test> tests = results.tests() == null ? List.of() : results.tests();
        if (run != null && run.tests() == 0) {
            out.append("[grading] no test ran").append(run.selection() == null ? "" : ": " + run.selection() + " selects none")
                    .append('\n');
            if (run.knownLabs() != null && !run.knownLabs().isEmpty()) {
                out.append("[grading] the labs: ").append(String.join(", ", run.knownLabs())).append('\n');
                out.append("[grading] one lab's tests: mvn test -Dgroups=").append(run.knownLabs().get(0)).append('\n');
            }
            return out.toString();
        }
        failures(out, tests, labs, sheets);
        if (run != null && run.ungradedFailures() != null && !run.ungradedFailures().isEmpty()) {
            out.append("[grading] tests that are not graded and failed (they earn no points, but something is broken):\n");
            for (GradescopeResults.Failure f : run.ungradedFailures()) {
                out.append("  ").append(f.name()).append('\n');
                for (String line : f.message().lines().limit(6).toList()) out.append(DETAIL).append(line).append('\n');
                if (f.where() != null) out.append(DETAIL).append("where: ").append(f.where()).append('\n');
            }
        }
        if (run != null && !run.finished()) {
            out.append("[grading] the test run did not finish (a crash, or the run's time limit): the graded tests that did not"
                    + " run score 0\n");
        }
        table(out, results, labs, sheets, run, where);
        return out.toString();
    }

    private static void failures(StringBuilder out, List<GradescopeResults.Test> tests, Map<String, Lab> labs, List<Sheet> sheets) {
        Map<String, List<GradescopeResults.Test>> missed = new LinkedHashMap<>();
        List<String> order = new ArrayList<>(labs.keySet());
        for (GradescopeResults.Test t : tests) if (!order.contains(lab(t))) order.add(lab(t));
        order.sort(PointsTable.labOrder(sheets));
        for (String lab : order) {
            for (GradescopeResults.Test t : tests) {
                if (lab(t).equals(lab) && !GradescopeResults.PASSED.equals(t.status()))
                    missed.computeIfAbsent(lab, k -> new ArrayList<>()).add(t);
            }
        }
        if (missed.isEmpty()) return;
        out.append("[grading] graded tests that did not pass:\n");
        for (Map.Entry<String, List<GradescopeResults.Test>> e : missed.entrySet()) {
            out.append("  ").append(e.getKey()).append('\n');
            for (GradescopeResults.Test t : e.getValue()) {
                String name = t.name().substring(t.name().indexOf(": ") + 2);
                List<String> lines = new ArrayList<>(t.output().lines().toList());
                // The output's first line is "OUTCOME (0 of N points): message".
                String first = lines.isEmpty() ? "" : lines.remove(0);
                int colon = first.indexOf("): ");
                String outcome = colon < 0 ? first : first.substring(0, first.indexOf(" ("));
                String message = colon < 0 ? "" : first.substring(colon + 3);
                out.append("    ").append(outcome).append("  ").append(name).append(" (").append(PointsTable.pointsWord(t.maxScore()))
                        .append(")\n");
                if (!message.isBlank()) out.append(DETAIL).append(message).append('\n');
                for (String line : lines) out.append(DETAIL).append(line).append('\n');
            }
        }
    }

    private static void table(StringBuilder out, GradescopeResults results, Map<String, Lab> labs, List<Sheet> sheets, Run run,
            String where) {
        List<String> order = new ArrayList<>(labs.keySet());
        order.sort(PointsTable.labOrder(sheets));
        boolean partial = labs.values().stream().anyMatch(Lab::partial);
        double earned = 0, of = 0;
        for (Lab l : labs.values()) {
            earned += l.score();
            of += Math.max(l.labPoints(), l.maxScore());
        }
        out.append("[grading] ").append(ofPoints(earned, of));
        if (partial) {
            out.append(" in a partial run").append(run != null && run.selection() != null ? " (" + run.selection() + ")" : "")
                    .append(": some graded tests of these labs did not run; -Dgroups=LAB runs a whole lab");
        }
        out.append('\n');
        out.append("[grading] ").append(where).append('\n');
        if (labs.isEmpty()) {
            out.append("  no graded test in this run").append(run == null ? "" : " (" + run.tests() + " tests)").append('\n');
            return;
        }
        int width = Math.max("total".length(), order.stream().mapToInt(String::length).max().orElse(0));
        int pointsWidth = 0;
        for (Lab l : labs.values())
            pointsWidth = Math.max(pointsWidth, ofPoints(l.score(), Math.max(l.labPoints(), l.maxScore())).length());
        String format = "  %-" + width + "s  %" + Math.max(pointsWidth, ofPoints(earned, of).length()) + "s  %s";
        for (String lab : order) {
            Lab l = labs.get(lab);
            int inLab = Math.max(l.labTests(), l.tests());
            String ran = l.partial()
                    ? l.tests() + " of " + inLab + " tests run, " + l.testsPassed() + " passed"
                    : "all " + inLab + (inLab == 1 ? " test" : " tests") + " run, " + l.testsPassed() + " passed";
            ran += unfinished(tests(results), lab);
            out.append(String.format(format, lab, ofPoints(l.score(), Math.max(l.labPoints(), l.maxScore())), ran).stripTrailing())
                    .append('\n');
        }
        out.append(String.format(format, "total", ofPoints(earned, of), "").stripTrailing()).append('\n');
    }

    /** ", 1 not done yet, 2 need another step first": the lab's graded tests that did not pass because of a stub. */
    private static String unfinished(List<GradescopeResults.Test> tests, String lab) {
        int notDone = 0, needs = 0;
        for (GradescopeResults.Test t : tests) {
            if (!lab(t).equals(lab) || t.extraData() == null || t.extraData().outcome() == null) continue;
            if (t.extraData().outcome().equals("not-done")) notDone++;
            if (t.extraData().outcome().equals("needs-step")) needs++;
        }
        return (notDone > 0 ? ", " + notDone + " not done yet" : "")
                + (needs > 0 ? ", " + needs + (needs == 1 ? " needs" : " need") + " another step first" : "");
    }

    private static List<GradescopeResults.Test> tests(GradescopeResults results) {
        return results.tests() == null ? List.of() : results.tests();
    }

    private static String lab(GradescopeResults.Test t) {
        if (t.extraData() != null && t.extraData().lab() != null) return t.extraData().lab();
        return t.name().substring(0, Math.max(0, t.name().indexOf(": ")));
    }
}
