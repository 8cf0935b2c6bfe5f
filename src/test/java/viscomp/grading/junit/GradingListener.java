package viscomp.grading.junit;

import java.io.IOException;
import java.io.PrintStream;
import java.lang.reflect.Method;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.TimeoutException;
import java.util.function.Supplier;
import java.util.stream.Stream;

import org.junit.platform.engine.TestExecutionResult;
import org.junit.platform.engine.TestTag;
import org.junit.platform.engine.UniqueId;
import org.junit.platform.engine.support.descriptor.ClassSource;
import org.junit.platform.engine.support.descriptor.MethodSource;
import org.junit.platform.launcher.TestExecutionListener;
import org.junit.platform.launcher.TestIdentifier;
import org.junit.platform.launcher.TestPlan;
import org.opentest4j.AssertionFailedError;

import viscomp.KebabCase;
import viscomp.Stubs;
import viscomp.grading.ConsoleScore;
import viscomp.grading.GradescopeResults;
import viscomp.grading.HtmlReport;
import viscomp.grading.PointsTable;
import viscomp.grading.PointsTable.GradedTest;
import viscomp.grading.PointsTable.Score;
import viscomp.grading.ScoreText;

/**
 * Turns every {@code mvn test} into a grade: registered through {@code META-INF/services} in
 * {@code src/test/resources} (so only on the test class path), it writes {@code target/grading/results.json}
 * in Gradescope's format and {@code target/grading/report.html}, and says on the console how each test class
 * went. Under Maven the score itself is printed after Surefire's summary, by {@link viscomp.grading.ConsoleScore}
 * (pom.xml); run any other way (an IDE) the listener prints it at the end ({@value #CONSOLE_PROPERTY}).
 *
 * <p>Every {@link Graded} test in the run is written at the start with zero points ("did not run"), and
 * the file is rewritten, atomically, each time one finishes: a crash or a killed JVM still leaves a valid
 * file in which the unfinished tests score zero. A test earns its points only by passing; failed,
 * errored, timed out, aborted, skipped and unfinished tests score zero. A graded container
 * ({@code @ParameterizedTest}, {@code @TestFactory}) passes only if it and every case in it pass.
 *
 * <p>Beside the tests, results.json's {@code extra_data} holds each lab's points of this run and of the whole lab
 * (from {@link GradedCatalog}: a run of some of a lab's tests is partial), and the run: the count of every test by
 * outcome, the tests that are not graded and failed, the labs there are. The images tests wrote to
 * {@code target/image-failures/} are cleared when a run starts, and each graded test lists those it wrote.
 */
public final class GradingListener implements TestExecutionListener {
    /** System property: the folder for results.json (the pom sets it to target/grading). */
    public static final String OUT_PROPERTY = "viscomp.grading.out";
    /** System property: the project folder, for the lab sheets' order (the pom sets it). */
    public static final String PROJECT_PROPERTY = "viscomp.project.dir";
    /** System property: "progress" (the pom: a line per test class, the score comes from ConsoleScore) or "full". */
    public static final String CONSOLE_PROPERTY = "viscomp.grading.console";
    /** System property: what the run selected (the pom passes -Dgroups and -Dtest), for the partial-run line. */
    public static final String GROUPS_PROPERTY = "viscomp.grading.groups", TEST_PROPERTY = "viscomp.grading.test";
    /** Where image tests write their actual, expected and diff PNGs ({@code viscomp.testing.Images}), relative to the project. */
    public static final String IMAGES = "target/image-failures";

    private static final int MAX_MESSAGE = 3000;
    private static final int MAX_UNGRADED_FAILURES = 30;

    enum Outcome {
        PASSED("passed"), FAILED("FAILED"), ERRORED("ERROR"), TIMED_OUT("TIMED OUT"), ABORTED("ABORTED"), SKIPPED("SKIPPED"), NOT_DONE(
                "NOT DONE YET"), NEEDS_STEP("NEEDS ANOTHER STEP"), NOT_RUN("DID NOT RUN");

        final String label;

        Outcome(String label) {
            this.label = label;
        }

        String id() {
            return KebabCase.of(this);
        }
    }

    /** One graded test of the plan and what has happened to it so far. */
    private static final class Entry {
        final UniqueId id;
        final Graded graded;
        final String className;
        final String method;
        final String name;
        final boolean hidden;
        final boolean container;
        Outcome outcome = Outcome.NOT_RUN;
        String message = "the test run stopped before this test finished (a crash, or the time limit of the whole run)";
        Throwable thrown;
        int cases;
        int casesFailed;
        String firstFailedCase;
        long startedMillis;
        List<String> images = List.of();

        Entry(UniqueId id, Graded graded, String className, String method, String name, boolean hidden, boolean container) {
            this.container = container;
            this.id = id;
            this.graded = graded;
            this.className = className;
            this.method = method;
            this.name = name;
            this.hidden = hidden;
        }

        double earned() {
            return outcome == Outcome.PASSED ? graded.points() : 0;
        }
    }

    /** A top-level test class of the run and how its tests went, for its console line. */
    private static final class ClassLine {
        final String name;
        int passed, failed, notDone, skipped;

        ClassLine(String name) {
            this.name = name;
        }
    }

    private final Path resultsFile;
    private final Path project;
    private final Path images;
    private final PrintStream console;
    private final Supplier<List<GradedTest>> catalog;
    private final boolean fullConsole;
    private final String selection;
    private final Map<UniqueId, Entry> entries = new LinkedHashMap<>();
    private final Map<UniqueId, ClassLine> classes = new LinkedHashMap<>();
    private final List<GradescopeResults.Failure> ungradedFailures = new ArrayList<>();
    private List<GradedTest> wholeLabs = List.of();
    private List<PointsTable.Sheet> sheets = List.of();
    private int tests, passed, failed, skipped;
    private boolean finished;
    private long startNanos;
    private long startMillis, readyMillis;
    private boolean warned;

    /** As the service loader makes it: the folders and project from the system properties the pom sets. */
    public GradingListener() {
        this(Path.of(System.getProperty(OUT_PROPERTY, "target/grading")), Path.of(System.getProperty(PROJECT_PROPERTY, ".")),
                Path.of(System.getProperty(PROJECT_PROPERTY, ".")).resolve(IMAGES), null, GradedCatalog::ofTheseTests,
                !"progress".equals(System.getProperty(CONSOLE_PROPERTY)), selection().orElse(null));
    }

    /**
     * @param images      the image tests' folder: emptied when the run starts
     * @param console     where the lines go; null for {@code System.out} at that moment
     * @param catalog     every graded test of the project, for each lab's whole points
     * @param fullConsole print the score at the end too (no ConsoleScore after the run)
     * @param selection   what the run was asked for ("-Dgroups=raytrace-sphere"), or null for everything
     */
    public GradingListener(Path outDir, Path project, Path images, PrintStream console, Supplier<List<GradedTest>> catalog,
            boolean fullConsole, String selection) {
        this.selection = selection;
        this.resultsFile = outDir.resolve("results.json");
        this.project = project;
        this.images = images;
        this.console = console;
        this.catalog = catalog;
        this.fullConsole = fullConsole;
    }

    public Path resultsFile() {
        return resultsFile;
    }

    private PrintStream out() {
        return console != null ? console : System.out;
    }

    // ---- the JUnit Platform's events -----------------------------------------------------------------

    @Override
    public synchronized void testPlanExecutionStarted(TestPlan plan) {
        guard(() -> {
            startNanos = System.nanoTime();
            startMillis = System.currentTimeMillis();
            entries.clear();
            classes.clear();
            clearImages();
            wholeLabs = catalogOrEmpty();
            sheets = PointsTable.sheets(project);
            Set<String> names = new HashSet<>();
            for (TestIdentifier root : plan.getRoots()) {
                for (TestIdentifier id : plan.getDescendants(root)) consider(id, names);
            }
            readyMillis = System.currentTimeMillis();
            write();
        });
    }

    @Override
    public synchronized void executionStarted(TestIdentifier identifier) {
        guard(() -> {
            UniqueId id = UniqueId.parse(identifier.getUniqueId());
            Entry own = entries.get(id);
            if (own != null) own.startedMillis = System.currentTimeMillis();
            if (isTopLevelClass(identifier))
                classes.put(id, new ClassLine(simpleName(((ClassSource) identifier.getSource().get()).getClassName())));
        });
    }

    @Override
    public synchronized void executionSkipped(TestIdentifier identifier, String reason) {
        guard(() -> {
            UniqueId id = UniqueId.parse(identifier.getUniqueId());
            boolean changed = false;
            for (Entry e : entries.values()) {
                if (e.outcome == Outcome.NOT_RUN && e.id.hasPrefix(id)) {
                    e.outcome = Outcome.SKIPPED;
                    e.message = reason == null || reason.isBlank() ? "skipped" : reason;
                    changed = true;
                }
            }
            if (identifier.isTest()) {
                tests++;
                skipped++;
                ClassLine line = classOf(id);
                if (line != null) line.skipped++;
            }
            if (changed) write();
        });
    }

    @Override
    public synchronized void executionFinished(TestIdentifier identifier, TestExecutionResult result) {
        guard(() -> {
            UniqueId id = UniqueId.parse(identifier.getUniqueId());
            if (identifier.isTest()) count(identifier, id, result);
            ClassLine line = classes.remove(id);
            if (line != null) printClassLine(line);
            Entry own = entries.get(id);
            if (own != null) {
                finish(own, result);
                own.images = imagesSince(own.startedMillis);
                write();
                return;
            }
            Entry parent = gradedAncestor(id);
            if (parent != null) {
                // A case of a graded container: the container passes only if every case does.
                if (identifier.isTest()) parent.cases++;
                if (result.getStatus() != TestExecutionResult.Status.SUCCESSFUL) {
                    parent.casesFailed++;
                    if (parent.thrown == null) {
                        parent.firstFailedCase = identifier.getDisplayName();
                        parent.thrown = result.getThrowable().orElse(null);
                        parent.outcome = classify(result); // provisional: the container's own end decides
                    }
                }
                return;
            }
            if (result.getStatus() != TestExecutionResult.Status.SUCCESSFUL) {
                // A class (or engine) that failed before its graded tests could run: they score zero, and say why.
                boolean changed = false;
                for (Entry e : entries.values()) {
                    if (e.outcome == Outcome.NOT_RUN && e.id.hasPrefix(id)) {
                        e.outcome = classify(result);
                        e.thrown = result.getThrowable().orElse(null);
                        e.message = "the test class could not run: " + message(e.thrown);
                        changed = true;
                    }
                }
                if (!identifier.isTest() && result.getStatus() == TestExecutionResult.Status.FAILED && !changed) {
                    failed++; // a container that failed on its own (a @BeforeAll of a class without graded tests)
                    ungraded(identifier.getDisplayName(), result.getThrowable().orElse(null), null);
                }
                if (changed) write();
            }
        });
    }

    @Override
    public synchronized void testPlanExecutionFinished(TestPlan plan) {
        guard(() -> {
            finished = true;
            GradescopeResults results = write();
            HtmlReport.write(results, project, resultsFile.resolveSibling(HtmlReport.FILE));
            String score = ScoreText.of(results, sheets, ConsoleScore.where(project, resultsFile));
            ConsoleScore.write(resultsFile, results, score);
            if (fullConsole) {
                out().print(score);
                out().flush();
            }
        });
    }

    // ---- bookkeeping ------------------------------------------------------------------------------------

    private List<GradedTest> catalogOrEmpty() {
        try {
            return catalog.get();
        } catch (RuntimeException | LinkageError e) {
            return List.of(); // the run's own tests still count; only the whole labs' totals are missing
        }
    }

    private List<String> knownLabs() {
        List<String> labs = new ArrayList<>(new TreeSet<>(wholeLabs.stream().map(GradedTest::lab).toList()));
        labs.sort(PointsTable.labOrder(sheets));
        return labs;
    }

    /** "-Dgroups=raytrace-sphere", "-Dtest=SphereTest", as the run was asked for. */
    private static Optional<String> selection() {
        List<String> parts = new ArrayList<>();
        for (String[] p : List.of(new String[] {"groups", GROUPS_PROPERTY}, new String[] {"test", TEST_PROPERTY})) {
            String v = System.getProperty(p[1]);
            if (v != null && !v.isBlank() && !v.startsWith("${")) parts.add("-D" + p[0] + "=" + v);
        }
        return parts.isEmpty() ? Optional.empty() : Optional.of(String.join(" ", parts));
    }

    private void clearImages() {
        if (!Files.isDirectory(images)) return;
        try (Stream<Path> files = Files.list(images)) {
            for (Path f : files.filter(Files::isRegularFile).toList()) Files.deleteIfExists(f);
        } catch (IOException e) {
            // stale images stay: the report lists only those written during this run
        }
    }

    /** The images written to the image folder since {@code millis}, relative to the project. */
    private List<String> imagesSince(long millis) {
        if (millis == 0 || !Files.isDirectory(images)) return List.of();
        try (Stream<Path> files = Files.list(images)) {
            List<String> written = new ArrayList<>();
            for (Path f : files.filter(f -> f.toString().endsWith(".png")).sorted().toList()) {
                if (Files.getLastModifiedTime(f).toMillis() >= millis - 1) {
                    Path p = project.toAbsolutePath().normalize(), i = f.toAbsolutePath().normalize();
                    written.add((i.startsWith(p) ? p.relativize(i) : i).toString().replace('\\', '/'));
                }
            }
            return written;
        } catch (IOException e) {
            return List.of();
        }
    }

    /** A class right under its engine: the unit the console's lines are about (a @Nested class counts with its outer one). */
    private static boolean isTopLevelClass(TestIdentifier identifier) {
        return identifier.isContainer() && identifier.getSource().filter(ClassSource.class::isInstance).isPresent()
                && UniqueId.parse(identifier.getUniqueId()).getSegments().size() == 2;
    }

    private ClassLine classOf(UniqueId id) {
        for (Map.Entry<UniqueId, ClassLine> c : classes.entrySet()) if (id.hasPrefix(c.getKey())) return c.getValue();
        return null;
    }

    private void count(TestIdentifier identifier, UniqueId id, TestExecutionResult result) {
        tests++;
        ClassLine line = classOf(id);
        Throwable thrown = result.getThrowable().orElse(null);
        boolean notDone = thrown != null && thrown.getMessage() != null
                && (thrown.getMessage().startsWith(GradingExtension.NOT_DONE_YET)
                        || thrown instanceof GradedTestFailure g && g.stub() != null);
        switch (result.getStatus()) {
            case SUCCESSFUL -> {
                passed++;
                if (line != null) line.passed++;
            }
            case ABORTED -> {
                skipped++;
                if (line != null) {
                    if (notDone) line.notDone++;
                    else line.skipped++;
                }
            }
            case FAILED -> {
                failed++;
                if (line != null) {
                    if (notDone) line.notDone++;
                    else line.failed++;
                }
                if (entries.get(id) == null && gradedAncestor(id) == null) ungraded(testName(identifier), thrown, identifier);
            }
        }
    }

    private void ungraded(String name, Throwable thrown, TestIdentifier identifier) {
        if (ungradedFailures.size() >= MAX_UNGRADED_FAILURES) return;
        String className = identifier == null
                ? null
                : identifier.getSource().filter(MethodSource.class::isInstance).map(s -> ((MethodSource) s).getClassName()).orElse(null);
        ungradedFailures.add(new GradescopeResults.Failure(name, message(thrown), className == null ? null : where(thrown, className)));
    }

    private static String testName(TestIdentifier identifier) {
        return identifier.getSource().filter(MethodSource.class::isInstance).map(MethodSource.class::cast)
                .map(s -> simpleName(s.getClassName()) + "." + s.getMethodName()
                        + (identifier.getDisplayName().startsWith(s.getMethodName() + "(") ? "" : " " + identifier.getDisplayName()))
                .orElse(identifier.getDisplayName());
    }

    private void printClassLine(ClassLine c) {
        int total = c.passed + c.failed + c.notDone + c.skipped;
        if (total == 0) return;
        StringBuilder s = new StringBuilder(
                String.format("  %-34s %3d %s: %d passed", c.name, total, total == 1 ? "test " : "tests", c.passed));
        if (c.failed > 0) s.append(", ").append(c.failed).append(" FAILED");
        if (c.notDone > 0) s.append(", ").append(c.notDone).append(" not done yet");
        if (c.skipped > 0) s.append(", ").append(c.skipped).append(" skipped");
        out().println(s);
        out().flush();
    }

    private void consider(TestIdentifier identifier, Set<String> names) {
        Optional<Method> method = javaMethod(identifier);
        if (method.isEmpty()) return;
        Graded graded = method.get().getAnnotation(Graded.class);
        if (graded == null) return;
        UniqueId id = UniqueId.parse(identifier.getUniqueId());
        if (gradedAncestor(id) != null) return; // an invocation of a graded template: counted as a case
        // Named after the class that runs it (an inherited test method counts for each subclass).
        MethodSource source = (MethodSource) identifier.getSource().orElseThrow();
        String simple = source.getClassName().substring(source.getClassName().lastIndexOf('.') + 1).replace('$', '.');
        String name = graded.lab() + ": " + simple + "." + method.get().getName();
        for (int n = 2; !names.add(name); n++) name = graded.lab() + ": " + simple + "." + method.get().getName() + " (" + n + ")";
        boolean hidden = identifier.getTags().contains(TestTag.create(Graded.HIDDEN));
        entries.put(id, new Entry(id, graded, source.getClassName(), method.get().getName(), name, hidden, identifier.isContainer()));
    }

    private static Optional<Method> javaMethod(TestIdentifier identifier) {
        return identifier.getSource().filter(MethodSource.class::isInstance).map(MethodSource.class::cast).flatMap(source -> {
            try {
                return Optional.of(source.getJavaMethod());
            } catch (RuntimeException | LinkageError e) {
                return Optional.empty();
            }
        });
    }

    private Entry gradedAncestor(UniqueId id) {
        for (Entry e : entries.values()) {
            if (!e.id.equals(id) && id.hasPrefix(e.id)) return e;
        }
        return null;
    }

    private static void finish(Entry e, TestExecutionResult result) {
        if (result.getStatus() != TestExecutionResult.Status.SUCCESSFUL) {
            e.outcome = classify(result);
            e.thrown = result.getThrowable().orElse(null);
            e.message = message(e.thrown);
            e.firstFailedCase = null;
        } else if (e.casesFailed > 0) {
            e.message = e.casesFailed + " of " + e.cases + " cases did not pass; the first, " + e.firstFailedCase + ": "
                    + message(e.thrown);
        } else if (e.container && e.cases == 0) {
            e.outcome = Outcome.FAILED; // points for no checks at all would be a test that cannot fail
            e.message = "the graded container made no test cases";
        } else {
            e.outcome = Outcome.PASSED;
            e.message = e.cases > 0 ? "all " + e.cases + " cases passed" : "passed";
        }
    }

    /** passed, failed (an assertion), errored (any other exception), timed out, aborted, a stub not done yet, or another step's. */
    static Outcome classify(TestExecutionResult result) {
        switch (result.getStatus()) {
            case SUCCESSFUL :
                return Outcome.PASSED;
            case ABORTED :
                return Outcome.ABORTED;
            default :
                break;
        }
        Throwable thrown = result.getThrowable().orElse(null);
        Throwable t = unwrap(thrown);
        if (t == null) return Outcome.ERRORED;
        if (isTimeout(t)) return Outcome.TIMED_OUT;
        if (thrown instanceof GradedTestFailure g && g.needs() != null) return Outcome.NEEDS_STEP;
        if (Stubs.stubMessage(t).isPresent() || thrown instanceof GradedTestFailure g && g.stub() != null) return Outcome.NOT_DONE;
        return t instanceof AssertionError ? Outcome.FAILED : Outcome.ERRORED;
    }

    private static Throwable unwrap(Throwable t) {
        return t instanceof GradedTestFailure h && h.original() != null ? h.original() : t;
    }

    private static boolean isTimeout(Throwable thrown) {
        int depth = 0;
        for (Throwable t = thrown; t != null && depth < 20; t = t.getCause(), depth++) {
            // JUnit's @Timeout throws java.util.concurrent.TimeoutException; the GL harness its own *TimeoutException.
            if (t instanceof TimeoutException || t.getClass().getSimpleName().endsWith("TimeoutException")) return true;
        }
        return false;
    }

    /**
     * The failure's own message (without the hint the extension added: the output has its own hint line); an
     * assertion that knows its expected and actual values says them on lines of their own.
     */
    private static String message(Throwable thrown) {
        Throwable t = unwrap(thrown);
        if (t == null) return "(no exception)";
        String m;
        if (thrown instanceof GradedTestFailure g && g.stub() != null) {
            m = g.messageWithoutHint();
            if (m.startsWith(GradingExtension.NOT_DONE_YET)) m = m.substring(GradingExtension.NOT_DONE_YET.length());
        } else if (t instanceof AssertionFailedError a && a.isExpectedDefined() && a.isActualDefined() && a.getMessage() != null) {
            String own = a.getMessage();
            int arrow = own.indexOf("==> expected:");
            String what = arrow < 0 ? (own.startsWith("expected:") ? "" : own) : own.substring(0, arrow).strip();
            m = (what.isEmpty() ? "" : what + "\n") + "expected: " + a.getExpected().getStringRepresentation() + "\nseen:     "
                    + a.getActual().getStringRepresentation();
        } else {
            Optional<String> stub = Stubs.stubMessage(t);
            m = stub.orElseGet(() -> GradedTestFailure.describe(t));
        }
        return m.length() > MAX_MESSAGE ? m.substring(0, MAX_MESSAGE) + " [...]" : m;
    }

    /** Where it went wrong: the topmost frame in the project's own code, and the test's line. */
    private static String where(Throwable thrown, String className) {
        Throwable t = unwrap(thrown);
        if (t == null) return null;
        String code = null, test = null;
        for (StackTraceElement f : t.getStackTrace()) {
            String c = f.getClassName();
            boolean inTest = c.equals(className) || c.startsWith(className + "$");
            if (test == null && inTest) test = frame(f);
            if (code == null && !inTest && c.startsWith("viscomp.") && !c.startsWith("viscomp.testing.")
                    && !c.startsWith("viscomp.grading.") && !simpleName(c).split("\\.")[0].endsWith("Test")) {
                code = frame(f);
            }
        }
        if (code == null && test == null) return null;
        if (code == null) return "in the test, " + test;
        return code + (test == null ? "" : ", called from the test, " + test);
    }

    /** "Outer.Nested" for a nested class; anonymous classes ("$1") are left out. */
    private static String simpleName(String className) {
        String s = className.substring(className.lastIndexOf('.') + 1);
        return String.join(".", Arrays.stream(s.split("\\$")).filter(p -> !p.isEmpty() && !p.matches("\\d+")).toList());
    }

    private static String frame(StackTraceElement f) {
        String method = f.getMethodName();
        if (method.startsWith("lambda$")) method = method.split("\\$")[1]; // lambda$theTest$0: inside theTest
        return simpleName(f.getClassName()) + "." + method + " (" + f.getFileName() + ":" + f.getLineNumber() + ")";
    }

    private static String output(Entry e) {
        String points = PointsTable.pointsWord(e.graded.points());
        if (e.outcome == Outcome.PASSED) return "passed: " + points + (e.cases > 0 ? " (" + e.message + ")" : "");
        StringBuilder out = new StringBuilder();
        out.append(e.outcome.label).append(" (0 of ").append(points).append("): ").append(e.message);
        String where = where(e.thrown, e.className);
        if (where != null) out.append("\nwhere: ").append(where);
        if (e.outcome == Outcome.TIMED_OUT) out.append("\n(every test has a time limit: look for a loop that never ends)");
        if (!e.graded.hint().isBlank()) {
            out.append(e.outcome == Outcome.NEEDS_STEP ? "\nhint, once that step is written: " : "\nhint: ").append(e.graded.hint());
        }
        return out.toString();
    }

    // ---- output -------------------------------------------------------------------------------------------

    private List<Score> scores() {
        List<Score> scores = new ArrayList<>();
        for (Entry e : entries.values()) scores.add(new Score(e.graded.lab(), e.graded.points(), e.earned()));
        return scores;
    }

    private GradescopeResults write() {
        List<GradescopeResults.Test> tests = new ArrayList<>();
        double score = 0, max = 0;
        Map<String, double[]> perLab = new LinkedHashMap<>(); // lab -> {score, max, tests, passed}
        for (Entry e : entries.values()) {
            score += e.earned();
            max += e.graded.points();
            double[] lab = perLab.computeIfAbsent(e.graded.lab(), k -> new double[4]);
            lab[0] += e.earned();
            lab[1] += e.graded.points();
            lab[2] += 1;
            lab[3] += e.outcome == Outcome.PASSED ? 1 : 0;
            GradedTestFailure failure = e.thrown instanceof GradedTestFailure g ? g : null;
            boolean passed = e.outcome == Outcome.PASSED;
            tests.add(new GradescopeResults.Test(e.name, e.earned(), e.graded.points(),
                    passed ? GradescopeResults.PASSED : GradescopeResults.FAILED,
                    output(e), e.hidden ? "after_due_date" : "visible", List.of(e.graded.lab()),
                    new GradescopeResults.Extra(e.graded.lab(), e.outcome.id(), e.className + "#" + e.method,
                            e.graded.hint().isBlank() ? null : e.graded.hint(), passed ? null : e.message,
                            passed ? null : where(e.thrown, e.className), failure == null ? null : failure.needs(), e.images)));
        }
        Map<String, GradescopeResults.Lab> labs = new LinkedHashMap<>();
        for (Map.Entry<String, double[]> l : perLab.entrySet()) {
            List<GradedTest> whole = wholeLabs.stream().filter(t -> t.lab().equals(l.getKey())).toList();
            double[] r = l.getValue();
            labs.put(l.getKey(), new GradescopeResults.Lab(r[0], r[1], (int) r[2], (int) r[3], Math.max(whole.size(), (int) r[2]),
                    Math.max(whole.stream().mapToDouble(GradedTest::points).sum(), r[1])));
        }
        Map<String, Object> extra = new LinkedHashMap<>();
        extra.put("max_score", max);
        extra.put("labs", labs);
        extra.put("run", new GradescopeResults.Run(finished, selection, this.tests, passed, failed, skipped, knownLabs(),
                List.copyOf(ungradedFailures)));
        // When the test JVM started, JUnit's discovery ended, this listener had read the catalog of graded tests and this
        // file was written, in ms since the epoch: bench/student-loop.sh splits Surefire's time with them.
        extra.put("clock", Map.of("jvm_started_ms", ManagementFactory.getRuntimeMXBean().getStartTime(), "discovered_ms", startMillis,
                "catalog_read_ms", readyMillis, "written_ms", System.currentTimeMillis()));
        long seconds = Math.round((System.nanoTime() - startNanos) / 1e9);
        String summary = "Points per lab:\n" + PointsTable.console(scores(), sheets);
        GradescopeResults results = new GradescopeResults(score, seconds, summary, tests, extra);
        results.write(resultsFile);
        return results;
    }

    /** The listener must never break the test run: a problem of its own is reported once and ignored. */
    private void guard(Runnable body) {
        try {
            body.run();
        } catch (RuntimeException | LinkageError e) {
            if (!warned) {
                warned = true;
                System.err.println("[grading] the grading listener failed (results.json may be stale): " + e);
            }
        }
    }
}
