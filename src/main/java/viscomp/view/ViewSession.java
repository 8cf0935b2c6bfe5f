package viscomp.view;

import java.awt.image.BufferedImage;
import java.time.Duration;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;

import viscomp.raytrace.accel.Accelerator;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.render.Film;
import viscomp.raytrace.render.ProgressiveRender;
import viscomp.raytrace.render.RenderStats;
import viscomp.raytrace.scene.Antialiasing;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;

/**
 * What {@code view} shows and what its keys change, without a window: a scene, the switches of the recursion (the
 * maximum depth; shadow, reflection and refraction rays), the antialiasing, the accelerator and the orbiting camera,
 * and the {@link ProgressiveRender} of the scene as they make it. Every change cancels the picture being refined and
 * starts the next at once (the old one stays on screen until it is overwritten). The window ({@link ViewWindow})
 * only turns keys and drags into these calls and shows {@link #picture()}; tests drive the same calls.
 *
 * <p>An accelerator is built once per kind, on a thread of its own (a large mesh's BVH takes a while), and kept:
 * the camera and the switches change only the rays, not the shapes.
 */
public final class ViewSession implements AutoCloseable {
    /** A setting of the A key: samples per pixel and how they are placed. */
    public record Sampling(int samplesPerPixel, Antialiasing pattern) {
        public String label() {
            return samplesPerPixel == 1 && pattern != Antialiasing.JITTERED
                    ? "1 sample a pixel"
                    : samplesPerPixel + " spp " + pattern.id();
        }
    }

    /** What A steps through after the scene's own setting. */
    static final List<Sampling> SAMPLINGS = List.of(new Sampling(1, Antialiasing.REGULAR), new Sampling(4, Antialiasing.JITTERED),
            new Sampling(16, Antialiasing.JITTERED), new Sampling(16, Antialiasing.ADAPTIVE));

    private final Scene scene;
    private final String title;
    private final int threads;
    private final Orbit orbit;
    private final List<Sampling> samplings = new ArrayList<>();
    private final List<AcceleratorKind> accelerators;
    private final Map<AcceleratorKind, Accelerator> built = new EnumMap<>(AcceleratorKind.class);
    private final Map<AcceleratorKind, Double> buildMillis = new EnumMap<>(AcceleratorKind.class);

    private int maxDepth;
    private boolean shadows, reflection, refraction;
    private int sampling;
    private AcceleratorKind accelerator;
    private ProgressiveRender current;
    private ProgressiveRender lastComplete;
    private Film shown; // the last picture, shown while the next one's accelerator is built
    private Thread building;
    private Throwable buildFailure;
    private long changes; // counts every change, so a window knows when to look again
    private boolean closed;

    /**
     * @param scene the scene as read, with any command-line overrides in its settings
     * @param title what the window's title and the screenshots call it (the scene file's name)
     * @param accelerator the structure to start with
     * @param threads rendering threads (all cores, normally)
     */
    public ViewSession(Scene scene, String title, AcceleratorKind accelerator, int threads) {
        this.scene = scene;
        this.title = title;
        this.threads = Math.max(1, threads);
        this.orbit = new Orbit(scene.camera());
        RenderSettings s = scene.settings();
        maxDepth = s.maxDepth();
        shadows = s.shadows();
        reflection = s.reflection();
        refraction = s.refraction();
        samplings.add(new Sampling(s.samplesPerPixel(), s.antialiasing()));
        for (Sampling m : SAMPLINGS) if (!samplings.contains(m)) samplings.add(m);
        accelerators = Accelerators.available();
        this.accelerator = accelerator;
        restart();
    }

    // ---- what the keys do --------------------------------------------------------------------------

    /** Keys 0-9: the maximum depth (0 is ray casting: no reflection or refraction rays). */
    public synchronized void setMaxDepth(int depth) {
        if (depth < 0 || depth > RenderSettings.MAX_DEPTH_LIMIT) throw new IllegalArgumentException("depth " + depth);
        maxDepth = depth;
        restart();
    }

    /** S: shadow rays on or off. */
    public synchronized void toggleShadows() {
        shadows = !shadows;
        restart();
    }

    /** R: reflection rays on or off. */
    public synchronized void toggleReflection() {
        reflection = !reflection;
        restart();
    }

    /** T: refraction rays on or off. */
    public synchronized void toggleRefraction() {
        refraction = !refraction;
        restart();
    }

    /** A: the next antialiasing setting (the scene's own first, then 1, 4 jittered, 16 jittered, 16 adaptive). */
    public synchronized void nextSampling() {
        sampling = (sampling + 1) % samplings.size();
        restart();
    }

    /** B: the next accelerator (built the first time it is chosen). */
    public synchronized void nextAccelerator() {
        accelerator = accelerators.get((accelerators.indexOf(accelerator) + 1) % accelerators.size());
        restart();
    }

    /** A mouse drag of (dx, dy) pixels turns the camera about the look-at point ({@link Orbit#drag}). */
    public synchronized void orbit(double dx, double dy) {
        orbit.drag(dx, dy);
        restart();
    }

    /** The wheel: positive notches move the camera away. */
    public synchronized void zoom(double notches) {
        orbit.zoom(notches);
        restart();
    }

    /** Home: the scene's own camera again. */
    public synchronized void resetCamera() {
        orbit.reset();
        restart();
    }

    // ---- what a window shows -------------------------------------------------------------------------

    /** The scene as the switches and the camera make it now. */
    public synchronized Scene currentScene() {
        Sampling m = samplings.get(sampling);
        RenderSettings s = scene.settings().toBuilder().set(RenderKey.MAX_DEPTH, maxDepth).set(RenderKey.SHADOWS, shadows)
                .set(RenderKey.REFLECTION, reflection).set(RenderKey.REFRACTION, refraction)
                .set(RenderKey.SAMPLES_PER_PIXEL, m.samplesPerPixel()).set(RenderKey.ANTIALIASING, m.pattern()).build();
        return new Scene(scene.name(), orbit.camera(), s, scene.objects(), scene.lights(), scene.fog(), scene.droppedTriangles());
    }

    /** The picture as far as it is refined (black until the accelerator is built). */
    public BufferedImage picture() {
        ProgressiveRender r;
        RenderSettings s;
        synchronized (this) {
            r = current;
            s = currentScene().settings();
        }
        Film film = r != null ? r.film() : shownFilm(s);
        return film.toImage(s.encoding(), s.quantization());
    }

    private synchronized Film shownFilm(RenderSettings s) {
        return shown != null ? shown : new Film(s.width(), s.height());
    }

    /** The render being refined now, or null while its accelerator is being built. */
    public synchronized ProgressiveRender render() {
        return current;
    }

    /** The last render that was completed (its stats are the caption's "last full frame"), or null. */
    public synchronized ProgressiveRender lastComplete() {
        if (current != null && current.isComplete()) lastComplete = current;
        return lastComplete;
    }

    /** The stats of the last complete picture, or null. */
    public RenderStats lastFullFrame() {
        ProgressiveRender r = lastComplete();
        return r == null ? null : r.stats();
    }

    /** Waits until the picture for the present settings is complete; false if the time ran out (or it failed). */
    public boolean awaitComplete(Duration timeout) throws InterruptedException {
        long deadline = System.nanoTime() + timeout.toNanos();
        while (System.nanoTime() < deadline) {
            ProgressiveRender r;
            synchronized (this) {
                r = current;
                if (failure() != null) return false;
            }
            if (r != null) {
                if (r.await(Duration.ofMillis(20)) && r.isComplete()) {
                    synchronized (this) {
                        if (r == current) return true;
                    }
                }
            } else {
                Thread.sleep(10);
            }
        }
        return false;
    }

    /** What stopped the picture (a build or a render that threw: a stub not written yet), or null. */
    public synchronized Throwable failure() {
        if (buildFailure != null) return buildFailure;
        return current == null ? null : current.failure();
    }

    /** Counts every change of the picture's inputs: when it moves, a window has something new to draw. */
    public synchronized long changes() {
        return changes;
    }

    public String title() { return title; }

    public int threads() { return threads; }

    public synchronized int maxDepth() { return maxDepth; }

    public synchronized boolean shadows() { return shadows; }

    public synchronized boolean reflection() { return reflection; }

    public synchronized boolean refraction() { return refraction; }

    public synchronized Sampling sampling() { return samplings.get(sampling); }

    public synchronized AcceleratorKind accelerator() { return accelerator; }

    /** Whether the accelerator chosen is still being built. */
    public synchronized boolean isBuilding() { return building != null; }

    public synchronized Orbit orbitState() { return orbit; }

    /** Stops the rendering threads (the window calls this when it closes). */
    @Override
    public synchronized void close() {
        closed = true;
        if (current != null) current.cancel();
    }

    // ---- restarting ------------------------------------------------------------------------------------

    /** Cancels the picture being refined and starts the one for the present settings (after building its accelerator). */
    private synchronized void restart() {
        changes++;
        if (closed) return;
        if (current != null) {
            if (current.isComplete()) lastComplete = current;
            current.cancel();
            shown = current.film();
        }
        Accelerator a = built.get(accelerator);
        if (a == null) {
            current = null;
            startBuilding(accelerator);
            return;
        }
        current = ProgressiveRender.start(currentScene(), a, buildMillis.get(accelerator), threads, shown);
    }

    private void startBuilding(AcceleratorKind kind) {
        if (building != null) return; // the build under way restarts when it is done, with whatever is chosen then
        buildFailure = null;
        Thread t = new Thread(() -> {
            Accelerator a = null;
            Throwable failed = null;
            long start = System.nanoTime();
            try {
                a = Accelerators.build(kind, scene.shapes());
            } catch (RuntimeException | Error e) {
                failed = e;
            }
            synchronized (ViewSession.this) {
                building = null;
                if (a != null) {
                    built.put(kind, a);
                    buildMillis.put(kind, (System.nanoTime() - start) / 1e6);
                    restart();
                } else {
                    buildFailure = failed;
                    changes++;
                }
            }
        }, "raytrace-build-" + kind.id());
        t.setDaemon(true);
        building = t;
        t.start();
    }
}
