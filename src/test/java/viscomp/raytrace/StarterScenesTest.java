package viscomp.raytrace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.File;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.grading.SolutionRegions;
import viscomp.grading.junit.GradingListener;
import viscomp.raytrace.render.Renderer;

/**
 * The ray tracer sheet's "A picture at every step": each command in its table renders with only the steps of
 * that row and the rows above it written, and reaches the steps its row adds. Instructor-only (it needs the
 * solutions).
 *
 * <p>How: the ray tracer's and the sampling package's sources are compiled once more with a probe as the first
 * statement of every solution region (the region's code kept, its step recorded when it runs), and the
 * skeleton's default accelerator (the kd-tree: that region has no step). Each command of the sheet then runs
 * through {@code Main.run} in a class loader of its own over those classes, at 80 x 60 pixels; the steps it
 * reached must be among the steps written by then (else the skeleton would stop there with "step K"), and must
 * include the steps the row adds (else the row shows nothing of them).
 */
@Tag("hidden")
class StarterScenesTest {
    static final Path PROJECT = Path.of(System.getProperty(GradingListener.PROJECT_PROPERTY, ".")).toAbsolutePath();
    static final Path SHEET = PROJECT.resolve("labs/13-raytrace.md");
    static final Pattern BLOCK = Pattern.compile("<!-- starter-scenes[^>]*-->\\n(.*?)<!-- end starter-scenes -->", Pattern.DOTALL);
    static final Pattern COMMAND = Pattern.compile("`mvn -q compile exec:java -Dexec\\.args=\"(render [^\"]+)\"`");
    static final Pattern STEPS = Pattern.compile("`(raytrace-[a-z]+)` (\\d+(?: and \\d+|, \\d+)*)");
    static final Pattern STUB_STEP = Pattern.compile("\\(([a-z0-9-]+)\\) step (\\d+)");
    static final String PROBE = "viscomp.starterprobe.Reached";

    @TempDir
    Path dir;

    /** One row of the sheet's table: the render command's arguments and the steps it adds. */
    record Row(int line, List<String> args, Set<String> adds) {}

    @Test
    void everyStarterCommandRendersWithOnlyTheStepsUpToItAndReachesTheStepsItAdds() throws Exception {
        List<Row> rows = rows();
        assertTrue(rows.size() >= 7, "the sheet's starter table has a row per step, found " + rows.size());
        Path classes = instrumentedClasses();
        URL[] urls = {classes.toUri().toURL(), uri(Renderer.class).toURL()};
        Set<String> written = new TreeSet<>();
        Set<String> added = new TreeSet<>();
        List<String> problems = new ArrayList<>();
        // One class loader for every row: the probed code is the solution, so a row leaves nothing behind but the
        // steps it reached, which are cleared before the next.
        try (ChildFirst loader = new ChildFirst(urls, getClass().getClassLoader())) {
            @SuppressWarnings("unchecked")
            Set<String> reached = (Set<String>) Class.forName(PROBE, true, loader).getField("STEPS").get(null);
            Method main = Class.forName("viscomp.cli.Main", true, loader).getMethod("run", String[].class, PrintWriter.class,
                    PrintWriter.class);
            for (Row row : rows) {
                written.addAll(row.adds());
                for (String step : row.adds()) if (!added.add(step)) problems.add("line " + row.line() + ": " + step + " is added twice");
                Path out = dir.resolve("row" + row.line() + ".png");
                reached.clear();
                StringWriter err = new StringWriter();
                int code = (Integer) main.invoke(null, testArguments(row, out), new PrintWriter(new StringWriter()), new PrintWriter(err));
                Set<String> steps = new TreeSet<>(reached);
                String what = "line " + row.line() + " (" + String.join(" ", row.args()) + ")";
                if (code != 0 || !Files.isRegularFile(out)) problems.add(what + ": exit code " + code + ", " + err.toString().strip());
                Set<String> beyond = new TreeSet<>(steps);
                beyond.removeAll(written);
                if (!beyond.isEmpty()) problems.add(what + " needs " + beyond + ", which no row up to it adds");
                Set<String> unseen = new TreeSet<>(row.adds());
                unseen.removeAll(steps);
                if (!unseen.isEmpty()) problems.add(what + " says it adds " + unseen + ", but its render never reaches them");
            }
        }
        if (!problems.isEmpty()) fail("labs/13-raytrace.md, the starter scenes:\n  " + String.join("\n  ", problems));
    }

    @Test
    void theStarterTableCoversEveryRayTracerStepAndShowsAPictureOfEachScene() throws IOException {
        Set<String> added = new TreeSet<>();
        for (Row r : rows()) added.addAll(r.adds());
        Set<String> steps = new TreeSet<>();
        for (Path f : rayTracerSources()) {
            String text = Files.readString(f, StandardCharsets.UTF_8);
            for (SolutionRegions.Region r : SolutionRegions.parse(f.toString(), text).regions()) {
                String step = step(r);
                if (step != null && step.startsWith("raytrace-")) steps.add(step);
            }
        }
        assertEquals(steps, added, "the starter table adds every ray tracer step once");
        String block = block();
        try (Stream<Path> scenes = Files.list(PROJECT.resolve("scenes/starter"))) {
            for (Path scene : scenes.toList()) {
                assertTrue(block.contains("scenes/starter/" + scene.getFileName()),
                        scene.getFileName() + " is rendered in the sheet's table");
            }
        }
    }

    /** The row's render command, small (80 x 60, one thread), its picture into {@code out}, no --stats file. */
    private static String[] testArguments(Row row, Path out) {
        List<String> args = new ArrayList<>();
        for (int i = 0; i < row.args().size(); i++) {
            String a = row.args().get(i);
            if (a.equals("--stats")) {
                i++; // a file of counts the test does not need
            } else if (a.equals("--out")) {
                args.addAll(List.of("--out", out.toString()));
                i++;
            } else {
                args.add(a);
            }
        }
        args.set(1, PROJECT.resolve(args.get(1)).toString());
        args.addAll(List.of("--width", "80", "--height", "60", "--threads", "1"));
        return args.toArray(String[]::new);
    }

    private static String block() throws IOException {
        Matcher m = BLOCK.matcher(Files.readString(SHEET, StandardCharsets.UTF_8));
        assertTrue(m.find(), SHEET + " has no <!-- starter-scenes --> ... <!-- end starter-scenes --> block");
        return m.group(1);
    }

    /** The rows of the sheet's table: a render command and the steps it adds, in the table's order. */
    private static List<Row> rows() throws IOException {
        String text = Files.readString(SHEET, StandardCharsets.UTF_8);
        int blockStart = text.indexOf("<!-- starter-scenes");
        int firstLine = (int) text.substring(0, Math.max(blockStart, 0)).lines().count() + 2; // the block's first line
        List<Row> rows = new ArrayList<>();
        List<String> lines = block().lines().toList();
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i);
            Matcher command = COMMAND.matcher(line);
            if (!line.startsWith("|") || !command.find()) continue;
            Set<String> adds = new LinkedHashSet<>();
            Matcher steps = STEPS.matcher(line);
            while (steps.find()) {
                for (String k : steps.group(2).split(" and |, ")) adds.add(steps.group(1) + " step " + k);
            }
            rows.add(new Row(firstLine + i, Arrays.asList(command.group(1).split(" ")), adds));
        }
        return rows;
    }

    /** "raytrace-sphere step 1", from a region's stub message, or null for a region that is not a step. */
    private static String step(SolutionRegions.Region r) {
        for (String s : r.stub()) {
            Matcher m = STUB_STEP.matcher(s);
            if (m.find()) return m.group(1) + " step " + m.group(2);
        }
        return null;
    }

    private static List<Path> rayTracerSources() throws IOException {
        List<Path> files = new ArrayList<>();
        for (String pkg : List.of("raytrace", "sampling")) {
            try (Stream<Path> s = Files.walk(PROJECT.resolve("src/main/java/viscomp").resolve(pkg))) {
                s.filter(f -> f.toString().endsWith(".java")).sorted().forEach(files::add);
            }
        }
        return files;
    }

    /**
     * The ray tracer's and sampling's files with solution regions, compiled with a probe at the start of every
     * step's region (its code kept) and a region without a step replaced by its stub, as the skeleton has it.
     */
    private Path instrumentedClasses() throws IOException, InterruptedException {
        Path src = dir.resolve("src");
        Path out = dir.resolve("classes");
        Files.createDirectories(out);
        List<File> sources = new ArrayList<>();
        Path probe = src.resolve(PROBE.replace('.', '/') + ".java");
        Files.createDirectories(probe.getParent());
        Files.writeString(probe, "package viscomp.starterprobe;\n"
                + "public final class Reached {\n"
                + "    public static final java.util.Set<String> STEPS = java.util.concurrent.ConcurrentHashMap.newKeySet();\n"
                + "    public static void step(String step) { STEPS.add(step); }\n"
                + "}\n");
        sources.add(probe.toFile());
        for (Path f : rayTracerSources()) {
            String text = Files.readString(f, StandardCharsets.UTF_8);
            SolutionRegions.Parse parse = SolutionRegions.parse(f.toString(), text);
            if (parse.regions().isEmpty()) continue;
            List<String> lines = text.lines().toList();
            StringBuilder changed = new StringBuilder();
            int next = 0;
            for (SolutionRegions.Region r : parse.regions()) {
                for (int i = next; i < r.beginLine(); i++) changed.append(lines.get(i)).append('\n');
                String step = step(r);
                if (step == null) {
                    for (String s : r.stub()) changed.append(s).append('\n');
                    next = r.endLine();
                } else {
                    changed.append(PROBE).append(".step(\"").append(step).append("\");\n");
                    next = r.beginLine();
                }
            }
            for (int i = next; i < lines.size(); i++) changed.append(lines.get(i)).append('\n');
            Path copy = src.resolve(PROJECT.resolve("src/main/java").relativize(f));
            Files.createDirectories(copy.getParent());
            Files.writeString(copy, changed, StandardCharsets.UTF_8);
            sources.add(copy.toFile());
        }
        // javac in a JVM of its own with only the first JIT tier: half the CPU time of a cold javac in this one.
        String javac = Path.of(System.getProperty("java.home"), "bin", "javac").toString();
        String classpath = Path.of(uri(Renderer.class)).toString();
        List<String> command = new ArrayList<>(List.of(javac, "-J-XX:TieredStopAtLevel=1", "-d", out.toString(), "-classpath",
                classpath, "-proc:none", "-implicit:none", "-nowarn", "-g:none", "-encoding", "UTF-8"));
        for (File f : sources) command.add(f.toString());
        Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        String log = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertEquals(0, p.waitFor(), "the probed ray tracer compiles:\n" + log);
        return out;
    }

    private static java.net.URI uri(Class<?> c) {
        try {
            return c.getProtectionDomain().getCodeSource().getLocation().toURI();
        } catch (java.net.URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Defines every class of the project itself, the instrumented ones first; the rest (libraries, tests) from the parent. */
    static final class ChildFirst extends URLClassLoader {
        ChildFirst(URL[] urls, ClassLoader parent) {
            super(urls, parent);
        }

        @Override
        protected Class<?> loadClass(String name, boolean resolve) throws ClassNotFoundException {
            synchronized (getClassLoadingLock(name)) {
                Class<?> c = findLoadedClass(name);
                if (c == null && name.startsWith("viscomp.")) {
                    try {
                        c = findClass(name);
                    } catch (ClassNotFoundException e) {
                        // not the project's main code (a test class): the parent's
                    }
                }
                if (c == null) return super.loadClass(name, resolve);
                if (resolve) resolveClass(c);
                return c;
            }
        }
    }
}
