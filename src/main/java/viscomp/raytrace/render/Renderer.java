package viscomp.raytrace.render;

import java.util.ArrayList;
import java.util.BitSet;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.IntConsumer;

import viscomp.raytrace.accel.Accelerator;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.camera.Camera;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.RandomStream;
import viscomp.raytrace.scene.Antialiasing;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;

/**
 * "For each pixel: create a ray from the viewing position through the pixel and set the colour to
 * raytrace(v, d)", with supersampling, on all cores. Rows are handed out to threads one at a time; each pixel
 * draws its random numbers from its own stream seeded by its index, so the image does not depend on the
 * number of threads or their timing.
 */
public final class Renderer {
    private Renderer() {}

    /** Offsets the random streams of adaptive supersampling's second pass from the first's (also {@link ProgressiveRender}'s). */
    static final long SECOND_PASS = 0x5EC0_4D_9A55L;

    /**
     * @param rowsDone called (from any thread) with the number of rows finished so far; may be null
     * @throws viscomp.BadInputException before allocating anything, when the render would not fit in the heap ({@link RenderMemory})
     */
    public static RenderResult render(Scene scene, RenderOptions options, IntConsumer rowsDone) {
        RenderSettings s = scene.settings();
        RenderMemory.of(scene, options).require(scene);
        long buildStart = System.nanoTime();
        Accelerator accelerator = Accelerators.build(options.accelerator(), scene.shapes());
        double buildMillis = (System.nanoTime() - buildStart) / 1e6;

        Camera camera = scene.camera().camera(s.width(), s.height());
        RayTracer tracer = new RayTracer(scene, accelerator);
        Film film = new Film(s.width(), s.height(), s.encoding(), s.quantization());
        int threads = Math.max(1, Math.min(options.threads(), s.height()));
        List<TraceContext> contexts = new ArrayList<>();
        // Each sample's ray cone spans the pixel's angle divided among the k x k samples.
        double pixelSpread = Math.toRadians(camera.horizontalFovDegrees()) / s.width() / s.samplesPerSide();
        for (int i = 0; i < threads; i++) {
            TraceContext ctx = new TraceContext(s.maxDepth());
            ctx.pixelSpread = pixelSpread;
            contexts.add(ctx);
        }

        long renderStart = System.nanoTime();
        boolean adaptive = s.antialiasing() == Antialiasing.ADAPTIVE;
        int passes = adaptive && s.samplesPerPixel() > 1 ? 2 : 1;
        AtomicInteger progress = new AtomicInteger();
        int totalRows = s.height() * passes;
        // Pass 1: every pixel (for adaptive supersampling: its centre only).
        parallelRows(contexts, s.height(), (y, ctx) -> {
            double[] offsets = new double[2 * s.samplesPerPixel()];
            for (int x = 0; x < s.width(); x++) {
                ctx.random.reseed(RandomStream.pixelSeed(s.seed(), (long) y * s.width() + x));
                film.set(x, y, samplePixel(camera, tracer, x, y, adaptive ? Antialiasing.REGULAR : s.antialiasing(),
                        adaptive ? 1 : s.samplesPerSide(), offsets, ctx));
            }
            int done = progress.incrementAndGet();
            if (rowsDone != null) rowsDone.accept(done);
        });
        long refined = 0;
        if (passes == 2) {
            // Pass 2: "refine only where neighbouring samples differ": k x k jittered samples where a pixel's
            // centre differs from a neighbour's centre by more than the threshold (all decided before any is refined).
            Film centres = film;
            BitSet refine = new BitSet(s.width() * s.height()); // one bit a pixel (RenderMemory counts it)
            for (int y = 0; y < s.height(); y++) {
                for (int x = 0; x < s.width(); x++) {
                    if (differsFromNeighbour(centres, x, y, s.adaptiveThreshold())) {
                        refine.set(y * s.width() + x);
                        refined++;
                    }
                }
            }
            parallelRows(contexts, s.height(), (y, ctx) -> {
                double[] offsets = new double[2 * s.samplesPerPixel()];
                for (int x = 0; x < s.width(); x++) {
                    if (!refine.get(y * s.width() + x)) continue;
                    ctx.random.reseed(RandomStream.pixelSeed(s.seed() ^ SECOND_PASS, (long) y * s.width() + x));
                    film.set(x, y, samplePixel(camera, tracer, x, y, Antialiasing.JITTERED, s.samplesPerSide(), offsets, ctx));
                }
                int done = progress.incrementAndGet();
                if (rowsDone != null) rowsDone.accept(done);
            });
        }
        double renderMillis = (System.nanoTime() - renderStart) / 1e6;
        assert progress.get() == totalRows;

        RayCounters total = new RayCounters();
        for (TraceContext c : contexts) total.add(c.counters);
        RenderStats stats = new RenderStats(scene.name(), s.width(), s.height(), s.samplesPerPixel(), s.antialiasing().id(),
                s.maxDepth(), threads, accelerator.name(), accelerator.primitiveCount(), scene.droppedTriangles(),
                buildMillis, renderMillis, total, refined, tracer.analysis());
        return new RenderResult(film, s, stats);
    }

    /** The average of k x k samples in pixel (x, y): "average the supersamples to find the pixel colour". */
    static Color samplePixel(Camera camera, RayTracer tracer, int x, int y, Antialiasing pattern, int k, double[] offsets,
            TraceContext ctx) {
        // One regular sample is the pixel centre: a render at 1 sample a pixel needs no antialiasing step.
        if (k == 1 && pattern != Antialiasing.JITTERED) {
            offsets[0] = 0.5;
            offsets[1] = 0.5;
        } else if (pattern == Antialiasing.JITTERED) {
            SamplePattern.jittered(k, ctx.random, offsets);
        } else {
            SamplePattern.regular(k, offsets);
        }
        double r = 0, g = 0, b = 0;
        int n = k * k;
        for (int i = 0; i < n; i++) {
            Color c = tracer.tracePrimary(camera.ray(x + offsets[2 * i], y + offsets[2 * i + 1]), ctx);
            r += c.r();
            g += c.g();
            b += c.b();
        }
        return new Color(r / n, g / n, b / n);
    }

    static boolean differsFromNeighbour(Film f, int x, int y, double threshold) {
        Color c = f.get(x, y);
        for (int dy = -1; dy <= 1; dy++) {
            for (int dx = -1; dx <= 1; dx++) {
                int nx = x + dx, ny = y + dy;
                if ((dx != 0 || dy != 0) && nx >= 0 && ny >= 0 && nx < f.width() && ny < f.height()
                        && c.distance(f.get(nx, ny)) > threshold)
                    return true;
            }
        }
        return false;
    }

    static Film copy(Film f) {
        Film c = new Film(f.width(), f.height());
        for (int y = 0; y < f.height(); y++) for (int x = 0; x < f.width(); x++) c.set(x, y, f.get(x, y));
        return c;
    }

    /** The rows 0 .. rows - 1 in bit-reversed order (0, 1/2, 1/4, 3/4, 1/8, ... of the height): spread from the start. */
    static int[] rowOrder(int rows) {
        int bits = 32 - Integer.numberOfLeadingZeros(Math.max(1, rows - 1));
        int[] order = new int[rows];
        int k = 0;
        for (int i = 0; k < rows; i++) {
            int row = bits == 0 ? 0 : Integer.reverse(i) >>> (32 - bits);
            if (row < rows) order[k++] = row;
        }
        return order;
    }

    interface RowJob {
        void render(int y, TraceContext ctx);
    }

    /**
     * Runs {@code job} for every row on the contexts' threads (one thread per context), rows handed out in
     * {@link #rowOrder}: a fresh JVM's compiler profiles the hot loops on rows from all over the image, not only on the
     * top rows' rays (which all go up and mostly miss), whose one-sided branches it would otherwise compile away and
     * have to recompile further down (measured: docs/acceleration.md, "Warm-up"). Each pixel is independent of the order.
     */
    static void parallelRows(List<TraceContext> contexts, int rows, RowJob job) {
        int[] order = rowOrder(rows);
        AtomicInteger next = new AtomicInteger();
        List<Thread> workers = new ArrayList<>();
        RuntimeException[] failure = new RuntimeException[1];
        for (TraceContext ctx : contexts) {
            Runnable work = () -> {
                try {
                    for (int i; (i = next.getAndIncrement()) < rows;) job.render(order[i], ctx);
                } catch (RuntimeException | Error e) {
                    synchronized (failure) {
                        if (failure[0] == null) failure[0] = e instanceof RuntimeException re ? re : new IllegalStateException(e);
                    }
                    next.set(rows); // stop the others
                }
            };
            if (contexts.size() == 1) {
                work.run();
            } else {
                Thread t = new Thread(work, "raytrace-" + workers.size());
                t.setDaemon(true);
                workers.add(t);
                t.start();
            }
        }
        for (Thread t : workers) {
            try {
                t.join();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted while rendering", e);
            }
        }
        if (failure[0] != null) throw failure[0];
    }
}
