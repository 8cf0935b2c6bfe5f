package viscomp.view;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.GraphicsEnvironment;
import java.awt.Rectangle;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.io.PrintStream;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;

import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.WindowConstants;

/**
 * The ray tracer in a Swing window: {@link ViewSession}'s picture, refined while it is shown, with the caption over
 * it ({@link ViewCaption}). The keys and the mouse call the session; the window repaints 25 times a second while the
 * picture changes. Everything slow happens on the session's threads, so the window answers at once: Esc closes it
 * within a frame.
 */
public final class ViewWindow {
    /** Milliseconds between looks at the picture while it refines. */
    static final int REPAINT_MILLIS = 40;

    private final ViewSession session;
    private final PrintStream out;
    private final Consumer<BufferedImage> screenshotWriter;
    private final CountDownLatch closed = new CountDownLatch(1);
    private JFrame frame;
    private PicturePanel panel;
    private Timer timer;
    private final boolean fullscreen;
    private volatile boolean captionShown = true;
    private volatile boolean helpShown;

    /**
     * @param fullscreen fill the screen (the picture scaled up, the caption with it), for a projector
     * @param screenshotWriter what P does with the picture as the window shows it (caption included when shown)
     */
    public ViewWindow(ViewSession session, boolean fullscreen, PrintStream out, Consumer<BufferedImage> screenshotWriter) {
        this.session = session;
        this.fullscreen = fullscreen;
        this.out = out;
        this.screenshotWriter = screenshotWriter;
    }

    /** Why no window can open here (no display), or null. */
    public static String whyUnavailable() {
        if (GraphicsEnvironment.isHeadless()) {
            return "view needs a display (none here: java.awt.headless, or no DISPLAY); on a machine without one, run it under xvfb-run -a";
        }
        return null;
    }

    /** Opens the window and returns when it is closed (Esc or the window's close button). */
    public void run() throws InterruptedException {
        open();
        closed.await();
    }

    /** Opens the window and returns at once (tests press its keys with {@link #press}). */
    public ViewWindow open() {
        onEventThread(() -> {
            frame = new JFrame("viscomp view - " + session.title());
            frame.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
            panel = new PicturePanel();
            frame.add(panel);
            if (fullscreen) {
                frame.setUndecorated(true);
                var device = frame.getGraphicsConfiguration().getDevice();
                if (device.isFullScreenSupported()) device.setFullScreenWindow(frame);
                else frame.setBounds(device.getDefaultConfiguration().getBounds());
            } else {
                frame.pack();
                frame.setLocationRelativeTo(null);
            }
            frame.addWindowListener(new WindowAdapter() {
                @Override
                public void windowClosed(WindowEvent e) {
                    timer.stop();
                    session.close();
                    closed.countDown();
                }
            });
            timer = new Timer(REPAINT_MILLIS, e -> panel.refresh(false));
            timer.start();
            frame.setVisible(true);
            panel.requestFocusInWindow();
        });
        printKeys();
        return this;
    }

    /** What a key press does (AWT key code, and the character it types), as the keyboard presses it. */
    public void press(int code, char typed) {
        char c = Character.toLowerCase(typed);
        if (code == KeyEvent.VK_ESCAPE) {
            SwingUtilities.invokeLater(() -> frame.dispose());
        } else if (c >= '0' && c <= '9') {
            session.setMaxDepth(c - '0');
        } else if (code >= KeyEvent.VK_NUMPAD0 && code <= KeyEvent.VK_NUMPAD9) {
            session.setMaxDepth(code - KeyEvent.VK_NUMPAD0);
        } else if (c == 's') {
            session.toggleShadows();
        } else if (c == 'r') {
            session.toggleReflection();
        } else if (c == 't') {
            session.toggleRefraction();
        } else if (c == 'a') {
            session.nextSampling();
        } else if (c == 'b') {
            session.nextAccelerator();
        } else if (c == '+' || c == '=' || code == KeyEvent.VK_ADD) {
            session.zoom(-1);
        } else if (c == '-' || code == KeyEvent.VK_SUBTRACT) {
            session.zoom(1);
        } else if (code == KeyEvent.VK_LEFT || code == KeyEvent.VK_RIGHT) {
            session.orbit((code == KeyEvent.VK_RIGHT ? 10 : -10) / Orbit.DEGREES_PER_PIXEL, 0);
        } else if (code == KeyEvent.VK_UP || code == KeyEvent.VK_DOWN) {
            session.orbit(0, (code == KeyEvent.VK_DOWN ? 10 : -10) / Orbit.DEGREES_PER_PIXEL);
        } else if (code == KeyEvent.VK_HOME) {
            session.resetCamera();
        } else if (c == 'c') {
            captionShown = !captionShown;
        } else if (c == 'h') {
            helpShown = !helpShown;
            if (helpShown) printKeys();
        } else if (c == 'p') {
            screenshotWriter.accept(shown(session.picture()));
        } else {
            return;
        }
        SwingUtilities.invokeLater(() -> panel.refresh(true));
    }

    /** The picture with what the window draws over it, at the picture's size. */
    private BufferedImage shown(BufferedImage picture) {
        return ViewPainter.compose(picture, captionShown ? ViewCaption.lines(session) : List.of(),
                helpShown ? ViewCaption.KEYS : List.of());
    }

    /** The window's title: "viscomp view - " and the scene file. */
    public String title() {
        String[] t = new String[1];
        onEventThread(() -> t[0] = frame.getTitle());
        return t[0];
    }

    /** Where the picture's panel is on the screen (for a test that reads the screen). */
    public Rectangle panelOnScreen() {
        Rectangle[] r = new Rectangle[1];
        onEventThread(() -> r[0] = new Rectangle(panel.getLocationOnScreen(), panel.getSize()));
        return r[0];
    }

    /** The panel's component, to send it key events as the keyboard does. */
    public JComponent panel() { return panel; }

    public boolean isCaptionShown() { return captionShown; }

    public boolean isHelpShown() { return helpShown; }

    /** Closes the window as Esc does and waits for it; false if it did not close in time. */
    public boolean close(long millis) throws InterruptedException {
        press(KeyEvent.VK_ESCAPE, '\u001b');
        return closed.await(millis, TimeUnit.MILLISECONDS);
    }

    public boolean isClosed() { return closed.getCount() == 0; }

    private void printKeys() {
        out.println("view " + session.title() + ": keys");
        for (String k : ViewCaption.KEYS) out.println("  " + k);
    }

    private static void onEventThread(Runnable r) {
        if (SwingUtilities.isEventDispatchThread()) {
            r.run();
            return;
        }
        try {
            SwingUtilities.invokeAndWait(r);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while waiting for the window", e);
        } catch (InvocationTargetException e) {
            throw new IllegalStateException("the window failed: " + e.getCause(), e.getCause());
        }
    }

    /** The picture, the caption and the keys, redrawn when the session has something new. */
    private final class PicturePanel extends JComponent {
        private BufferedImage picture;
        private long shownChanges = -1;
        private boolean shownComplete;
        private Point dragFrom;

        private record Point(int x, int y) {}

        PicturePanel() {
            var s = session.currentScene().settings();
            Rectangle screen = GraphicsEnvironment.getLocalGraphicsEnvironment().getMaximumWindowBounds();
            double fit = Math.min(1, Math.min(screen.width * 0.95 / s.width(), screen.height * 0.9 / s.height()));
            setPreferredSize(new Dimension((int) (s.width() * fit), (int) (s.height() * fit)));
            setFocusable(true);
            addKeyListener(new KeyAdapter() {
                @Override
                public void keyPressed(KeyEvent e) {
                    press(e.getKeyCode(), e.getKeyChar() == KeyEvent.CHAR_UNDEFINED ? '\0' : e.getKeyChar());
                }
            });
            MouseAdapter mouse = new MouseAdapter() {
                @Override
                public void mousePressed(MouseEvent e) {
                    dragFrom = new Point(e.getX(), e.getY());
                    requestFocusInWindow();
                }

                @Override
                public void mouseDragged(MouseEvent e) {
                    if (dragFrom == null) return;
                    session.orbit(e.getX() - dragFrom.x(), e.getY() - dragFrom.y());
                    dragFrom = new Point(e.getX(), e.getY());
                    refresh(true);
                }

                @Override
                public void mouseReleased(MouseEvent e) {
                    dragFrom = null;
                }

                @Override
                public void mouseWheelMoved(MouseWheelEvent e) {
                    session.zoom(e.getPreciseWheelRotation());
                    refresh(true);
                }
            };
            addMouseListener(mouse);
            addMouseMotionListener(mouse);
            addMouseWheelListener(mouse);
        }

        /** Takes the picture again if it may have changed since it was taken, and repaints then (or when {@code force}d). */
        void refresh(boolean force) {
            var r = session.render();
            boolean complete = r != null && r.isComplete();
            long changes = session.changes();
            boolean stale = picture == null || changes != shownChanges || !shownComplete;
            if (stale) {
                picture = session.picture();
                shownChanges = changes;
                shownComplete = complete;
            }
            if (stale || force) repaint();
        }

        @Override
        protected void paintComponent(Graphics g) {
            if (picture == null) picture = session.picture();
            ViewPainter.paint((Graphics2D) g, picture, getWidth(), getHeight(), captionShown ? ViewCaption.lines(session) : List.of(),
                    helpShown ? ViewCaption.KEYS : List.of());
        }
    }

    /** The default place of P's screenshots: {@code DIR/<scene>-<n>.png}. */
    public static Path screenshotFile(Path dir, String title, int n) {
        String stem = title.replaceAll("\\.[A-Za-z0-9]+$", "").replaceAll("[^A-Za-z0-9_-]", "-");
        return dir.resolve("view-" + stem + "-" + n + ".png");
    }
}
