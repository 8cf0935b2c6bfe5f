package viscomp.bench;

import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.DoubleSupplier;
import java.util.function.Function;

import org.knowm.xchart.XYChart;

import viscomp.BadInputException;
import viscomp.raytrace.accel.Accelerator;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.accel.Bvh;
import viscomp.raytrace.accel.KdTree;
import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.accel.TraversalScratch;
import viscomp.raytrace.camera.Camera;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.light.Attenuation;
import viscomp.raytrace.light.Light;
import viscomp.raytrace.light.PointLight;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.render.RenderOptions;
import viscomp.raytrace.render.RenderResult;
import viscomp.raytrace.render.RenderStats;
import viscomp.raytrace.render.Renderer;
import viscomp.raytrace.scene.CameraSpec;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;
import viscomp.raytrace.scene.SceneObject;

/**
 * {@code bench accel}: the acceleration structures on DESIGN.md's performance anchor (the bunny, pinhole at
 * (0, 0, 2.435) looking at the centre of its box, up +y, 30 degrees, 512 x 512, one primary ray a pixel; a
 * constant shader, and a diffuse one with one point light for the shadow rays), and on tessellated spheres of
 * 1k to 1M triangles: build time, render time, rays per second, primitive and box tests per ray, memory per
 * triangle, 1 thread against all cores; and side by side with Sunflow's kd-tree, measured in the same run ({@link SideBySide}).
 *
 * <p>Renders go through {@link Renderer} (the times are its {@code renderMillis}: the structure already built,
 * as Sunflow's are); the scaling runs time the closest-hit kernel alone on one thread. Brute force
 * renders the same view smaller ({@code none-size}, default 64 x 64), its per-ray numbers compare directly.
 *
 * <p>Parameters ({@code --set KEY=VALUE}): {@code size} (512; quick 48), {@code none-size} (64; quick 12),
 * {@code max-triangles} (1000000; quick 4000), {@code scaling-size} (256; quick 32), {@code mesh}
 * (scenes/meshes/bunny.off; quick teapot.obj), {@code cold} (true: fresh-JVM builds in child processes; quick false),
 * {@code sunflow} (true: the side-by-side part, {@link SideBySide}, whose own parameters start with {@code sunflow-}; quick
 * false), {@code parts} ({@code all}; {@code sunflow}: the side-by-side part alone; {@code kit}: all but it).
 */
public final class AccelBenchmark implements Benchmark {
    /** The Markdown description's format: the mesh, its triangles, the sizes of the renders and of the scaling runs. */
    private static final String DESCRIPTION = "`%s` (%,d triangles), DESIGN.md's view: pinhole at (0, 0, 2.435) looking at the "
            + "centre of the mesh's box, up +y, 30 degree field of view, %dx%d, one primary ray a pixel; *primary*: a constant "
            + "shader (no light), *shadow*: a diffuse shader and one point light at (1.5, 2.5, 3) (a shadow ray for every lit "
            + "point). Renders through `Renderer` (the time is its render time, the structure already built); brute force "
            + "(`none`) renders the same view at %dx%d. Scaling: a unit sphere tessellated into 1k to %s triangles seen "
            + "whole at %dx%d, the closest-hit kernel alone on one thread. Configurations of each part are timed in turns.";

    @Override
    public String name() { return "accel"; }

    @Override
    public String description() {
        return "BVH, kd-tree and brute force on DESIGN.md's bunny view and on spheres of 1k to 1M triangles: build and render time, "
                + "tests per ray, memory";
    }

    /** A row's numbers, NaN where they do not apply. */
    record Numbers(double triangles, double threads, double buildMillis, double rays, double raysPerSecond, double nsPerRay,
            double sphereNsPerRay, double primitivePerRay, double boxPerRay, double bytesPerTriangle, double speedup) {
        double[] values() {
            return new double[] {triangles, threads, buildMillis, rays, raysPerSecond, nsPerRay, sphereNsPerRay, primitivePerRay, boxPerRay,
                    bytesPerTriangle, speedup};
        }

        /** A build's row. */
        static Numbers build(int triangles, int threads, double millis, double bytesPerTriangle, double speedup) {
            return new Numbers(triangles, threads, millis, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN,
                    bytesPerTriangle, speedup);
        }
    }

    /** What {@code --set} may change, checked. */
    record Parameters(int size, int noneSize, int maxTriangles, int scalingSize, boolean cold, Path mesh, boolean kitParts,
            boolean sunflow) {
        static Parameters of(BenchContext context) {
            boolean quick = context.quick();
            Parameters p = new Parameters(context.intParameter("size", quick ? 48 : 512),
                    context.intParameter("none-size", quick ? 12 : 64), context.intParameter("max-triangles", quick ? 4000 : 1_000_000),
                    context.intParameter("scaling-size", quick ? 32 : 256),
                    Boolean.parseBoolean(context.parameter("cold", quick ? "false" : "true")),
                    Path.of(context.parameter("mesh", quick ? "scenes/meshes/teapot.obj" : "scenes/meshes/bunny.off")),
                    !context.parameter("parts", "all").equals("sunflow"),
                    !context.parameter("parts", "all").equals("kit")
                            && Boolean.parseBoolean(context.parameter("sunflow", quick ? "false" : "true")));
            if (!List.of("all", "kit", "sunflow").contains(context.parameter("parts", "all"))) {
                throw new BadInputException("--set parts=all|kit|sunflow");
            }
            if (p.size < 8 || p.noneSize < 4 || p.scalingSize < 8 || p.maxTriangles < 1000) {
                throw new BadInputException("--set size >= 8, none-size >= 4, scaling-size >= 8, max-triangles >= 1000");
            }
            if (!Files.isRegularFile(p.mesh)) {
                throw new BadInputException(p.mesh, "mesh file not found (run from the project folder or --set mesh=FILE)");
            }
            return p;
        }

        /** DESIGN.md's anchor: the bunny at 512 x 512, the view Sunflow's numbers are for. */
        boolean isAnchor() {
            return size == 512 && isBunny();
        }

        boolean isBunny() { return mesh.getFileName().toString().equals("bunny.off"); }
    }

    /** A configuration of part 1: a structure built over the mesh on some threads. */
    record Build(AcceleratorKind kind, int threads) {
        String label() { return kind.id() + " build, " + threadsLabel(threads); }
    }

    /** The two shaders of the renders: a constant one (primary rays only) and a diffuse one with a point light (shadow rays). */
    enum Shading {
        PRIMARY("primary", "constant shader"), SHADOW("shadow", "diffuse, a point light");

        final String id, caption;

        Shading(String id, String caption) {
            this.id = id;
            this.caption = caption;
        }
    }

    /** A configuration of part 2: a render of the mesh; brute force renders it at {@code size} (smaller). */
    record Render(AcceleratorKind kind, Shading shading, int threads, int size) {
        String label() {
            String small = kind == AcceleratorKind.NONE ? " (" + size + "x" + size + ")" : "";
            return kind.id() + " " + shading.id + ", " + threadsLabel(threads) + small;
        }

        /** The same render on one thread. */
        Render onOneThread() { return new Render(kind, shading, 1, size); }
    }

    /** A configuration of part 3: a sphere of {@code triangles} built on some threads, or traced (the closest-hit kernel, 1 thread). */
    record Sphere(AcceleratorKind kind, boolean trace, int threads, int triangles) {
        String label() {
            return kind.id() + (trace ? " trace, 1 thread" : " build, " + threadsLabel(threads)) + ", sphere " + trianglesLabel(triangles);
        }
    }

    @Override
    public BenchResult run(BenchContext context) { return new Run(context, Parameters.of(context)).run(); }

    /** One run of the benchmark: its parts in order, each adding its rows; what the notes need is kept in the fields. */
    private final class Run {
        final BenchContext context;
        final Parameters p;
        final PrintWriter log;
        final int cores = Runtime.getRuntime().availableProcessors();
        final TriangleMesh mesh;
        final int n;
        final BenchResult.Builder result;
        /** Part 1: the build times, the structures the builds made, and this JVM's first build before any warm-up. */
        Map<Build, Timing> builds;
        final Map<Build, Accelerator> built = new LinkedHashMap<>();
        double firstBuild;
        /** Part 2: the render times and results. */
        Map<Render, Timing> renders;
        final Map<Render, RenderResult> rendered = new LinkedHashMap<>();
        /** Part 3: per structure, a value per sphere size: ns per ray and the build times on 1 thread and on all cores. */
        double[] triangleCounts;
        final Map<String, double[]> scaling = new LinkedHashMap<>();
        /** Part 4: fresh-JVM builds (NaN: not measured). */
        double coldBvh = Double.NaN, coldKd = Double.NaN;

        Run(BenchContext context, Parameters p) {
            this.context = context;
            this.p = p;
            this.log = context.log();
            this.mesh = BenchMeshes.read(p.mesh());
            this.n = mesh.triangleCount();
            this.result = header();
        }

        BenchResult run() {
            log.printf(Locale.ROOT, "accel: %s, %,d triangles, %dx%d, %d cores%n", p.mesh(), n, p.size(), p.size(), cores);
            log.flush();
            if (p.kitParts()) {
                builds();
                renders();
                scaling();
                if (p.cold()) {
                    coldBvh = coldBuild("bvh", p.mesh(), 1, context.runs(), log);
                    coldKd = coldBuild("kdtree", p.mesh(), 1, context.runs(), log);
                }
                charts();
                result.note(targets());
                result.note(structures());
            }
            sideBySide();
            return result.build();
        }

        private BenchResult.Builder header() {
            String upTo = p.maxTriangles() >= 1_000_000 ? (p.maxTriangles() / 1_000_000) + "M" : p.maxTriangles() / 1000 + "k";
            return BenchResult.builder(name(), "acceleration structures: build, trace, tests per ray, memory", context)
                    .description(String.format(Locale.ROOT, DESCRIPTION, p.mesh().getFileName(), n, p.size(), p.size(), p.noneSize(),
                            p.noneSize(), upTo, p.scalingSize(), p.scalingSize()))
                    .column("triangles", "triangles", 0)
                    .column("threads", "threads", 0)
                    .column("build_ms", "build ms (median)", 1)
                    .column("rays", "rays", 0)
                    .column("mrays_per_s", "M rays/s", 2)
                    .column("ns_per_ray", "ns per ray", 0)
                    .column("sphere_ns_per_ray", "ns per ray (sphere kernel)", 0)
                    .column("primitive_tests_per_ray", "primitive tests per ray", 2)
                    .column("box_tests_per_ray", "box tests per ray", 2)
                    .column("bytes_per_triangle", "bytes per triangle", 1)
                    .column("speedup", "speed-up over 1 thread", 2)
                    .plot("", "accel: time per ray against primitive tests per ray (bunny)", "primitive_tests_per_ray", "ns_per_ray",
                            true, true);
        }

        /** Part 5: side by side with Sunflow, in child JVMs; its table, warm-up curve and rows (or why it did not run). */
        private void sideBySide() {
            if (!p.sunflow()) {
                result.note("**Side by side with Sunflow**: not run in this run (`--set sunflow=true`; off with `--quick`).");
                return;
            }
            if (!p.isBunny()) {
                result.note("**Side by side with Sunflow**: not run: its scenes are the bunny's (`--set mesh=scenes/meshes/bunny.off`).");
                return;
            }
            SideBySide.Outcome o = new SideBySide(context, Path.of(System.getProperty("java.io.tmpdir"), "viscomp-bench-sunflow"))
                    .run(mesh);
            if (o.missing() != null) {
                result.note("**Side by side with Sunflow: not run**: " + o.missing() + ".");
                return;
            }
            o.rows().forEach(
                    r -> result.row(r.label(), r.timing(), new Numbers(r.triangles(), r.threads(), Double.NaN, Double.NaN, Double.NaN,
                            Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN).values()));
            result.note(o.table());
            result.note(o.summary());
            result.chart("warmup", r -> o.curve());
        }

        /** Part 1: builds of the mesh, warm, timed in turns. */
        private void builds() {
            List<Shape> shapes = List.of(mesh);
            Map<Build, DoubleSupplier> runs = new LinkedHashMap<>();
            for (AcceleratorKind kind : List.of(AcceleratorKind.BVH, AcceleratorKind.KDTREE)) {
                for (int t : threadCounts(cores)) {
                    Build b = new Build(kind, t);
                    runs.put(b, () -> {
                        long start = System.nanoTime();
                        built.put(b, build(kind, shapes, t));
                        return (System.nanoTime() - start) / 1e6;
                    });
                }
            }
            firstBuild = measureOnce(() -> build(AcceleratorKind.BVH, shapes, 1)); // before the warm-ups: this JVM's first
            log.printf(Locale.ROOT, "  first BVH build in this JVM (1 thread): %.1f ms%n", firstBuild);
            builds = timeInTurns(runs, Build::label);
            builds.forEach((b, timing) -> {
                double one = builds.get(new Build(b.kind(), 1)).medianMillis();
                result.row(b.label(), timing, Numbers.build(n, b.threads(), timing.medianMillis(), bytesPerTriangle(built.get(b), n),
                        one / timing.medianMillis()).values());
            });
        }

        /**
         * Part 2: renders of the mesh, primary and shadow, 1 thread and all cores. DESIGN.md's view for the bunny (about 1
         * unit across); another mesh is seen the same way, distances scaled by its size.
         */
        private void renders() {
            Vec3 centre = mesh.bounds().centre(), diagonal = mesh.bounds().diagonal();
            double scale = p.isBunny() ? 1 : Math.max(diagonal.x(), Math.max(diagonal.y(), diagonal.z()));
            Vec3 eye = p.isBunny() ? new Vec3(0, 0, 2.435) : centre.plus(new Vec3(0, 0, 2.435 * scale));
            Vec3 lightPosition = centre.plus(new Vec3(1.5, 2.5, 3).times(scale));
            Map<Shading, Scene> scenes = Map.of(
                    Shading.PRIMARY, bunnyScene(mesh, eye, centre, p.size(),
                            Material.builder("constant").ambient(viscomp.raytrace.math.Color.gray(0.8)).build(), List.of()),
                    Shading.SHADOW, bunnyScene(mesh, eye, centre, p.size(),
                            Material.builder("diffuse").diffuse(viscomp.raytrace.math.Color.gray(0.8)).build(),
                            List.of(new PointLight(lightPosition, viscomp.raytrace.math.Color.WHITE, Attenuation.NONE))));
            Map<Render, DoubleSupplier> runs = new LinkedHashMap<>();
            for (AcceleratorKind kind : List.of(AcceleratorKind.BVH, AcceleratorKind.KDTREE, AcceleratorKind.NONE)) {
                for (Shading shading : Shading.values()) {
                    for (int t : threadCounts(cores)) {
                        Render r = new Render(kind, shading, t, kind == AcceleratorKind.NONE ? p.noneSize() : p.size());
                        Scene scene = scenes.get(shading);
                        if (kind == AcceleratorKind.NONE) {
                            scene = scene.withSettings(scene.settings().toBuilder().size(r.size(), r.size()).build());
                        }
                        Scene s = scene;
                        runs.put(r, () -> {
                            RenderResult done = Renderer.render(s, new RenderOptions(t, kind), null);
                            rendered.put(r, done);
                            return done.stats().renderMillis();
                        });
                    }
                }
            }
            renders = timeInTurns(runs, Render::label);
            renders.forEach((r, timing) -> {
                RenderStats st = rendered.get(r).stats();
                double ms = timing.medianMillis();
                double rays = st.totalRays();
                double bytes = r.kind() == AcceleratorKind.NONE ? 0 : bytesPerTriangle(built.get(new Build(r.kind(), 1)), n);
                double one = renders.get(r.onOneThread()).medianMillis();
                result.row(r.label(), timing, new Numbers(n, st.threads(), Double.NaN, rays, rays / ms / 1e3, ms * 1e6 / rays, Double.NaN,
                        st.counts().tests.primitive / rays, st.counts().tests.box / rays, bytes, one / ms).values());
            });
        }

        /** Part 3: spheres of 1k to maxTriangles triangles, the closest-hit kernel on one thread; builds on 1 thread and all cores. */
        private void scaling() {
            List<Integer> sizes = new ArrayList<>();
            for (int t = 1000; t <= p.maxTriangles(); t *= 4) sizes.add(t);
            if (sizes.get(sizes.size() - 1) < p.maxTriangles() && p.maxTriangles() >= 1_000_000) sizes.add(p.maxTriangles());
            for (AcceleratorKind kind : List.of(AcceleratorKind.BVH, AcceleratorKind.KDTREE)) {
                scaling.put(kind.id() + " ns per ray", new double[sizes.size()]);
                scaling.put(kind.id() + " build 1 thread", new double[sizes.size()]);
                scaling.put(kind.id() + " build " + threadsLabel(cores), new double[sizes.size()]);
            }
            int side = p.scalingSize();
            Camera camera = new Camera(new Vec3(0, 0.4, 3), Vec3.ZERO, Vec3.Y, 45, FovAxis.HORIZONTAL, side, side);
            Ray[] rays = new Ray[side * side];
            for (int y = 0; y < side; y++) for (int x = 0; x < side; x++) rays[y * side + x] = camera.ray(x + 0.5, y + 0.5);
            for (int i = 0; i < sizes.size(); i++) sphere(i, TessellatedSphere.of(sizes.get(i)), rays);
            triangleCounts = sizes.stream().mapToDouble(size -> TessellatedSphere.of(size).triangleCount()).toArray();
        }

        /** Part 3 for the {@code i}-th sphere: its builds first, then the traces on the trees the last builds made. */
        private void sphere(int i, TriangleMesh sphere, Ray[] rays) {
            List<Shape> shapes = List.of(sphere);
            int tris = sphere.triangleCount();
            log.printf(Locale.ROOT, "  sphere of %,d triangles%n", tris);
            log.flush();
            Map<Sphere, DoubleSupplier> buildRuns = new LinkedHashMap<>(), traceRuns = new LinkedHashMap<>();
            Map<AcceleratorKind, Accelerator> trees = new LinkedHashMap<>();
            Map<Sphere, RayCounters> counts = new LinkedHashMap<>();
            for (AcceleratorKind kind : List.of(AcceleratorKind.BVH, AcceleratorKind.KDTREE)) {
                for (int t : threadCounts(cores)) {
                    buildRuns.put(new Sphere(kind, false, t, tris), () -> {
                        long start = System.nanoTime();
                        Accelerator a = build(kind, shapes, t);
                        double ms = (System.nanoTime() - start) / 1e6;
                        trees.put(kind, a);
                        return ms;
                    });
                }
                Sphere trace = new Sphere(kind, true, 1, tris);
                traceRuns.put(trace, () -> {
                    Accelerator a = trees.get(kind);
                    RayCounters c = new RayCounters();
                    TraversalScratch traversal = new TraversalScratch();
                    Hit hit = new Hit();
                    long start = System.nanoTime();
                    for (Ray ray : rays) a.closestHit(ray, 0, hit.reset(Double.POSITIVE_INFINITY), c, traversal);
                    double ms = (System.nanoTime() - start) / 1e6;
                    counts.put(trace, c);
                    return ms;
                });
            }
            // Builds first, then the traces on the trees the last builds made: a build's garbage (and the collector's
            // concurrent work on two cores) must not land in a trace's time, so the heap is settled in between.
            Map<Sphere, Timing> times = new LinkedHashMap<>(timeInTurns(buildRuns, Sphere::label));
            System.gc();
            times.putAll(timeInTurns(traceRuns, Sphere::label));
            times.forEach((config, timing) -> {
                AcceleratorKind kind = config.kind();
                double ms = timing.medianMillis();
                double bytes = bytesPerTriangle(trees.get(kind), tris);
                if (config.trace()) {
                    RayCounters c = counts.get(config);
                    double count = rays.length;
                    scaling.get(kind.id() + " ns per ray")[i] = ms * 1e6 / count;
                    result.row(config.label(), timing, new Numbers(tris, 1, Double.NaN, count, count / ms / 1e3, Double.NaN,
                            ms * 1e6 / count, c.tests.primitive / count, c.tests.box / count, bytes, Double.NaN).values());
                } else {
                    scaling.get(kind.id() + " build " + threadsLabel(config.threads()))[i] = ms;
                    double oneMs = times.get(new Sphere(kind, false, 1, tris)).medianMillis();
                    result.row(config.label(), timing, Numbers.build(tris, config.threads(), ms, bytes, oneMs / ms).values());
                }
            });
        }

        /** The scaling and build charts, and the rendered frames. */
        private void charts() {
            Map<String, double[]> nsPerRay = Map.of("bvh", scaling.get("bvh ns per ray"), "kdtree", scaling.get("kdtree ns per ray"));
            result.chart("scaling", r -> lineChart("accel: time per ray against triangles (sphere, closest hit, 1 thread)", "triangles",
                    "ns per ray", triangleCounts, nsPerRay));
            Map<String, double[]> buildSeries = new LinkedHashMap<>();
            for (String k : scaling.keySet()) if (k.contains("build")) buildSeries.put(k, scaling.get(k));
            result.chart("build", r -> lineChart("accel: build time against triangles (sphere)", "triangles", "build ms", triangleCounts,
                    buildSeries));
            int[] counts = threadCounts(cores);
            result.image("bunny", montage(counts[counts.length - 1]));
        }

        /** The rendered frames of the last thread count: each structure's primary and shadow image, labelled. */
        private BufferedImage montage(int threads) {
            List<Render> frames = new ArrayList<>();
            for (AcceleratorKind kind : List.of(AcceleratorKind.BVH, AcceleratorKind.KDTREE)) {
                for (Shading shading : Shading.values()) frames.add(new Render(kind, shading, threads, p.size()));
            }
            BufferedImage first = rendered.get(frames.get(0)).image();
            int w = first.getWidth(), h = first.getHeight(), label = 22;
            BufferedImage out = new BufferedImage(w * frames.size(), h + label, BufferedImage.TYPE_INT_RGB);
            Graphics2D g = out.createGraphics();
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, out.getWidth(), out.getHeight());
            g.setColor(Color.BLACK);
            g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 14));
            for (int i = 0; i < frames.size(); i++) {
                g.drawImage(rendered.get(frames.get(i)).image(), i * w, label, null);
                g.drawString(frames.get(i).kind().id() + " " + frames.get(i).shading().caption, i * w + 6, 16);
            }
            g.dispose();
            return out;
        }

        /** The BVH render's speed-up from 1 thread to all cores: of the medians, or of the fastest runs. */
        private double speedup(Shading shading, boolean fastest) {
            Timing one = renders.get(new Render(AcceleratorKind.BVH, shading, 1, p.size()));
            Timing all = renders.get(new Render(AcceleratorKind.BVH, shading, cores, p.size()));
            return fastest ? one.minMillis() / all.minMillis() : one.medianMillis() / all.medianMillis();
        }

        private double renderMillis(AcceleratorKind kind, Shading shading, int threads) {
            return renders.get(new Render(kind, shading, threads, p.size())).medianMillis();
        }

        private double fastestRenderMillis(AcceleratorKind kind, Shading shading, int threads) {
            return renders.get(new Render(kind, shading, threads, p.size())).minMillis();
        }

        /** The targets, each with what this run measured. */
        private String targets() {
            String meshName = p.mesh().getFileName().toString();
            RenderStats bvhStats = rendered.get(new Render(AcceleratorKind.BVH, Shading.PRIMARY, 1, p.size())).stats();
            RenderStats noneStats = rendered.get(new Render(AcceleratorKind.NONE, Shading.PRIMARY, 1, p.noneSize())).stats();
            double bvhPrimPerRay = bvhStats.counts().tests.primitive / (double) bvhStats.totalRays();
            double bvhBoxPerRay = bvhStats.counts().tests.box / (double) bvhStats.totalRays();
            double nonePrimPerRay = noneStats.counts().tests.primitive / (double) noneStats.totalRays();
            double bvhBuild1 = builds.get(new Build(AcceleratorKind.BVH, 1)).medianMillis();
            double bytes = bytesPerTriangle(built.get(new Build(AcceleratorKind.BVH, 1)), n);
            double[] ns = scaling.get("bvh ns per ray"), kdNs = scaling.get("kdtree ns per ray");
            double growth = ns[ns.length - 1] / ns[0], kdGrowth = kdNs[kdNs.length - 1] / kdNs[0];
            StringBuilder t = new StringBuilder("**The issue's targets** (this run):\n\n| target | measured | met |\n|---|---:|---|\n");
            target(t, "at least 1000x fewer primitive tests per ray than brute force (" + meshName + ", primary)", ">= 1000",
                    nonePrimPerRay / bvhPrimPerRay >= 1000,
                    String.format(Locale.ROOT, "%.0fx (%.0f against %.2f)", nonePrimPerRay / bvhPrimPerRay, nonePrimPerRay, bvhPrimPerRay));
            target(t, "at most 10 primitive tests per primary ray", "<= 10", bvhPrimPerRay <= 10,
                    String.format(Locale.ROOT, "%.2f", bvhPrimPerRay));
            target(t, "at most 80 box tests per primary ray", "<= 80", bvhBoxPerRay <= 80,
                    String.format(Locale.ROOT, "%.2f", bvhBoxPerRay));
            String largest = trianglesLabel((int) triangleCounts[triangleCounts.length - 1]);
            target(t, "time per ray grows at most 4x from 1k to " + largest + " triangles", "<= 4", growth <= 4,
                    String.format(Locale.ROOT, "%.2fx (%.0f to %.0f ns; kd-tree %.2fx)", growth, ns[0], ns[ns.length - 1], kdGrowth));
            target(t, "BVH build under 150 ms for " + meshName + " on one core (warm)", "< 150", bvhBuild1 < 150,
                    String.format(Locale.ROOT, "%.1f ms", bvhBuild1));
            if (!Double.isNaN(coldBvh)) {
                target(t, "the same in a fresh JVM (not a target)", "< 150", coldBvh < 150,
                        String.format(Locale.ROOT, "%.1f ms", coldBvh));
            }
            if (cores > 1) {
                double s1 = speedup(Shading.PRIMARY, false), s2 = speedup(Shading.SHADOW, false);
                double f1 = speedup(Shading.PRIMARY, true), f2 = speedup(Shading.SHADOW, true);
                target(t, "at least 1.7x speed-up from 1 to " + cores + " threads (BVH render, primary / shadow; medians, and fastest "
                        + "runs)", ">= 1.7", Math.min(s1, s2) >= 1.7,
                        String.format(Locale.ROOT, "%.2fx / %.2fx (fastest runs: %.2fx / %.2fx)", s1, s2, f1, f2));
            }
            target(t, "BVH memory at most 64 bytes per triangle beyond the triangles", "<= 64", bytes <= 64,
                    String.format(Locale.ROOT, "%.1f", bytes));
            return t.toString();
        }

        /** The kit's two structures side by side in this JVM: traces and builds (Sunflow's side is {@link SideBySide}'s). */
        private String structures() {
            String all = threadsLabel(cores);
            StringBuilder s = new StringBuilder("**The kit's structures in this JVM** (the median of the runs, and in brackets the fastest "
                    + "run, which other work on a shared machine can only slow):\n\n| | bvh | kdtree |\n|---|---:|---:|\n");
            structureRow(s, "trace, constant shader, 1 thread", Shading.PRIMARY, 1);
            if (cores > 1) structureRow(s, "trace, constant shader, " + all, Shading.PRIMARY, cores);
            structureRow(s, "diffuse shader and a point light, 1 thread", Shading.SHADOW, 1);
            if (cores > 1) structureRow(s, "diffuse shader and a point light, " + all, Shading.SHADOW, cores);
            s.append(String.format(Locale.ROOT, "| build, warm, 1 thread | %.0f ms | %.0f ms |%n", buildMillis(AcceleratorKind.BVH, 1),
                    buildMillis(AcceleratorKind.KDTREE, 1)));
            if (cores > 1) {
                s.append(String.format(Locale.ROOT, "| build, warm, %s | %.0f ms | %.0f ms |%n", all,
                        buildMillis(AcceleratorKind.BVH, cores),
                        buildMillis(AcceleratorKind.KDTREE, cores)));
            }
            s.append(String.format(Locale.ROOT, "| build, fresh JVM, 1 thread | %s | %s |%n", ms(coldBvh), ms(coldKd)));
            long shadowRays = rendered.get(new Render(AcceleratorKind.BVH, Shading.SHADOW, 1, p.size())).stats().counts().rays.shadow;
            s.append(String.format(Locale.ROOT, "%nThis JVM's first BVH build (1 thread, before any warm-up, after the mesh was read): "
                    + "%.0f ms. Shadow rays cast: %,d.", firstBuild, shadowRays));
            return s.toString();
        }

        private double buildMillis(AcceleratorKind kind, int threads) { return builds.get(new Build(kind, threads)).medianMillis(); }

        /** A row of the structures' table: the BVH's and the kd-tree's render times, median and (fastest). */
        private void structureRow(StringBuilder s, String what, Shading shading, int threads) {
            s.append(String.format(Locale.ROOT, "| %s | %s | %s |%n", what, both(AcceleratorKind.BVH, shading, threads),
                    both(AcceleratorKind.KDTREE, shading, threads)));
        }

        private String both(AcceleratorKind kind, Shading shading, int threads) {
            return String.format(Locale.ROOT, "%.0f (%.0f) ms", renderMillis(kind, shading, threads),
                    fastestRenderMillis(kind, shading, threads));
        }

        /** {@link BenchContext#timeInTurnsReported} for configurations that are records: the log names each by its label. */
        private <C> Map<C, Timing> timeInTurns(Map<C, DoubleSupplier> runs, Function<C, String> label) {
            Map<String, DoubleSupplier> byLabel = new LinkedHashMap<>();
            runs.forEach((c, run) -> byLabel.put(label.apply(c), run));
            Map<String, Timing> timed = context.timeInTurnsReported(byLabel);
            Map<C, Timing> timings = new LinkedHashMap<>();
            runs.keySet().forEach(c -> timings.put(c, timed.get(label.apply(c))));
            return timings;
        }
    }

    static int[] threadCounts(int cores) { return cores > 1 ? new int[] {1, cores} : new int[] {1}; }

    static String threadsLabel(int t) { return t + (t == 1 ? " thread" : " threads"); }

    static String trianglesLabel(int triangles) {
        return triangles >= 1_000_000 ? String.format(Locale.ROOT, "%.1fM", triangles / 1e6) : Math.round(triangles / 1000.0) + "k";
    }

    static Accelerator build(AcceleratorKind kind, List<Shape> shapes, int threads) {
        return switch (kind) {
            case BVH -> new Bvh(shapes, Bvh.Options.defaults().withThreads(threads));
            case KDTREE -> new KdTree(shapes, KdTree.Options.defaults().withThreads(threads));
            case NONE -> new viscomp.raytrace.accel.BruteForce(shapes);
        };
    }

    static double bytesPerTriangle(Accelerator a, int triangles) {
        if (a instanceof Bvh b) return b.memoryBytes() / (double) triangles;
        if (a instanceof KdTree k) return k.memoryBytes() / (double) triangles;
        return 0;
    }

    private static double measureOnce(Runnable r) {
        long start = System.nanoTime();
        r.run();
        return (System.nanoTime() - start) / 1e6;
    }

    static Scene bunnyScene(TriangleMesh bunny, Vec3 eye, Vec3 centre, int size, Material material, List<Light> lights) {
        RenderSettings s = RenderSettings.builder().size(size, size).set(RenderKey.MAX_DEPTH, 0).build();
        return new Scene("bunny", new CameraSpec(eye, centre, Vec3.Y, 30, FovAxis.HORIZONTAL), s,
                List.of(new SceneObject("bunny", bunny, material)), lights, null, 0);
    }

    /** The median of {@code runs} fresh-JVM builds; NaN if a child JVM cannot be started (then the notes say so). */
    static double coldBuild(String kind, Path mesh, int threads, int runs, PrintWriter log) {
        try {
            String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
            String classpath = classPath();
            double[] ms = new double[runs];
            for (int i = 0; i < runs; i++) {
                Process p = new ProcessBuilder(java, "-cp", classpath, ColdBuild.class.getName(), kind, mesh.toAbsolutePath().toString(),
                        String.valueOf(threads)).redirectErrorStream(true).start();
                String out;
                try (BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
                    out = r.lines().reduce("", (a, b) -> b);
                }
                if (p.waitFor() != 0) throw new IllegalStateException("child JVM failed: " + out);
                ms[i] = Double.parseDouble(out.trim().split("\\s+")[0]);
            }
            Timing t = Timing.of(ms);
            log.printf(Locale.ROOT, "  %s build in a fresh JVM, %s: %.1f ms (median of %d, %.1f .. %.1f)%n", kind, threadsLabel(threads),
                    t.medianMillis(), runs, t.minMillis(), t.maxMillis());
            log.flush();
            return t.medianMillis();
        } catch (Exception e) {
            log.println("  fresh-JVM builds not measured: " + e.getMessage());
            log.flush();
            return Double.NaN;
        }
    }

    /** The class path the kit runs from (its jar, or the test run's class path). */
    static String classPath() {
        String jar = jarFile();
        return jar != null ? jar : System.getProperty("java.class.path");
    }

    /** The kit's jar, or null when it runs from class folders (tests, exec:java). */
    static String jarFile() {
        try {
            Path p = Path.of(AccelBenchmark.class.getProtectionDomain().getCodeSource().getLocation().toURI());
            return Files.isRegularFile(p) && p.toString().endsWith(".jar") ? p.toString() : null;
        } catch (java.net.URISyntaxException e) {
            return null;
        }
    }

    /** A log-log line chart of one value per triangle count for each series (in name order), whole decades at the ends. */
    private static XYChart lineChart(String title, String x, String y, double[] xs, Map<String, double[]> series) {
        XYChart chart = LineCharts.chart(title, x, y, true, true);
        int k = 0;
        double min = Double.POSITIVE_INFINITY, max = 0;
        for (Map.Entry<String, double[]> e : new java.util.TreeMap<>(series).entrySet()) {
            LineCharts.line(chart, e.getKey(), xs, e.getValue(), k++, false);
            for (double v : e.getValue()) {
                if (v > 0) {
                    min = Math.min(min, v);
                    max = Math.max(max, v);
                }
            }
        }
        LineCharts.decades(chart, xs[0], xs[xs.length - 1], min, max);
        return chart;
    }

    private static String ms(double v) { return Double.isNaN(v) ? "not measured" : String.format(Locale.ROOT, "%.0f ms", v); }

    private static void target(StringBuilder t, String what, String bound, boolean met, String shown) {
        t.append("| ").append(what).append(" (").append(bound).append(") | ").append(shown).append(" | ")
                .append(met ? "yes" : "**no**").append(" |\n");
    }
}
