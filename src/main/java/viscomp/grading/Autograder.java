package viscomp.grading;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import viscomp.AtomicFiles;
import viscomp.BadInputException;

/**
 * The steps of {@code run_autograder} that are Java, run as root from the grader's own jar (built at setup from the pristine
 * project, so no student code is on its class path): {@code intake} (the files taken from the submission), {@code missing}
 * (graded test classes without a report, to run again), {@code score} and {@code compile-failed} (results.json). Exit code 0,
 * 2 for bad arguments or files.
 */
public final class Autograder {
    private Autograder() {}

    public static void main(String[] args) {
        try {
            run(args);
        } catch (BadInputException | UncheckedIOException | IllegalArgumentException e) {
            System.err.println("autograder: " + e.getMessage());
            System.exit(2);
        }
    }

    static void run(String[] args) {
        if (args.length == 0) throw new IllegalArgumentException("a step: intake, missing, score or compile-failed");
        Map<String, List<String>> o = options(Arrays.copyOfRange(args, 1, args.length));
        switch (args[0]) {
            case "intake" -> {
                Path project = path(o, "--project");
                List<String> manifest = lines(path(o, "--manifest"));
                Set<String> projectFiles = new HashSet<>(SkeletonMaker.projectFiles(project, null));
                SubmissionIntake.Result result = SubmissionIntake.take(path(o, "--submission"), manifest, projectFiles, project);
                write(path(o, "--out"), result);
                System.out.print(result.text(manifest.size()));
            }
            case "missing" -> {
                Set<String> missing = AutograderScore.classesWithoutReports(AutograderScore.readCatalog(path(o, "--catalog")), labs(o),
                        o.getOrDefault("--reports", List.of()).stream().map(Path::of).toList());
                System.out.println(String.join(",", missing));
            }
            case "score" -> {
                List<AutograderScore.Case> cases = AutograderScore
                        .readReports(o.getOrDefault("--reports", List.of()).stream().map(Path::of).toList());
                Path listenerFile = o.containsKey("--listener") ? path(o, "--listener") : null;
                GradescopeResults listener = null;
                try {
                    if (listenerFile != null && Files.isRegularFile(listenerFile)) listener = GradescopeResults.read(listenerFile);
                } catch (RuntimeException e) {
                    listener = null; // the test JVM's file is only words; a broken one is ignored
                }
                GradescopeResults results = AutograderScore.score(AutograderScore.readCatalog(path(o, "--catalog")), labs(o), cases,
                        listener,
                        preface(o), seconds(o));
                results.write(path(o, "--out"));
                System.out.println(results.output());
            }
            case "compile-failed" -> {
                List<String> errors = compilerErrors(read(path(o, "--log")), path(o, "--project"));
                GradescopeResults results = AutograderScore.compileFailed(AutograderScore.readCatalog(path(o, "--catalog")), labs(o),
                        errors,
                        preface(o), seconds(o));
                results.write(path(o, "--out"));
                System.out.println(results.output());
            }
            case "check" -> {
                List<String> problems = check(GradescopeResults.read(path(o, "--results")),
                        AutograderScore.ofLabs(AutograderScore.readCatalog(path(o, "--catalog")), labs(o)),
                        o.containsKey("--expect-full") ? Set.copyOf(Arrays.asList(o.get("--expect-full").get(0).split(","))) : Set.of(),
                        o.containsKey("--allow-not-run")
                                ? Set.copyOf(Arrays.asList(o.get("--allow-not-run").get(0).split(",")))
                                : Set.of());
                for (String p : problems) System.err.println("autograder check: " + p);
                if (!problems.isEmpty()) System.exit(1);
            }
            default -> throw new IllegalArgumentException("unknown step " + args[0] + ": intake, missing, score, compile-failed or check");
        }
    }

    /**
     * CI's and setup's verdict on a results.json: every graded test of the labs is in it, the labs in {@code full} ("all" for
     * every lab) have all their points and every other lab has none, and every test ran (reported by Surefire) unless its lab
     * is in {@code notRunAllowed}; prints each lab's points.
     */
    static List<String> check(GradescopeResults results, List<PointsTable.GradedTest> catalog, Set<String> full,
            Set<String> notRunAllowed) {
        List<String> problems = new ArrayList<>();
        Map<String, GradescopeResults.Test> byName = new HashMap<>();
        for (GradescopeResults.Test t : results.tests()) byName.put(t.name(), t);
        Map<String, double[]> labs = new java.util.TreeMap<>();
        for (PointsTable.GradedTest t : catalog) {
            GradescopeResults.Test r = byName.get(AutograderScore.name(t));
            if (r == null) {
                problems.add("not in results.json: " + AutograderScore.name(t));
                continue;
            }
            if (r.extraData() != null && "not-run".equals(r.extraData().outcome()) && !notRunAllowed.contains(t.lab())) {
                problems.add("did not run (no Surefire report): " + r.name());
            }
            double[] l = labs.computeIfAbsent(t.lab(), k -> new double[2]);
            l[0] += r.score();
            l[1] += t.points();
        }
        for (Map.Entry<String, double[]> l : labs.entrySet()) {
            boolean wantFull = full.contains("all") || full.contains(l.getKey());
            double want = wantFull ? l.getValue()[1] : 0;
            System.out.printf("  %-22s %s of %s%s%n", l.getKey(), PointsTable.points(l.getValue()[0]), PointsTable.points(l.getValue()[1]),
                    l.getValue()[0] == want ? "" : "   expected " + PointsTable.points(want));
            if (l.getValue()[0] != want)
                problems.add(l.getKey() + " scored " + PointsTable.points(l.getValue()[0]) + ", expected " + PointsTable.points(want));
        }
        double total = results.tests().stream().mapToDouble(GradescopeResults.Test::score).sum();
        if (Math.abs(total - results.score()) > 1e-9)
            problems.add("the top-level score " + results.score() + " is not the sum of the tests' " + total);
        return problems;
    }

    private static final Pattern JAVAC = Pattern.compile("^\\[ERROR\\] (\\S+\\.java):\\[(\\d+),(\\d+)\\] (.*)$");

    /** "src/main/java/.../X.java:12:5: cannot find symbol" for each javac error in Maven's log (or Maven's own [ERROR] lines). */
    static List<String> compilerErrors(String log, Path project) {
        Set<String> errors = new LinkedHashSet<>();
        String root = project.toAbsolutePath().normalize() + "/";
        List<String> lines = log.lines().toList();
        for (int i = 0; i < lines.size(); i++) {
            Matcher m = JAVAC.matcher(lines.get(i));
            if (!m.matches()) continue;
            String file = m.group(1).startsWith(root) ? m.group(1).substring(root.length()) : m.group(1);
            StringBuilder e = new StringBuilder(file + ":" + m.group(2) + ":" + m.group(3) + ": " + m.group(4));
            for (int j = i + 1; j < lines.size() && j <= i + 3 && lines.get(j).startsWith("  "); j++)
                e.append("\n    ").append(lines.get(j).strip());
            errors.add(e.toString());
        }
        if (errors.isEmpty()) {
            for (String l : lines) if (l.startsWith("[ERROR]") && !l.strip().equals("[ERROR]") && errors.size() < 15) errors.add(l);
        }
        return new ArrayList<>(errors);
    }

    private static String preface(Map<String, List<String>> o) {
        StringBuilder s = new StringBuilder();
        for (String f : o.getOrDefault("--notes", List.of())) {
            Path p = Path.of(f);
            if (Files.isRegularFile(p)) s.append(read(p)).append(s.length() > 0 && !s.toString().endsWith("\n") ? "\n" : "");
        }
        return s.toString();
    }

    private static Set<String> labs(Map<String, List<String>> o) {
        Set<String> labs = new LinkedHashSet<>();
        for (String l : o.getOrDefault("--labs", List.of())) for (String part : l.split(",")) if (!part.isBlank()) labs.add(part.strip());
        return labs;
    }

    private static long seconds(Map<String, List<String>> o) {
        return o.containsKey("--seconds") ? Long.parseLong(o.get("--seconds").get(0)) : 0;
    }

    private static Map<String, List<String>> options(String[] args) {
        Map<String, List<String>> o = new HashMap<>();
        for (int i = 0; i < args.length; i++) {
            if (!args[i].startsWith("--") || i + 1 >= args.length)
                throw new IllegalArgumentException("expected --option value at " + args[i]);
            o.computeIfAbsent(args[i], k -> new ArrayList<>()).add(args[++i]);
        }
        return o;
    }

    private static Path path(Map<String, List<String>> o, String name) {
        List<String> v = o.get(name);
        if (v == null) throw new IllegalArgumentException("missing " + name);
        return Path.of(v.get(0));
    }

    private static List<String> lines(Path file) {
        return read(file).lines().map(String::strip).filter(l -> !l.isEmpty() && !l.startsWith("#")).toList();
    }

    private static String read(Path file) {
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new BadInputException(file, "cannot be read: " + e.getMessage(), e);
        }
    }

    private static void write(Path file, Object value) {
        AtomicFiles.write(file, out -> AutograderScore.JSON.writeValue(out, value));
    }
}
