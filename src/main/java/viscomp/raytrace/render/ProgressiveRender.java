package viscomp.raytrace.render;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

import viscomp.raytrace.accel.Accelerator;
import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.camera.Camera;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.RandomStream;
import viscomp.raytrace.scene.Antialiasing;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;

/**
 * {@link Renderer}'s picture made coarse to fine, for a window that shows it while it refines ({@code view}). The
 * stages: one ray per block of 16 x 16 pixels painted over its block, then 8, 4 and 2 (each traces only the pixels
 * the coarser ones have not), then every remaining pixel, then the scene's supersampling where it has any. Each pixel
 * is traced as {@link Renderer#render} traces it, with the same random stream, so the last stage leaves exactly its
 * image and {@link #stats()} counts exactly its rays. Rows go to the threads as in the renderer;
 * {@link #cancel()} stops the work within a pixel, so a window can restart it at once when a key changes the scene.
 */
public final class ProgressiveRender {
    /** The block sizes of the coarse stages, coarsest first; after them comes the full resolution. */
    static final int[] BLOCKS = {16, 8, 4, 2, 1};

    /** One step of the refinement: its name (for a caption) and the block each of its rays is painted over. */
    public record Stage(String name, int block) {}

    private final Scene scene;
    private final Accelerator accelerator;
    private final double buildMillis;
    private final int threads;
    private final Film film;
    private final List<Stage> stages;
    private final CountDownLatch finished = new CountDownLatch(1);
    private final long startNanos = System.nanoTime();
    private volatile boolean cancelled;
    private volatile int stagesDone;
    private volatile RenderStats stats;
    private volatile Throwable failure;

    private ProgressiveRender(Scene scene, Accelerator accelerator, double buildMillis, int threads, Film previous) {
        this.scene = scene;
        this.accelerator = accelerator;
        this.buildMillis = buildMillis;
        this.threads = Math.max(1, threads);
        RenderSettings s = scene.settings();
        this.film = new Film(s.width(), s.height(), s.encoding(), s.quantization());
        // The picture before this one stays on screen until each of its pixels is traced again.
        if (previous != null && previous.width() == s.width() && previous.height() == s.height()) {
            for (int y = 0; y < s.height(); y++) for (int x = 0; x < s.width(); x++) film.set(x, y, previous.get(x, y));
        }
        this.stages = stages(s);
    }

    /**
     * Starts refining {@code scene} on {@code threads} threads and returns at once.
     *
     * @param accelerator built from the scene's shapes (a window keeps it while only the camera or the settings change)
     * @param buildMillis how long that build took, for the stats
     * @param previous the picture shown so far (kept until overwritten), or null
     */
    public static ProgressiveRender start(Scene scene, Accelerator accelerator, double buildMillis, int threads, Film previous) {
        // Memory known before it is spent (RenderMemory): the structure is built already; the picture shown so far stays too.
        long shown = previous == null ? 0 : (long) previous.width() * previous.height() * Film.BYTES_PER_PIXEL;
        RenderMemory.of(scene, new RenderOptions(Math.max(1, threads), viscomp.raytrace.accel.AcceleratorKind.NONE)).plus(shown)
                .require(scene);
        ProgressiveRender r = new ProgressiveRender(scene, accelerator, buildMillis, threads, previous);
        Thread t = new Thread(r::run, "raytrace-refine");
        t.setDaemon(true);
        t.start();
        return r;
    }

    /** The stages for these settings, in order. */
    static List<Stage> stages(RenderSettings s) {
        List<Stage> list = new ArrayList<>();
        for (int block : BLOCKS) {
            list.add(new Stage(block == 1 ? "every pixel, 1 sample" : block + " x " + block + " blocks", block));
        }
        int k = s.samplesPerSide();
        if (k > 1) {
            list.add(new Stage(s.antialiasing() == Antialiasing.ADAPTIVE
                    ? "adaptive: " + k + " x " + k + " where neighbours differ"
                    : k + " x " + k + " " + s.antialiasing().id() + " samples", 1));
        }
        return List.copyOf(list);
    }

    private void run() {
        try {
            refine();
        } catch (RuntimeException | Error e) {
            failure = e;
        } finally {
            finished.countDown();
        }
    }

    private void refine() {
        RenderSettings s = scene.settings();
        Camera camera = scene.camera().camera(s.width(), s.height());
        RayTracer tracer = new RayTracer(scene, accelerator);
        int k = s.samplesPerSide();
        boolean adaptive = s.antialiasing() == Antialiasing.ADAPTIVE;
        // With one sample a pixel, or adaptive supersampling, the one-sample stages are the renderer's (first) pass.
        boolean oneSampleIsRenderers = k == 1 || adaptive;
        Antialiasing oneSample = oneSampleIsRenderers && !adaptive ? s.antialiasing() : Antialiasing.REGULAR;
        double pixelSpread = Math.toRadians(camera.horizontalFovDegrees()) / s.width() / k; // as the renderer's
        RayCounters counted = new RayCounters();
        long refined = 0;

        for (int block : BLOCKS) {
            int b = block;
            RayCounters c = stage(s.maxDepth(), pixelSpread, (s.height() + b - 1) / b, (row, ctx) -> {
                int y = row * b;
                double[] offsets = new double[2];
                for (int x = 0; x < s.width() && !cancelled; x += b) {
                    boolean coarser = b < BLOCKS[0] && x % (2 * b) == 0 && y % (2 * b) == 0;
                    if (coarser) continue; // traced by a coarser stage already
                    ctx.random.reseed(RandomStream.pixelSeed(s.seed(), (long) y * s.width() + x));
                    Color c1 = Renderer.samplePixel(camera, tracer, x, y, oneSample, 1, offsets, ctx);
                    for (int yy = y; yy < Math.min(y + b, s.height()); yy++) {
                        for (int xx = x; xx < Math.min(x + b, s.width()); xx++) film.set(xx, yy, c1);
                    }
                }
            });
            if (cancelled) return;
            if (oneSampleIsRenderers) counted.add(c);
            stagesDone++;
        }
        if (k > 1 && !adaptive) {
            // The renderer's one pass: k x k samples in every pixel.
            counted = stage(s.maxDepth(), pixelSpread, s.height(), (y, ctx) -> {
                double[] offsets = new double[2 * s.samplesPerPixel()];
                for (int x = 0; x < s.width() && !cancelled; x++) {
                    ctx.random.reseed(RandomStream.pixelSeed(s.seed(), (long) y * s.width() + x));
                    film.set(x, y, Renderer.samplePixel(camera, tracer, x, y, s.antialiasing(), k, offsets, ctx));
                }
            });
            if (cancelled) return;
            stagesDone++;
        } else if (k > 1) {
            // The renderer's second adaptive pass: k x k jittered samples where a centre differs from a neighbour's.
            Film centres = Renderer.copy(film);
            boolean[] refine = new boolean[s.width() * s.height()];
            for (int y = 0; y < s.height(); y++) {
                for (int x = 0; x < s.width(); x++) {
                    refine[y * s.width() + x] = Renderer.differsFromNeighbour(centres, x, y, s.adaptiveThreshold());
                    if (refine[y * s.width() + x]) refined++;
                }
            }
            counted.add(stage(s.maxDepth(), pixelSpread, s.height(), (y, ctx) -> {
                double[] offsets = new double[2 * s.samplesPerPixel()];
                for (int x = 0; x < s.width() && !cancelled; x++) {
                    if (!refine[y * s.width() + x]) continue;
                    ctx.random.reseed(RandomStream.pixelSeed(s.seed() ^ Renderer.SECOND_PASS, (long) y * s.width() + x));
                    film.set(x, y, Renderer.samplePixel(camera, tracer, x, y, Antialiasing.JITTERED, k, offsets, ctx));
                }
            }));
            if (cancelled) return;
            stagesDone++;
        }
        double renderMillis = (System.nanoTime() - startNanos) / 1e6;
        stats = new RenderStats(scene.name(), s.width(), s.height(), s.samplesPerPixel(), s.antialiasing().id(), s.maxDepth(),
                Math.min(threads, s.height()), accelerator.name(), accelerator.primitiveCount(), scene.droppedTriangles(), buildMillis,
                renderMillis, counted, refined, tracer.analysis());
    }

    /** Runs one stage's rows on fresh thread contexts and returns the stage's counts, summed. */
    private RayCounters stage(int maxDepth, double pixelSpread, int rows, Renderer.RowJob job) {
        List<TraceContext> contexts = new ArrayList<>();
        for (int i = 0; i < Math.max(1, Math.min(threads, rows)); i++) {
            TraceContext ctx = new TraceContext(maxDepth);
            ctx.pixelSpread = pixelSpread;
            contexts.add(ctx);
        }
        Renderer.parallelRows(contexts, rows, (y, ctx) -> {
            if (!cancelled) job.render(y, ctx);
        });
        RayCounters total = new RayCounters();
        for (TraceContext c : contexts) total.add(c.counters);
        return total;
    }

    /** Stops the work within a pixel; the film keeps what was traced so far. */
    public void cancel() { cancelled = true; }

    /** Cancels and waits until every thread has stopped writing. */
    public boolean cancelAndWait(Duration timeout) throws InterruptedException {
        cancel();
        return finished.await(timeout.toNanos(), TimeUnit.NANOSECONDS);
    }

    /** Waits until the last stage is done (or the render was cancelled or failed); false if the time ran out first. */
    public boolean await(Duration timeout) throws InterruptedException {
        return finished.await(timeout.toNanos(), TimeUnit.NANOSECONDS);
    }

    /** The picture so far (written by the rendering threads while they work: read it for display). */
    public Film film() { return film; }

    public List<Stage> stages() { return stages; }

    /** Stages finished so far; {@code stages().size()} when the picture is complete. */
    public int stagesDone() { return stagesDone; }

    /** Whether every stage is done: the film holds {@link Renderer#render}'s image. */
    public boolean isComplete() { return stats != null; }

    public boolean isCancelled() { return cancelled; }

    /** The counts of a complete picture: those {@code render --stats} reports for the same scene and settings; null before. */
    public RenderStats stats() {
        return stats;
    }

    /** Wall time from the start to the last stage's end, in milliseconds; NaN until complete. */
    public double millis() {
        return stats == null ? Double.NaN : stats.renderMillis();
    }

    /** What stopped the work (a stub not written yet, a bug), or null. */
    public Throwable failure() { return failure; }
}
