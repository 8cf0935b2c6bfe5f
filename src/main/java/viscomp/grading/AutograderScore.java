package viscomp.grading;

import com.fasterxml.jackson.core.type.TypeReference;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Stream;

import javax.xml.parsers.DocumentBuilderFactory;

import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

import viscomp.grading.PointsTable.GradedTest;

/**
 * The autograder's score, made by a process the student's code never runs in: from the catalog of graded tests (written at
 * setup from the pristine project: each test's lab, points, hint and visibility) and the Surefire XML reports, which the
 * Maven JVM writes (as root) from its test JVM's events. A graded test earns its points only if its report has it, and
 * every case of it, passed; a test that has no report did not run and earns nothing. results.json written by the test JVM
 * (target/grading, the student's user can write it) gives only the failure's words for a test the reports say failed.
 */
public final class AutograderScore {
    private AutograderScore() {}

    static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT)
            .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES);

    public static List<GradedTest> readCatalog(Path file) {
        try {
            return JSON.readValue(file.toFile(), new TypeReference<List<GradedTest>>() {});
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the catalog of graded tests " + file + ": " + e.getMessage(), e);
        }
    }

    /** One test case of a Surefire report: its class, its name ("method(Args)[2]") and whether it passed. */
    public record Case(String className, String name, boolean passed, String message) {}

    /** Every test case of the TEST-*.xml reports in the folders (a later folder's report of a class replaces an earlier). */
    public static List<Case> readReports(List<Path> folders) {
        Map<String, List<Case>> byReport = new LinkedHashMap<>();
        for (Path folder : folders) {
            if (!Files.isDirectory(folder)) continue;
            try (Stream<Path> files = Files.list(folder)) {
                for (Path f : files.filter(p -> p.getFileName().toString().matches("TEST-.*\\.xml")).sorted().toList()) {
                    byReport.put(f.getFileName().toString(), cases(f));
                }
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return byReport.values().stream().flatMap(List::stream).toList();
    }

    private static List<Case> cases(Path report) {
        List<Case> cases = new ArrayList<>();
        try {
            DocumentBuilderFactory factory = DocumentBuilderFactory.newInstance();
            factory.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
            NodeList list = factory.newDocumentBuilder().parse(report.toFile()).getElementsByTagName("testcase");
            for (int i = 0; i < list.getLength(); i++) {
                Element c = (Element) list.item(i);
                String message = null;
                boolean passed = true;
                for (String bad : List.of("failure", "error", "skipped", "flakyFailure", "flakyError", "rerunFailure", "rerunError")) {
                    NodeList n = c.getElementsByTagName(bad);
                    if (n.getLength() > 0) {
                        passed = false;
                        if (message == null) message = ((Element) n.item(0)).getAttribute("message");
                    }
                }
                cases.add(new Case(c.getAttribute("classname"), c.getAttribute("name"), passed, message));
            }
        } catch (Exception e) {
            // An unreadable report (the run was killed while Maven wrote it) counts as no report: its tests did not run.
        }
        return cases;
    }

    /** The report's cases of one graded test: its method by name, with its arguments or its case index. */
    static List<Case> casesOf(GradedTest t, List<Case> cases) {
        return cases.stream()
                .filter(c -> c.className().equals(t.className()) && (c.name().equals(t.method()) || c.name().startsWith(t.method() + "(")
                        || c.name().startsWith(t.method() + "[")))
                .toList();
    }

    /** "raytrace-sphere: SphereTest.hitsTheFront", as the grading listener names it. */
    public static String name(GradedTest t) {
        String simple = t.className().substring(t.className().lastIndexOf('.') + 1).replace('$', '.');
        return t.lab() + ": " + simple + "." + t.method();
    }

    public static String visibility(GradedTest t) {
        return t.hidden() ? "after_due_date" : "visible";
    }

    /** The graded tests of the chosen labs (all of them if {@code labs} is empty). */
    public static List<GradedTest> ofLabs(List<GradedTest> catalog, Set<String> labs) {
        return catalog.stream().filter(t -> labs.isEmpty() || labs.contains(t.lab())).toList();
    }

    /**
     * The results from the reports.
     *
     * @param listener the test JVM's own results.json (untrusted: only the words of failures), or null
     * @param preface  what the page says first (the files taken and ignored, how the run went)
     */
    public static GradescopeResults score(List<GradedTest> catalog, Set<String> labs, List<Case> cases, GradescopeResults listener,
            String preface, long seconds) {
        Map<String, GradescopeResults.Test> words = new HashMap<>();
        if (listener != null && listener.tests() != null) for (GradescopeResults.Test t : listener.tests()) words.put(t.name(), t);
        List<GradescopeResults.Test> tests = new ArrayList<>();
        List<PointsTable.Score> scores = new ArrayList<>();
        for (GradedTest t : ofLabs(catalog, labs)) {
            List<Case> own = casesOf(t, cases);
            boolean passed = !own.isEmpty() && own.stream().allMatch(Case::passed);
            String points = PointsTable.pointsWord(t.points());
            String output;
            if (passed) {
                output = "passed: " + points + (own.size() > 1 ? " (all " + own.size() + " cases passed)" : "");
            } else if (own.isEmpty()) {
                output = "DID NOT RUN (0 of " + points + "): the test JVM ended before this test finished (System.exit, a crash, the"
                        + " memory or time limit)" + hint(t);
            } else {
                GradescopeResults.Test said = words.get(name(t));
                if (said != null && GradescopeResults.FAILED.equals(said.status()) && said.output() != null
                        && !said.output().startsWith("passed")) {
                    output = cap(said.output());
                } else {
                    Case bad = own.stream().filter(c -> !c.passed()).findFirst().orElseThrow();
                    output = "FAILED (0 of " + points + "): "
                            + (bad.message() == null || bad.message().isBlank() ? "failed" : cap(bad.message()))
                            + (own.size() > 1
                                    ? "\n(" + own.stream().filter(c -> !c.passed()).count() + " of " + own.size() + " cases did not pass)"
                                    : "")
                            + hint(t);
                }
            }
            double earned = passed ? t.points() : 0;
            scores.add(new PointsTable.Score(t.lab(), t.points(), earned));
            tests.add(new GradescopeResults.Test(name(t), earned, t.points(), passed ? GradescopeResults.PASSED : GradescopeResults.FAILED,
                    output, visibility(t), List.of(t.lab()),
                    new GradescopeResults.Extra(t.lab(), passed ? "passed" : own.isEmpty() ? "not-run" : "failed",
                            t.className() + "." + t.method(), t.hint())));
        }
        return results(tests, scores, preface, seconds);
    }

    /** A submission that does not compile: every graded test of the chosen labs with 0 points, and the compiler's first errors. */
    public static GradescopeResults compileFailed(List<GradedTest> catalog, Set<String> labs, List<String> errors, String preface,
            long seconds) {
        String first = "The submission did not compile, so no test could run: 0 points. The compiler's first errors:\n"
                + String.join("\n", errors.subList(0, Math.min(errors.size(), 15)))
                + (errors.size() > 15 ? "\n... and " + (errors.size() - 15) + " more" : "") + "\n";
        List<GradescopeResults.Test> tests = new ArrayList<>();
        List<PointsTable.Score> scores = new ArrayList<>();
        for (GradedTest t : ofLabs(catalog, labs)) {
            scores.add(new PointsTable.Score(t.lab(), t.points(), 0));
            tests.add(new GradescopeResults.Test(name(t), 0, t.points(), GradescopeResults.FAILED,
                    "DID NOT COMPILE (0 of " + PointsTable.pointsWord(t.points())
                            + "): the submission does not compile (see the top of the page)"
                            + hint(t),
                    visibility(t), List.of(t.lab()),
                    new GradescopeResults.Extra(t.lab(), "did-not-compile", t.className() + "." + t.method(), t.hint())));
        }
        return results(tests, scores, first + "\n" + preface, seconds);
    }

    private static GradescopeResults results(List<GradescopeResults.Test> tests, List<PointsTable.Score> scores, String preface,
            long seconds) {
        Map<String, double[]> labs = new LinkedHashMap<>();
        for (PointsTable.Score s : scores) {
            double[] l = labs.computeIfAbsent(s.lab(), k -> new double[2]);
            l[0] += s.earned();
            l[1] += s.points();
        }
        double score = scores.stream().mapToDouble(PointsTable.Score::earned).sum();
        double max = scores.stream().mapToDouble(PointsTable.Score::points).sum();
        StringBuilder out = new StringBuilder();
        out.append(PointsTable.points(score)).append(" of ").append(PointsTable.pointsWord(max)).append("\n\nPoints per lab:\n");
        Map<String, Object> labsData = new LinkedHashMap<>();
        for (Map.Entry<String, double[]> l : labs.entrySet()) {
            out.append(String.format("  %-22s %s of %s%n", l.getKey(), PointsTable.points(l.getValue()[0]),
                    PointsTable.points(l.getValue()[1])));
            labsData.put(l.getKey(), Map.of("score", l.getValue()[0], "max_score", l.getValue()[1]));
        }
        out.append('\n').append(preface);
        Map<String, Object> extra = new LinkedHashMap<>();
        extra.put("labs", labsData);
        extra.put("graded_by", "viscomp autograder: Surefire reports of the Maven JVM, not the test JVM's own files");
        return new GradescopeResults(score, seconds, out.toString(), tests, extra);
    }

    /** The graded test classes of the chosen labs that have no report in the folders: those to run again in fresh JVMs. */
    public static Set<String> classesWithoutReports(List<GradedTest> catalog, Set<String> labs, List<Path> folders) {
        Set<String> reported = new TreeSet<>();
        for (Case c : readReports(folders)) reported.add(c.className());
        Set<String> missing = new TreeSet<>();
        for (GradedTest t : ofLabs(catalog, labs)) {
            String top = t.className().contains("$") ? t.className().substring(0, t.className().indexOf('$')) : t.className();
            if (!reported.contains(t.className()) && !reported.contains(top)) missing.add(top);
        }
        return missing;
    }

    private static String hint(GradedTest t) {
        return t.hint() == null || t.hint().isBlank() ? "" : "\nhint: " + t.hint();
    }

    private static String cap(String s) {
        return s.length() > 3000 ? s.substring(0, 3000) + " [...]" : s;
    }
}
