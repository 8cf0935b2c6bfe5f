package viscomp.gl;

import com.jogamp.opengl.GL3;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLContext;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import com.jogamp.opengl.GLProfile;

import java.time.Duration;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

/**
 * One thread that owns an offscreen OpenGL core-profile context and keeps it current, so work can be
 * handed to it from any thread with a time limit ({@link #call}). Snapshots and GL tests use it: making
 * a context costs about a second under llvmpipe, so one is shared for many frames.
 *
 * <p>The context's own drawable is tiny; labs draw into a {@link RenderTarget} of the size they need.
 */
public final class GlThread implements AutoCloseable {

    /** A piece of GL work, run on the GL thread with the context current. */
    @FunctionalInterface
    public interface Task<T> {
        T run(GL3 gl) throws Exception;
    }

    private final ExecutorService executor;
    private GLOffscreenAutoDrawable drawable;
    private GL3 gl;
    private volatile boolean broken;

    private GlThread() {
        executor = Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, "viscomp-gl");
            t.setDaemon(true);
            return t;
        });
    }

    /**
     * Starts the thread and makes the context.
     *
     * @throws GlUnavailableException when there is no display or no core profile, with a message
     *                                saying how to get one
     */
    public static GlThread start() {
        String why = whyUnavailable();
        if (why != null) throw new GlUnavailableException(why, null);
        GlThread thread = new GlThread();
        try {
            thread.executor.submit(() -> { thread.create(); return null; }).get(60, TimeUnit.SECONDS);
        } catch (ExecutionException e) {
            thread.executor.shutdownNow();
            throw new GlUnavailableException("cannot create an OpenGL core-profile context: " + e.getCause(), e.getCause());
        } catch (InterruptedException | TimeoutException e) {
            thread.executor.shutdownNow();
            throw new GlUnavailableException("creating an OpenGL context did not finish: " + e, e);
        }
        return thread;
    }

    /** Null if a display is there to try; otherwise why GL cannot run, and what to do about it. */
    public static String whyUnavailable() {
        boolean linux = System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT).contains("linux");
        String display = System.getenv("DISPLAY");
        if (linux && (display == null || display.isBlank())) {
            return "no X display (DISPLAY is not set): run under a virtual one, e.g. xvfb-run -a mvn test";
        }
        return null;
    }

    /** The profile every lab asks for: OpenGL 3.x core (llvmpipe gives 4.5 core); never a compatibility one. */
    public static GLProfile coreProfile() {
        return GLProfile.get(GLProfile.GL3);
    }

    private void create() {
        GLProfile profile = coreProfile();
        GLCapabilities caps = new GLCapabilities(profile);
        caps.setOnscreen(false);
        caps.setFBO(true);
        drawable = GLDrawableFactory.getFactory(profile).createOffscreenAutoDrawable(null, caps, null, 16, 16);
        drawable.display(); // realises the drawable and creates its context
        if (drawable.getContext().makeCurrent() == GLContext.CONTEXT_NOT_CURRENT) {
            throw new IllegalStateException("the offscreen context cannot be made current");
        }
        gl = drawable.getGL().getGL3();
        GlCheck.drain(gl);
    }

    /** The GL version string of the context, e.g. "4.5 (Core Profile) Mesa 22.3.6". */
    public String version() {
        return call(g -> g.glGetString(GL3.GL_VERSION) + " / " + g.glGetString(GL3.GL_RENDERER), Duration.ofSeconds(10));
    }

    /**
     * Runs a task on the GL thread and waits at most {@code timeout} for it. A task that overruns
     * leaves the thread unusable ({@link #isBroken()}): the caller should close it and start another.
     */
    public <T> T call(Task<T> task, Duration timeout) {
        if (broken) throw new IllegalStateException("this GL thread was abandoned after a timeout; start a new one");
        Future<T> future = executor.submit(() -> task.run(gl));
        try {
            return future.get(timeout.toMillis(), TimeUnit.MILLISECONDS);
        } catch (TimeoutException e) {
            broken = true;
            future.cancel(true);
            throw new GlTimeoutException("GL work did not finish within " + timeout.toMillis() + " ms");
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while waiting for the GL thread", e);
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException re) throw re;
            if (cause instanceof Error err) throw err;
            throw new IllegalStateException(cause);
        }
    }

    /**
     * Starts a task on the GL thread and returns at once: for work that runs as long as it likes (a demo's frame
     * loop), where the caller must not wait. Tasks queued after it run when it returns.
     */
    public <T> Future<T> submit(Task<T> task) {
        if (broken) throw new IllegalStateException("this GL thread was abandoned after a timeout; start a new one");
        return executor.submit(() -> task.run(gl));
    }

    /** Runs a task with a time limit of one minute. */
    public <T> T call(Task<T> task) {
        return call(task, Duration.ofMinutes(1));
    }

    public boolean isBroken() { return broken; }

    @Override
    public void close() {
        if (!broken) {
            try {
                executor.submit(() -> {
                    drawable.getContext().release();
                    drawable.destroy();
                    return null;
                }).get(20, TimeUnit.SECONDS);
            } catch (Exception ignored) {
                // the context goes with the process
            }
        }
        executor.shutdownNow();
    }

    /** The GL thread did not finish a task in time. */
    public static final class GlTimeoutException extends RuntimeException {
        public GlTimeoutException(String message) {
            super(message);
        }
    }
}
