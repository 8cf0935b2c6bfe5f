package viscomp.bench;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.TimeUnit;

import org.knowm.xchart.XYChart;

import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.math.Vec3;

/**
 * {@code bench accel}'s side-by-side part: the kit and Sunflow 0.07 (its kd-tree, driven through its API by
 * {@link SunflowDriver}) on the same scenes, each system in child JVMs of its own, in turns (kit, Sunflow, kit,
 * Sunflow, ...), so that other work on a shared machine slows both alike.
 *
 * <ul>
 * <li><b>Warm</b>: each JVM renders {@code warmups + renders} times; the median of its last {@code renders} is its time
 * (the structure built: the kit's render time, Sunflow's render call after its first, which built its trees). The
 * ratio of a round is Sunflow's time over the kit's (above 1: the kit is faster); over the rounds, the median and
 * the range.</li>
 * <li><b>Cold</b>: whole processes, wall time from start to exit, reading the same OBJ file, building, rendering
 * once and writing a PNG: {@code java -jar viscomp-labs.jar render SCENE.yaml} against
 * {@code java -cp DRIVER:sunflow.jar:janino.jar SunflowDriver}. The ratio is the kit's time over Sunflow's.</li>
 * <li><b>Warm-up curve</b>: the time of each render of a fresh JVM, render number by number (the medians over the warm
 * JVMs of the bunny's shadow rays on one thread).</li>
 * </ul>
 *
 * <p>The meshes: the bunny (written as OBJ) and the bunny subdivided once (each triangle into four at its edges'
 * midpoints, 301,632 triangles: the same surface, the same view). Sunflow is found at {@code --set sunflow-jar=} (default
 * {@code /usr/share/java/sunflow.jar}, janino beside it); if it is missing, {@code apt-get install libsunflow-java} is
 * tried, and when that fails too the report says so and the part is skipped.
 */
final class SideBySide {
    /** The warm configurations' shaders, as the drivers name them. */
    static final List<String> SHADINGS = List.of("primary", "shadow");

    /** What the part measured, for the notes and the chart; {@code missing} says why it did not run (else null). */
    record Outcome(String missing, String table, XYChart curve, String summary, List<Row> rows) {}

    /** A CSV row: one system's warm time over the JVMs (each JVM's median) or its cold wall times. */
    record Row(String label, Timing timing, int triangles, int threads) {}

    /** A warm configuration: a mesh, a shading, a thread count. */
    record Warm(String mesh, String shading, int threads) {
        String label() {
            return mesh + ", " + (shading.equals("primary") ? "primary (constant)" : "shadow (diffuse + point light)") + ", "
                    + AccelBenchmark.threadsLabel(threads);
        }
    }

    private final BenchContext context;
    private final PrintWriter log;
    private final Path work;
    private final int jvms, warmups, renders, coldRuns, size;
    private final String accel;
    private final List<Integer> threadCounts;

    SideBySide(BenchContext context, Path work) {
        this.context = context;
        this.log = context.log();
        this.work = work;
        this.jvms = context.intParameter("sunflow-jvms", 3);
        this.warmups = context.intParameter("sunflow-warmups", 15);
        this.renders = context.intParameter("sunflow-renders", 5);
        this.coldRuns = context.intParameter("sunflow-cold-runs", 5);
        this.size = context.intParameter("sunflow-size", 512);
        this.accel = context.parameter("sunflow-accel", "bvh");
        int cores = Runtime.getRuntime().availableProcessors();
        this.threadCounts = Arrays.stream(AccelBenchmark.threadCounts(Math.min(cores, 2))).boxed().toList();
    }

    /** Sunflow's jar and janino's, found or installed; or the sentence why not. */
    record Sunflow(Path jar, Path janino, String missing) {}

    Sunflow locate() {
        Path jar = Path.of(context.parameter("sunflow-jar", "/usr/share/java/sunflow.jar"));
        Path janino = jar.resolveSibling("janino.jar");
        if (!Files.isRegularFile(jar)) {
            log.println("  Sunflow not found at " + jar + ": trying apt-get install -y libsunflow-java");
            log.flush();
            String tried = run(List.of("apt-get", "install", "-y", "-q", "libsunflow-java"));
            if (!Files.isRegularFile(jar)) {
                return new Sunflow(jar, janino, "Sunflow was not found at " + jar + " and could not be installed (" + tried
                        + "); install it with `sudo apt-get install libsunflow-java`, or give its jar with `--set sunflow-jar=PATH` "
                        + "(janino.jar beside it)");
            }
        }
        if (!Files.isRegularFile(janino)) {
            return new Sunflow(jar, janino, "Sunflow found at " + jar + " but not janino beside it (" + janino + ")");
        }
        return new Sunflow(jar, janino, null);
    }

    private static String run(List<String> command) {
        try {
            Process p = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
            if (!p.waitFor(10, TimeUnit.MINUTES)) {
                p.destroyForcibly();
                return String.join(" ", command) + " timed out";
            }
            return String.join(" ", command) + " exited with " + p.exitValue();
        } catch (IOException e) {
            return String.join(" ", command) + ": " + e.getMessage();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return "interrupted";
        }
    }

    Outcome run(TriangleMesh bunny) {
        Sunflow sunflow = locate();
        if (sunflow.missing() != null) {
            log.println("  side by side with Sunflow: not run: " + sunflow.missing());
            log.flush();
            return new Outcome(sunflow.missing(), null, null, null, List.of());
        }
        try {
            return measure(sunflow, bunny);
        } catch (IOException e) {
            String why = "the side-by-side runs failed: " + e.getMessage();
            log.println("  " + why);
            log.flush();
            return new Outcome(why, null, null, null, List.of());
        }
    }

    private Outcome measure(Sunflow sunflow, TriangleMesh bunny) throws IOException {
        Files.createDirectories(work);
        Map<String, Path> meshes = new LinkedHashMap<>();
        meshes.put("bunny", writeObj(bunny, work.resolve("bunny.obj")));
        TriangleMesh fine = subdivided(bunny);
        meshes.put("bunny x4", writeObj(fine, work.resolve("bunny-x4.obj")));
        Map<String, Integer> triangles = Map.of("bunny", bunny.triangleCount(), "bunny x4", fine.triangleCount());
        Vec3 centre = bunny.bounds().centre();
        String eye = xyz(new Vec3(0, 0, 2.435)), target = xyz(centre), light = xyz(centre.plus(new Vec3(1.5, 2.5, 3)));
        String driverPath = driverClassPath(sunflow);
        String kitPath = AccelBenchmark.classPath();

        // Warm: round after round, each configuration's kit JVM then its Sunflow JVM.
        List<Warm> warms = new ArrayList<>();
        for (String mesh : meshes.keySet())
            for (String shading : SHADINGS) for (int t : threadCounts) warms.add(new Warm(mesh, shading, t));
        Map<Warm, List<double[]>> kitRuns = new LinkedHashMap<>(), kitWhole = new LinkedHashMap<>(), sunflowRuns = new LinkedHashMap<>();
        Map<Warm, List<double[]>> kitCpu = new LinkedHashMap<>(), sunflowCpu = new LinkedHashMap<>();
        Map<Warm, long[]> kitCounts = new HashMap<>();
        int total = warmups + renders;
        for (int round = 0; round < jvms; round++) {
            for (Warm w : warms) {
                List<String> args = List.of(meshes.get(w.mesh()).toString(), w.shading(), String.valueOf(w.threads()),
                        String.valueOf(total),
                        String.valueOf(size), eye, target, light);
                List<String> kit = new ArrayList<>(List.of(java(), "-cp", kitPath, KitDriver.class.getName()));
                kit.addAll(args);
                kit.add(accel);
                List<String[]> kitLines = child(kit);
                kitRuns.computeIfAbsent(w, k -> new ArrayList<>()).add(column(kitLines, 1));
                kitWhole.computeIfAbsent(w, k -> new ArrayList<>()).add(column(kitLines, 0));
                kitCpu.computeIfAbsent(w, k -> new ArrayList<>()).add(column(kitLines, 5));
                kitCounts.put(w, new long[] {Long.parseLong(kitLines.get(0)[2]), Long.parseLong(kitLines.get(0)[3])});
                List<String> sf = new ArrayList<>(List.of(java(), "-cp", driverPath, SunflowDriver.class.getName()));
                sf.addAll(args);
                List<String[]> sfLines = child(sf);
                sunflowRuns.computeIfAbsent(w, k -> new ArrayList<>()).add(column(sfLines, 0));
                sunflowCpu.computeIfAbsent(w, k -> new ArrayList<>()).add(column(sfLines, 1));
                double kitMs = median(tail(last(kitRuns.get(w)), renders)), sfMs = median(tail(last(sunflowRuns.get(w)), renders));
                double kitCpuMs = median(tail(last(kitCpu.get(w)), renders)), sfCpuMs = median(tail(last(sunflowCpu.get(w)), renders));
                log.printf(Locale.ROOT,
                        "  warm %-52s round %d: kit %7.1f ms (CPU %7.1f), Sunflow %7.1f ms (CPU %7.1f), ratio %.2f (CPU %.2f)%n",
                        w.label(), round + 1, kitMs, kitCpuMs, sfMs, sfCpuMs, sfMs / kitMs, sfCpuMs / kitCpuMs);
                log.flush();
            }
        }

        // Cold: whole processes in turns.
        Map<String, double[]> coldKit = new LinkedHashMap<>(), coldSunflow = new LinkedHashMap<>();
        Map<String, double[]> coldKitCpu = new LinkedHashMap<>(), coldSunflowCpu = new LinkedHashMap<>();
        String jar = AccelBenchmark.jarFile();
        for (int round = 0; round < coldRuns; round++) {
            for (String mesh : meshes.keySet()) {
                Path scene = writeScene(work.resolve(mesh.replace(' ', '-') + ".yaml"), meshes.get(mesh), centre);
                for (int t : threadCounts) {
                    String key = mesh + ", " + AccelBenchmark.threadsLabel(t);
                    Path kitOut = work.resolve("kit-" + t + ".png"), sfOut = work.resolve("sunflow-" + t + ".png");
                    double[] kitMs = jar == null
                            ? new double[] {Double.NaN, Double.NaN}
                            : wall(List.of(java(), "-jar", jar, "render", scene.toString(), "--threads", String.valueOf(t), "--accel",
                                    accel,
                                    "--out", kitOut.toString()));
                    double[] sfMs = wall(List.of(java(), "-cp", driverPath, SunflowDriver.class.getName(), meshes.get(mesh).toString(),
                            "shadow", String.valueOf(t), "1", String.valueOf(size), eye, target, light, sfOut.toString()));
                    coldKit.computeIfAbsent(key, k -> new double[coldRuns])[round] = kitMs[0];
                    coldSunflow.computeIfAbsent(key, k -> new double[coldRuns])[round] = sfMs[0];
                    coldKitCpu.computeIfAbsent(key, k -> new double[coldRuns])[round] = kitMs[1];
                    coldSunflowCpu.computeIfAbsent(key, k -> new double[coldRuns])[round] = sfMs[1];
                    log.printf(Locale.ROOT, "  cold %-22s round %d: kit %7.0f ms (CPU %7.0f), Sunflow %7.0f ms (CPU %7.0f), ratio %.2f "
                            + "(CPU %.2f)%n", key, round + 1, kitMs[0], kitMs[1], sfMs[0], sfMs[1], kitMs[0] / sfMs[0], kitMs[1] / sfMs[1]);
                    log.flush();
                }
            }
        }
        List<Row> rows = new ArrayList<>();
        for (Warm w : warms) {
            rows.add(new Row("side by side, warm: kit " + accel + ", " + w.label(), perJvm(kitRuns.get(w)), triangles.get(w.mesh()),
                    w.threads()));
            rows.add(
                    new Row("side by side, warm: Sunflow, " + w.label(), perJvm(sunflowRuns.get(w)), triangles.get(w.mesh()), w.threads()));
            rows.add(new Row("side by side, warm CPU: kit " + accel + ", " + w.label(), perJvm(kitCpu.get(w)), triangles.get(w.mesh()),
                    w.threads()));
            rows.add(new Row("side by side, warm CPU: Sunflow, " + w.label(), perJvm(sunflowCpu.get(w)), triangles.get(w.mesh()),
                    w.threads()));
        }
        if (jar != null) {
            for (String key : coldKit.keySet()) {
                int t = key.endsWith("1 thread") ? 1 : threadCounts.get(threadCounts.size() - 1);
                int tris = triangles.get(key.substring(0, key.indexOf(',')));
                rows.add(new Row("side by side, cold process: kit " + accel + ", " + key, Timing.of(coldKit.get(key)), tris, t));
                rows.add(new Row("side by side, cold process: Sunflow, " + key, Timing.of(coldSunflow.get(key)), tris, t));
            }
        }
        Warm curve = new Warm("bunny", "shadow", 1);
        return new Outcome(null, table(warms, kitRuns, sunflowRuns, kitCpu, sunflowCpu, kitCounts, triangles, coldKit, coldSunflow,
                coldKitCpu, coldSunflowCpu, jar),
                curve(curve, kitRuns, kitWhole, sunflowRuns), steadiness(curve, kitRuns), rows);
    }

    /** The side-by-side table in Markdown: wall times and CPU times, each system's median and the ratios' median and range. */
    private String table(List<Warm> warms, Map<Warm, List<double[]>> kitRuns, Map<Warm, List<double[]>> sunflowRuns,
            Map<Warm, List<double[]>> kitCpu, Map<Warm, List<double[]>> sunflowCpu, Map<Warm, long[]> kitCounts,
            Map<String, Integer> triangles,
            Map<String, double[]> coldKit, Map<String, double[]> coldSunflow, Map<String, double[]> coldKitCpu,
            Map<String, double[]> coldSunflowCpu,
            String jar) {
        StringBuilder s = new StringBuilder();
        s.append(String.format(Locale.ROOT,
                "**Side by side with Sunflow 0.07 (its kd-tree), measured in this run** (the kit: `--accel %s`; "
                        + "%dx%d, one ray a pixel; each system in JVMs of its own, in turns; warm: the median of the last %d of %d renders in "
                        + "each of %d JVMs, the structure built; cold: %d whole processes each). Each cell: the median over the rounds, and "
                        + "the ratio's range. *CPU*: the process's CPU time in the render (all its threads; for cold, the whole process's, "
                        + "user + system), which other work on the machine disturbs far less than wall time. The targets: warm at least "
                        + "1.5, cold at most 0.67 (judged on wall time; in brackets on CPU time).%n%n",
                accel, size, size, renders, warmups + renders,
                jvms, coldRuns));
        s.append("| warm, structure built | triangles | kit ms | Sunflow ms | Sunflow / kit (range) | kit CPU ms | Sunflow CPU ms "
                + "| Sunflow / kit, CPU (range) | target 1.5 |\n|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
        for (Warm w : warms) {
            double[] kit = perJvmMedians(kitRuns.get(w)), sf = perJvmMedians(sunflowRuns.get(w));
            double[] kitC = perJvmMedians(kitCpu.get(w)), sfC = perJvmMedians(sunflowCpu.get(w));
            Timing r = Timing.of(ratios(sf, kit)), c = Timing.of(ratios(sfC, kitC));
            s.append(String.format(Locale.ROOT,
                    "| %s | %,d | %.0f | %.0f | %.2f (%.2f to %.2f) | %.0f | %.0f | %.2f (%.2f to %.2f) | %s (%s) |%n",
                    w.label(), triangles.get(w.mesh()), median(kit), median(sf), r.medianMillis(), r.minMillis(), r.maxMillis(),
                    median(kitC),
                    median(sfC), c.medianMillis(), c.minMillis(), c.maxMillis(), met(r.medianMillis() >= 1.5, r.medianMillis() / 1.5),
                    met(c.medianMillis() >= 1.5, c.medianMillis() / 1.5)));
        }
        s.append("\n| cold: read the OBJ, build, render once, write the PNG (diffuse, one light) | kit ms | Sunflow ms | kit / Sunflow "
                + "(range) | kit CPU ms | Sunflow CPU ms | kit / Sunflow, CPU (range) | target 0.67 |\n|---|---:|---:|---:|---:|---:|---:|---|\n");
        for (String key : coldKit.keySet()) {
            if (jar == null) {
                s.append("| ").append(key).append(" | not measured (the kit runs from classes, not its jar) | | | | | | |\n");
                continue;
            }
            double[] kit = coldKit.get(key), sf = coldSunflow.get(key), kitC = coldKitCpu.get(key), sfC = coldSunflowCpu.get(key);
            Timing r = Timing.of(ratios(kit, sf));
            String cpu = "not measured (no /usr/bin/time) | | |";
            String cpuMet = "";
            if (!Double.isNaN(kitC[0] + sfC[0])) {
                Timing c = Timing.of(ratios(kitC, sfC));
                cpu = String.format(Locale.ROOT, "%.0f | %.0f | %.2f (%.2f to %.2f)", median(kitC), median(sfC), c.medianMillis(),
                        c.minMillis(),
                        c.maxMillis());
                cpuMet = " (" + met(c.medianMillis() <= 0.67, 0.67 / c.medianMillis()) + ")";
            }
            s.append(String.format(Locale.ROOT, "| %s | %.0f | %.0f | %.2f (%.2f to %.2f) | %s | %s%s |%n", key, median(kit), median(sf),
                    r.medianMillis(), r.minMillis(), r.maxMillis(), cpu, met(r.medianMillis() <= 0.67, 0.67 / r.medianMillis()), cpuMet));
        }
        long[] c = kitCounts.get(new Warm("bunny", "shadow", 1));
        if (c != null) s.append(String.format(Locale.ROOT, "%nThe kit's bunny frame casts %,d shadow rays.%n", c[0]));
        return s.toString();
    }

    private double[] perJvmMedians(List<double[]> runs) {
        double[] v = new double[runs.size()];
        for (int i = 0; i < v.length; i++) v[i] = median(tail(runs.get(i), renders));
        return v;
    }

    private static double[] ratios(double[] a, double[] b) {
        double[] r = new double[a.length];
        for (int i = 0; i < r.length; i++) r[i] = a[i] / b[i];
        return r;
    }

    private static String met(boolean met, double fraction) {
        return met ? "met" : String.format(Locale.ROOT, "**missed** (%.0f%% of the way)", 100 * fraction);
    }

    /** The render number from which every render of the kit's fresh JVMs (medians) is within 10% of its steady time. */
    private String steadiness(Warm w, Map<Warm, List<double[]>> kitRuns) {
        double[] perRender = medians(kitRuns.get(w));
        double steady = median(tail(perRender, renders));
        int from = perRender.length;
        while (from > 1 && perRender[from - 2] <= 1.1 * steady) from--;
        return String.format(Locale.ROOT,
                "The kit's render time reaches within 10%% of its steady speed (%.0f ms) from render %d of a fresh "
                        + "JVM on (%s; the medians of %d JVMs; target: within 3).",
                steady, from, w.label(), jvms);
    }

    /** Time per render against render number for both systems. */
    private XYChart curve(Warm w, Map<Warm, List<double[]>> kitRuns, Map<Warm, List<double[]>> kitWhole,
            Map<Warm, List<double[]>> sunflowRuns) {
        double[] kit = medians(kitRuns.get(w)), whole = medians(kitWhole.get(w)), sf = medians(sunflowRuns.get(w));
        double[] n = new double[kit.length];
        for (int i = 0; i < n.length; i++) n[i] = i + 1;
        XYChart chart = LineCharts.chart("accel: time per render in a fresh JVM", "render number in the JVM (" + w.label() + ")",
                "ms per render (median of " + jvms + " JVMs)", false, true);
        LineCharts.line(chart, "kit (" + accel + "): build + render", n, whole, 0, false);
        LineCharts.line(chart, "kit (" + accel + "): render alone", n, kit, 0, true);
        LineCharts.line(chart, "Sunflow: render call (the first reads the OBJ and builds)", n, sf, 1, false);
        double min = Double.POSITIVE_INFINITY, max = 0;
        for (double[] v : List.of(kit, whole, sf)) for (double x : v) {
            min = Math.min(min, x);
            max = Math.max(max, x);
        }
        LineCharts.decades(chart, 1, n.length, min, max);
        return chart;
    }

    /** Per render number, the median over the JVMs. */
    private static double[] medians(List<double[]> runs) {
        int n = runs.get(0).length;
        double[] out = new double[n];
        for (int i = 0; i < n; i++) {
            double[] v = new double[runs.size()];
            for (int j = 0; j < runs.size(); j++) v[j] = runs.get(j)[i];
            out[i] = median(v);
        }
        return out;
    }

    // --- the child processes ---

    private static String java() { return Path.of(System.getProperty("java.home"), "bin", "java").toString(); }

    /** Runs a child JVM to its end and returns its output's lines split at blanks; fails with its output if it fails. */
    private static List<String[]> child(List<String> command) throws IOException {
        Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        String out;
        try (InputStream in = p.getInputStream()) {
            out = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
        int code = waitFor(p);
        if (code != 0) throw new IOException("child JVM exited with " + code + ": " + String.join(" ", command) + "\n" + out);
        List<String[]> lines = new ArrayList<>();
        for (String line : out.split("\n"))
            if (!line.isBlank() && Character.isDigit(line.trim().charAt(0))) lines.add(line.trim().split("\\s+"));
        return lines;
    }

    /**
     * A whole process's wall time in ms, from start to exit (its output discarded), and its CPU time (user + system, by
     * {@code /usr/bin/time} when there is one; else NaN).
     */
    private double[] wall(List<String> command) throws IOException {
        Path cpuFile = work.resolve("cpu.txt");
        Files.deleteIfExists(cpuFile);
        boolean timed = Files.isExecutable(Path.of("/usr/bin/time"));
        List<String> run = new ArrayList<>();
        if (timed) run.addAll(List.of("/usr/bin/time", "-f", "%U %S", "-o", cpuFile.toString()));
        run.addAll(command);
        long start = System.nanoTime();
        Process p = new ProcessBuilder(run).redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        int code = waitFor(p);
        double ms = (System.nanoTime() - start) / 1e6;
        if (code != 0) throw new IOException("exited with " + code + ": " + String.join(" ", command));
        double cpu = Double.NaN;
        if (timed && Files.isRegularFile(cpuFile)) {
            String[] t = Files.readString(cpuFile).trim().split("\\s+");
            cpu = 1000 * (Double.parseDouble(t[t.length - 2]) + Double.parseDouble(t[t.length - 1]));
        }
        return new double[] {ms, cpu};
    }

    private static int waitFor(Process p) throws IOException {
        try {
            return p.waitFor();
        } catch (InterruptedException e) {
            p.destroyForcibly();
            Thread.currentThread().interrupt();
            throw new IOException("interrupted");
        }
    }

    /**
     * Sunflow's benchmark-only class path: a folder holding {@link SunflowDriver}'s classes alone (copied out of the kit),
     * sunflow.jar and janino; none of the kit's own classes or libraries.
     */
    private String driverClassPath(Sunflow sunflow) throws IOException {
        Path classes = work.resolve("sunflow-driver");
        String prefix = SunflowDriver.class.getName().replace('.', '/');
        for (String name : List.of(prefix + ".class", prefix + "$Api.class")) {
            try (InputStream in = SunflowDriver.class.getClassLoader().getResourceAsStream(name)) {
                if (in == null) throw new IOException("class file not found: " + name);
                Path to = classes.resolve(name);
                Files.createDirectories(to.getParent());
                Files.write(to, in.readAllBytes());
            }
        }
        return String.join(java.io.File.pathSeparator, classes.toString(), sunflow.jar().toString(), sunflow.janino().toString());
    }

    // --- the scenes ---

    private static String xyz(Vec3 v) { return (float) v.x() + "," + (float) v.y() + "," + (float) v.z(); }

    /** The kit's scene file for the cold runs: the drivers' view, the diffuse shader, one point light. */
    private Path writeScene(Path file, Path obj, Vec3 centre) throws IOException {
        Vec3 light = centre.plus(new Vec3(1.5, 2.5, 3));
        String yaml = String.format(Locale.ROOT, "# bench accel's cold run: the Sunflow driver's scene%n"
                + "camera: {eye: [0, 0, 2.435], lookAt: [%s], up: [0, 1, 0], fov: 30}%n"
                + "render: {width: %d, height: %d, maxDepth: 0}%n"
                + "materials:%n  grey: {diffuse: [0.8, 0.8, 0.8]}%n"
                + "lights:%n  - point: {position: [%s], color: 1}%n"
                + "shapes:%n  - mesh: {file: %s, material: grey}%n", xyz(centre).replace(",", ", "), size, size,
                xyz(light).replace(",", ", "), obj.getFileName());
        Files.writeString(file, yaml);
        return file;
    }

    /** The mesh as an OBJ file (vertices as floats, faces), which both systems read. */
    static Path writeObj(TriangleMesh mesh, Path file) throws IOException {
        double[] corners = mesh.corners();
        try (Writer w = Files.newBufferedWriter(file)) {
            // corners: 9 doubles a triangle; vertices are written once per position (shared) by an index map.
            Map<List<Float>, Integer> index = new HashMap<>();
            StringBuilder faces = new StringBuilder();
            int[] face = new int[3];
            for (int t = 0; t < corners.length / 9; t++) {
                for (int c = 0; c < 3; c++) {
                    List<Float> key = List.of((float) corners[9 * t + 3 * c], (float) corners[9 * t + 3 * c + 1],
                            (float) corners[9 * t + 3 * c + 2]);
                    Integer i = index.get(key);
                    if (i == null) {
                        i = index.size() + 1;
                        index.put(key, i);
                        w.write("v " + key.get(0) + " " + key.get(1) + " " + key.get(2) + "\n");
                    }
                    face[c] = i;
                }
                faces.append("f ").append(face[0]).append(' ').append(face[1]).append(' ').append(face[2]).append('\n');
            }
            w.write(faces.toString());
        }
        return file;
    }

    /** Each triangle into four at its edges' midpoints (the same surface, four times the triangles). */
    static TriangleMesh subdivided(TriangleMesh mesh) {
        double[] c = mesh.corners();
        int n = c.length / 9;
        double[] positions = new double[n * 4 * 9];
        int[] triangles = new int[n * 4 * 3];
        int p = 0, t = 0;
        for (int k = 0; k < n; k++) {
            double[] a = Arrays.copyOfRange(c, 9 * k, 9 * k + 3), b = Arrays.copyOfRange(c, 9 * k + 3, 9 * k + 6),
                    d = Arrays.copyOfRange(c, 9 * k + 6, 9 * k + 9);
            double[] ab = mid(a, b), bd = mid(b, d), da = mid(d, a);
            for (double[][] tri : new double[][][] {{a, ab, da}, {ab, b, bd}, {da, bd, d}, {ab, bd, da}}) {
                for (double[] v : tri) {
                    System.arraycopy(v, 0, positions, 3 * p, 3);
                    triangles[t++] = p++;
                }
            }
        }
        return new TriangleMesh(positions, triangles, null, null, viscomp.raytrace.math.Transform.IDENTITY);
    }

    private static double[] mid(double[] a, double[] b) { return new double[] {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}; }

    // --- small numbers ---

    /** Each JVM's median of its last renders, as a timing over the JVMs. */
    private Timing perJvm(List<double[]> runs) {
        double[] v = new double[runs.size()];
        for (int i = 0; i < v.length; i++) v[i] = median(tail(runs.get(i), renders));
        return Timing.of(v);
    }

    private static double[] column(List<String[]> lines, int k) {
        double[] v = new double[lines.size()];
        for (int i = 0; i < v.length; i++) v[i] = Double.parseDouble(lines.get(i)[k]);
        return v;
    }

    private static double[] last(List<double[]> runs) { return runs.get(runs.size() - 1); }

    private static double[] tail(double[] v, int n) { return Arrays.copyOfRange(v, Math.max(0, v.length - n), v.length); }

    private static double median(double[] v) { return Timing.of(v).medianMillis(); }
}
