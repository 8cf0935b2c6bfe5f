package viscomp.gl;

import com.jogamp.newt.event.KeyAdapter;
import com.jogamp.newt.event.KeyEvent;
import com.jogamp.newt.event.WindowAdapter;
import com.jogamp.newt.event.WindowEvent;
import com.jogamp.newt.opengl.GLWindow;
import com.jogamp.opengl.GL3;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.util.Animator;

import java.awt.image.BufferedImage;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;
import java.util.function.Consumer;

/**
 * Runs a lab live in a NEWT window with an animator: the instructor's demo. The keys are the same in
 * every lab: Space or Right = next mode, Left = previous, 1-9 = mode by number, P = save a screenshot,
 * H = print the keys, Esc = quit; then the lab's own keys. A lab step that is still a stub shows a
 * magenta placeholder with the stub's message in the title ({@link StubPlaceholder}) instead of a crash.
 */
public final class WindowRunner {
    private final GlLab lab;
    private final int width;
    private final int height;
    private final boolean debug;
    private final Path screenshotDir;
    private final PrintStream out;
    private final Consumer<BufferedImage> screenshotWriter;

    public WindowRunner(GlLab lab, int width, int height, boolean debug, Path screenshotDir, PrintStream out,
                        Consumer<BufferedImage> screenshotWriter) {
        this.lab = lab;
        this.width = width;
        this.height = height;
        this.debug = debug;
        this.screenshotDir = screenshotDir;
        this.out = out;
        this.screenshotWriter = screenshotWriter;
    }

    /** The help text H prints (and {@code labs} shows). */
    public static String commonKeys() {
        return "Space/Right = next mode, Left = previous, 1-9 = mode by number, P = screenshot, H = keys, Esc = quit";
    }

    /** Opens the window and returns when it is closed. */
    public void run() throws InterruptedException {
        GLCapabilities caps = new GLCapabilities(GlThread.coreProfile());
        caps.setDepthBits(24);
        GLWindow window = GLWindow.create(caps);
        window.setSize(width, height);
        CountDownLatch closed = new CountDownLatch(1);
        Animator animator = new Animator(window);
        long start = System.nanoTime();
        final boolean[] screenshotRequested = {false};
        StubPlaceholder placeholder = new StubPlaceholder(out);

        window.addGLEventListener(new GLEventListener() {
            long frames;

            @Override
            public void init(GLAutoDrawable drawable) {
                lab.setErrorChecks(debug);
                placeholder.init(lab, drawable.getGL().getGL3());
                updateTitle(window, placeholder);
            }

            @Override
            public void display(GLAutoDrawable drawable) {
                GL3 gl = drawable.getGL().getGL3();
                int w = drawable.getSurfaceWidth();
                int h = drawable.getSurfaceHeight();
                double t = (System.nanoTime() - start) / 1e9;
                boolean stubBefore = placeholder.message().isPresent();
                placeholder.display(lab, gl, new Frame(w, h, gl.getDefaultDrawFramebuffer(), t, frames++));
                if (placeholder.message().isPresent() != stubBefore) updateTitle(window, placeholder);
                if (screenshotRequested[0]) {
                    screenshotRequested[0] = false;
                    gl.glBindFramebuffer(GL3.GL_READ_FRAMEBUFFER, gl.getDefaultReadFramebuffer());
                    gl.glReadBuffer(gl.getDefaultReadBuffer());
                    screenshotWriter.accept(RenderTarget.readPixels(gl, w, h));
                }
            }

            @Override
            public void reshape(GLAutoDrawable drawable, int x, int y, int w, int h) {}

            @Override
            public void dispose(GLAutoDrawable drawable) {
                placeholder.dispose(lab, drawable.getGL().getGL3());
            }
        });

        window.addKeyListener(new KeyAdapter() {
            @Override
            public void keyPressed(KeyEvent e) {
                if (e.isAutoRepeat() && e.getKeyCode() != KeyEvent.VK_UP && e.getKeyCode() != KeyEvent.VK_DOWN) return;
                short code = e.getKeyCode();
                char c = Character.toLowerCase(e.getKeyChar());
                if (code == KeyEvent.VK_ESCAPE) {
                    new Thread(window::destroy, "viscomp-close").start();
                } else if (code == KeyEvent.VK_SPACE || code == KeyEvent.VK_RIGHT) {
                    onGlThread(window, placeholder, () -> lab.selectMode(lab.modeIndex() + 1));
                } else if (code == KeyEvent.VK_LEFT) {
                    onGlThread(window, placeholder, () -> lab.selectMode(lab.modeIndex() - 1));
                } else if (c >= '1' && c <= '9' && c - '1' < lab.modes().size()) {
                    onGlThread(window, placeholder, () -> lab.selectMode(c - '1'));
                } else if (c == 'p') {
                    screenshotRequested[0] = true;
                } else if (c == 'h') {
                    printKeys();
                } else {
                    for (LabKey key : lab.keys()) {
                        if (Character.toLowerCase(key.key()) == c) {
                            onGlThread(window, placeholder, key.action());
                            out.println(lab.name() + ": " + key.description());
                        }
                    }
                }
            }
        });

        window.addWindowListener(new WindowAdapter() {
            @Override
            public void windowDestroyed(WindowEvent e) {
                closed.countDown();
            }
        });

        window.setVisible(true);
        animator.start();
        printKeys();
        closed.await();
        animator.stop();
    }

    private void onGlThread(GLWindow window, StubPlaceholder placeholder, Runnable action) {
        window.invoke(false, drawable -> {
            action.run();
            placeholder.modeChanged();
            updateTitle(window, placeholder);
            return true;
        });
    }

    private void updateTitle(GLWindow window, StubPlaceholder placeholder) {
        LabMode m = lab.mode();
        String what = placeholder.notDoneYet().map(stub -> "NOT DONE YET: " + stub).orElse(m.description());
        window.setTitle("viscomp " + lab.name() + " - " + m.id() + " (" + (lab.modeIndex() + 1) + "/"
                + lab.modes().size() + "): " + what);
    }

    private void printKeys() {
        out.println(lab.name() + ": " + commonKeys());
        for (LabKey key : lab.keys()) out.println("  " + key);
        for (int i = 0; i < lab.modes().size(); i++) {
            LabMode m = lab.modes().get(i);
            out.println("  " + (i + 1) + " " + m.id() + ": " + m.description());
        }
        if (screenshotDir != null && !Files.isDirectory(screenshotDir)) {
            out.println("  (screenshots go to " + screenshotDir + ")");
        }
    }
}
