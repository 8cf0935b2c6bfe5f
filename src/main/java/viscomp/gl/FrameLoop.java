package viscomp.gl;

import com.jogamp.common.nio.Buffers;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;

import java.io.PrintStream;
import java.nio.ByteBuffer;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;

/**
 * The lab's half of a demo: draws the frames on a GL thread of its own (an offscreen context, as snapshots use),
 * never on the window's, so the window answers Esc, its close button and keys while a frame takes seconds
 * (anisotropic filtering on llvmpipe). Each frame is read back and handed over ({@link #latest}); the window
 * only shows it. With two labs (a comparison) both are drawn for every frame, at the same time t and size.
 *
 * <p>Slow frames: a frame over the budget makes the next ones smaller (half the width and height, down to
 * 1/8), and quick frames make them grow back. On a software renderer a mode seen for the first time starts at
 * 1/8 and grows, so its first frame cannot take many seconds before the keys act again.
 */
final class FrameLoop {
    /** The most frames a second the loop draws: more would only take the cores from everyone else. */
    static final int MAX_FPS = 60;
    /** The drawing sizes are the window's times 2^(-step/2): each step halves the pixels; the smallest is 1/8 the width. */
    static final int MAX_STEP = 6;
    /** A size that was too slow is tried again after this long (the machine may be less busy). */
    static final long RETRY_NANOS = 2_000_000_000L;

    /** One lab's picture: RGBA rows, the bottom one first (as GL reads them), and what it was drawn with. */
    record Picture(int width, int height, ByteBuffer rgba, Caption.Facts facts) {}

    /**
     * The pictures of one frame (one per pane), with what the frame cost.
     *
     * @param step the pictures were drawn at 2^(-step/2) of their panes' width and height (0: full size)
     */
    record Frameset(long number, List<Picture> pictures, double frameMillis, double fps, int step) {}

    private final class Pane {
        final GlLab<?> lab;
        final StubPlaceholder placeholder;
        RenderTarget target;
        LabMode baselineMode; // the parameters a mode started with, to tell when keys changed them
        List<String> baselineParameters;

        Pane(GlLab<?> lab) {
            this.lab = lab;
            this.placeholder = new StubPlaceholder(out);
        }
    }

    private record Action(int pane, Consumer<GlLab<?>> change) {}

    private final List<Pane> panes = new ArrayList<>();
    private final PrintStream out;
    private final boolean debug;
    private final int budgetMillis;
    private final Consumer<Throwable> onFailure;
    private final ConcurrentLinkedQueue<Action> actions = new ConcurrentLinkedQueue<>();
    private final AtomicReference<Frameset> latest = new AtomicReference<>();
    private final CountDownLatch stopped = new CountDownLatch(1);
    private final Map<List<LabMode>, Integer> settledStep = new HashMap<>();
    private final Map<Integer, Long> slowAt = new HashMap<>(); // for the modes on screen: when a frame at that step was over the budget
    private final ArrayDeque<Long> recentFrameEnds = new ArrayDeque<>();
    private final ConcurrentLinkedQueue<ByteBuffer> spareBuffers = new ConcurrentLinkedQueue<>();
    private volatile boolean stopRequested;
    private volatile int paneWidth = 1;
    private volatile int paneHeight = 1;
    private volatile long frameStartNanos; // 0: not inside a frame
    private volatile String renderer = "";
    private volatile boolean software;
    private volatile Throwable failure;
    private GlThread thread;

    /**
     * @param budgetMillis a frame longer than this makes the next ones smaller; 0: always draw at full size
     * @param onFailure    told (on the loop's thread) when a frame fails with anything but a stub
     */
    FrameLoop(List<GlLab<?>> labs, boolean debug, int budgetMillis, PrintStream out, Consumer<Throwable> onFailure) {
        this.out = out;
        this.debug = debug;
        this.budgetMillis = budgetMillis;
        this.onFailure = onFailure;
        for (GlLab<?> lab : labs) panes.add(new Pane(lab));
    }

    /** Makes the loop's context (about a second under llvmpipe) and starts drawing. */
    void start() {
        thread = GlThread.start();
        thread.submit(gl -> {
            run(gl);
            return null;
        });
    }

    /** The size of each pane in the window, in pixels: the pictures are drawn at it (or a fraction when slow). */
    void setPaneSize(int width, int height) {
        paneWidth = Math.max(1, width);
        paneHeight = Math.max(1, height);
    }

    /** Runs a change on the lab of pane {@code pane} (-1: every pane) before the next frame, on the loop's GL thread. */
    void post(int pane, Consumer<GlLab<?>> change) {
        actions.add(new Action(pane, change));
    }

    /** Gives a picture's pixels back once they are on screen, so the next frame reads into them instead of new memory. */
    void recycle(Picture picture) {
        if (spareBuffers.size() < 4) spareBuffers.add(picture.rgba());
    }

    /** Changes waiting for the frame being drawn to finish. */
    boolean hasPendingActions() {
        return !actions.isEmpty();
    }

    /** The newest frame, or null before the first. */
    Frameset latest() {
        return latest.get();
    }

    /** How long the frame being drawn has taken so far, in milliseconds (0 between frames). */
    double busyMillis() {
        long start = frameStartNanos;
        return start == 0 ? 0 : (System.nanoTime() - start) / 1e6;
    }

    int budgetMillis() {
        return budgetMillis;
    }

    /** The driver, as GL_RENDERER names it (empty until the context exists). */
    String renderer() {
        return renderer;
    }

    boolean software() {
        return software;
    }

    Throwable failure() {
        return failure;
    }

    /** Asks the loop to stop after the frame it is drawing; it then releases the labs and its context. */
    void stop() {
        stopRequested = true;
    }

    /** Waits until the loop has released everything; false if the frame it is in has not finished in time. */
    boolean awaitStopped(long timeout, TimeUnit unit) throws InterruptedException {
        return stopped.await(timeout, unit);
    }

    boolean isStopped() { return stopped.getCount() == 0; }

    // ---- on the loop's GL thread --------------------------------------------------------------------------

    private void run(GL3 gl) {
        try {
            renderer = gl.glGetString(GL.GL_RENDERER);
            String r = renderer.toLowerCase(Locale.ROOT);
            software = r.contains("llvmpipe") || r.contains("softpipe") || r.contains("swrast") || r.contains("software");
            for (Pane p : panes) {
                p.lab.setErrorChecks(debug);
                p.placeholder.init(p.lab, gl);
            }
            int step = software && budgetMillis > 0 ? MAX_STEP : 0;
            List<LabMode> modes = modes();
            long start = System.nanoTime();
            for (long n = 0; !stopRequested; n++) {
                long frameStart = System.nanoTime();
                frameStartNanos = frameStart;
                runActions();
                if (!modes().equals(modes)) { // new modes start at the size they settled at before (or small, the first time)
                    settledStep.put(modes, step);
                    slowAt.clear();
                    modes = modes();
                    step = settledStep.getOrDefault(modes, software && budgetMillis > 0 ? MAX_STEP : step);
                }
                double t = (frameStart - start) / 1e9;
                List<Picture> pictures = new ArrayList<>();
                int w = scaled(paneWidth, step), h = scaled(paneHeight, step);
                for (Pane p : panes) draw(gl, p, w, h, t, n);
                gl.glFinish();
                for (Pane p : panes) pictures.add(read(gl, p, w, h));
                long end = System.nanoTime();
                frameStartNanos = 0;
                double millis = (end - frameStart) / 1e6;
                latest.set(new Frameset(n, pictures, millis, fps(end), step));
                step = nextStep(step, millis, end);
                long rest = 1_000_000_000L / MAX_FPS - (System.nanoTime() - frameStart);
                if (rest > 0) Thread.sleep(rest / 1_000_000, (int) (rest % 1_000_000));
            }
        } catch (Throwable e) {
            failure = e;
            out.println(panes.get(0).lab.name() + ": " + e);
            onFailure.accept(e);
        } finally {
            frameStartNanos = 0;
            release(gl);
            stopped.countDown();
            new Thread(thread::close, "viscomp-gl-close").start(); // the context goes with its own thread
        }
    }

    private List<LabMode> modes() {
        List<LabMode> modes = new ArrayList<>();
        for (Pane p : panes) modes.add(p.lab.mode());
        return modes;
    }

    private void runActions() {
        for (Action a; (a = actions.poll()) != null;) {
            for (int i = 0; i < panes.size(); i++) {
                if (a.pane() >= 0 && a.pane() != i) continue;
                Pane p = panes.get(i);
                a.change().accept(p.lab);
                p.placeholder.modeChanged(); // a stub met while drawing may not be in what the key changed to
            }
        }
    }

    /**
     * The size of the next frame: a step smaller after a frame over the budget; a step larger after one under half
     * of it (twice the pixels cost at most twice as much, so the larger frame stays under the budget), unless that
     * larger size was over the budget for these modes in the last {@link #RETRY_NANOS}.
     */
    int nextStep(int step, double millis, long now) {
        if (budgetMillis <= 0) return 0;
        if (millis > budgetMillis) {
            if (step == MAX_STEP) return step;
            slowAt.put(step, now);
            return step + 1;
        }
        Long slow = slowAt.get(step - 1);
        if (step > 0 && millis * 2 < budgetMillis && (slow == null || now - slow > RETRY_NANOS)) return step - 1;
        return step;
    }

    /** A pane's width or height at a step: times 2^(-step/2), at least 1. */
    static int scaled(int size, int step) {
        return Math.max(1, (int) Math.ceil(size * Math.pow(2, -step / 2.0)));
    }

    private double fps(long now) {
        recentFrameEnds.addLast(now);
        while (recentFrameEnds.size() > 2 && now - recentFrameEnds.peekFirst() > 1_000_000_000L) recentFrameEnds.removeFirst();
        if (recentFrameEnds.size() < 2) return 0;
        return (recentFrameEnds.size() - 1) / ((now - recentFrameEnds.peekFirst()) / 1e9);
    }

    private void draw(GL3 gl, Pane p, int w, int h, double t, long n) {
        if (p.target == null || p.target.width() != w || p.target.height() != h) {
            if (p.target != null) p.target.delete(gl);
            p.target = RenderTarget.create(gl, w, h);
        }
        p.placeholder.display(p.lab, gl, new Frame(w, h, p.target.framebuffer(), t, n));
    }

    private Picture read(GL3 gl, Pane p, int w, int h) {
        ByteBuffer rgba = spareBuffers.poll();
        if (rgba == null || rgba.capacity() < w * h * 4) rgba = Buffers.newDirectByteBuffer(w * h * 4);
        rgba.clear();
        gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, p.target.framebuffer());
        gl.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1);
        gl.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, rgba);
        GlCheck.check(gl, "reading the frame back");
        List<String> parameters = p.lab.liveParameters();
        if (p.lab.mode() != p.baselineMode) {
            p.baselineMode = p.lab.mode();
            p.baselineParameters = parameters;
        }
        Optional<String> stub = p.placeholder.notDoneYet();
        return new Picture(w, h, rgba, Caption.Facts.of(p.lab, !parameters.equals(p.baselineParameters), stub));
    }

    private void release(GL3 gl) {
        for (Pane p : panes) {
            try {
                p.placeholder.dispose(p.lab, gl);
            } catch (RuntimeException e) {
                out.println(p.lab.name() + ": releasing: " + e);
            }
            if (p.target != null) p.target.delete(gl);
            p.target = null;
        }
    }
}
