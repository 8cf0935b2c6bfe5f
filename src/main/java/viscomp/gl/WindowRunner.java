package viscomp.gl;

import com.jogamp.newt.event.KeyAdapter;
import com.jogamp.newt.event.KeyEvent;
import com.jogamp.newt.event.WindowAdapter;
import com.jogamp.newt.event.WindowEvent;
import com.jogamp.newt.event.WindowUpdateEvent;
import com.jogamp.newt.opengl.GLWindow;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.util.FPSAnimator;

import java.awt.image.BufferedImage;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;

import viscomp.gl.TextBlock.Line;
import viscomp.gl.TextBlock.Tone;

/**
 * Runs a lab live in a NEWT window: the instructor's demo. The keys are the same in every lab ({@link DemoKeys}),
 * then the lab's own. With two labs (two instances of one lab, {@code --compare A,B}) the window shows them side
 * by side, and Tab chooses the side the keys act on.
 *
 * <p>The lab draws on a GL thread of its own ({@link FrameLoop}); the window only shows the latest picture with
 * the caption over it. So the window answers keys, Esc and its close button at once however long a frame takes:
 * a key's change waits for the frame being drawn, Esc does not. A lab step that is still a stub shows a magenta
 * placeholder, and the caption and title say which step ({@link StubPlaceholder}).
 */
public final class WindowRunner {

    /** How a demo window is opened. */
    public record Settings(int width, int height, boolean debug, boolean fullscreen, int budgetMillis, Path screenshotDir) {
        /** A frame over this many milliseconds makes the demo draw smaller, so that keys act within about this long. */
        public static final int DEFAULT_BUDGET_MILLIS = 100;

        public static Settings of(int width, int height) {
            return new Settings(width, height, false, false, DEFAULT_BUDGET_MILLIS, null);
        }

        public Settings withDebug(boolean on) {
            return new Settings(width, height, on, fullscreen, budgetMillis, screenshotDir);
        }

        public Settings withFullscreen(boolean on) {
            return new Settings(width, height, debug, on, budgetMillis, screenshotDir);
        }

        public Settings withBudgetMillis(int millis) {
            return new Settings(width, height, debug, fullscreen, millis, screenshotDir);
        }

        public Settings withScreenshotDir(Path dir) {
            return new Settings(width, height, debug, fullscreen, budgetMillis, dir);
        }
    }

    private final List<GlLab<?>> labs;
    private final Settings settings;
    private final PrintStream out;
    private final Consumer<BufferedImage> screenshotWriter;

    /**
     * @param labs             one lab, or two instances of one lab (left, right) to compare
     * @param screenshotWriter takes what P captures (on a thread of its own, so writing a file does not stop the window)
     */
    public WindowRunner(List<GlLab<?>> labs, Settings settings, PrintStream out, Consumer<BufferedImage> screenshotWriter) {
        if (labs.isEmpty() || labs.size() > 2) throw new IllegalArgumentException("a demo shows one lab, or two to compare");
        if (labs.size() == 2 && !labs.get(0).name().equals(labs.get(1).name())) {
            throw new IllegalArgumentException("a comparison shows two modes of one lab, not " + labs.get(0).name() + " and "
                    + labs.get(1).name());
        }
        this.labs = List.copyOf(labs);
        this.settings = settings;
        this.out = out;
        this.screenshotWriter = screenshotWriter;
    }

    public WindowRunner(GlLab<?> lab, int width, int height, boolean debug, Path screenshotDir, PrintStream out,
            Consumer<BufferedImage> screenshotWriter) {
        this(List.of(lab), Settings.of(width, height).withDebug(debug).withScreenshotDir(screenshotDir), out, screenshotWriter);
    }

    /** The keys of every demo on one line, as {@code labs} shows them. */
    public static String commonKeys() {
        return DemoKeys.commonLine();
    }

    /** Opens the window and returns when it is closed. */
    public void run() throws InterruptedException {
        open().awaitClosed();
    }

    /**
     * Opens the window, starts the lab's frames and returns at once. The handle presses keys the way the keyboard
     * does, so a test can walk an instructor's path through the modes under Xvfb.
     */
    public Demo open() {
        Demo demo = new Demo();
        demo.open();
        return demo;
    }

    /** A running demo: its window, its frame loop, and the keys as the keyboard presses them. */
    public final class Demo {
        private final boolean comparing = labs.size() == 2;
        private final FrameLoop loop;
        private final GLWindow window;
        private final FPSAnimator animator;
        private final TextOverlay overlay = new TextOverlay();
        private final CountDownLatch closed = new CountDownLatch(1);
        private final AtomicLong framesShown = new AtomicLong();
        private final ExecutorService screenshots = Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, "viscomp-screenshot");
            t.setDaemon(true);
            return t;
        });
        private final int[] textures = new int[2];
        private final int[] readFramebuffers = new int[2];
        private final int[] textureWidth = new int[2];
        private final int[] textureHeight = new int[2];
        private volatile Caption.Detail detail = comparing ? Caption.Detail.BRIEF : Caption.Detail.FULL; // halves: less text over the picture
        private volatile boolean helpShown;
        private volatile int keysSide = -1; // -1 both sides, 0 left, 1 right
        private volatile boolean screenshotRequested;
        private volatile boolean dirty = true;
        private volatile List<String> captionTexts = List.of();
        private volatile List<Caption.Facts> shownFacts = List.of();
        private volatile String helpText = "";
        private volatile Throwable failure;
        private long shownNumber = -1;
        private FrameLoop.Frameset shown;
        private List<TextBlock> drawnBlocks = List.of();
        private int lastDigit = -1;
        private long lastDigitWhen;

        private Demo() {
            loop = new FrameLoop(labs, settings.debug(), settings.budgetMillis(), out, cause -> {
                if (failure == null) failure = cause;
                closeWindow();
            });
            GLCapabilities caps = new GLCapabilities(GlThread.coreProfile());
            window = GLWindow.create(caps);
            window.setSize(settings.width(), settings.height());
            window.setTitle("viscomp " + labs.get(0).name());
            window.setAutoSwapBufferMode(false); // a tick with nothing new draws nothing and swaps nothing
            animator = new FPSAnimator(window, FrameLoop.MAX_FPS, true);
        }

        private void open() {
            window.addGLEventListener(new GLEventListener() {
                @Override
                public void init(GLAutoDrawable drawable) {
                    GL3 gl = drawable.getGL().getGL3();
                    overlay.init(gl);
                    gl.glGenTextures(2, textures, 0);
                    gl.glGenFramebuffers(2, readFramebuffers, 0);
                }

                @Override
                public void display(GLAutoDrawable drawable) {
                    show(drawable);
                }

                @Override
                public void reshape(GLAutoDrawable drawable, int x, int y, int w, int h) {
                    loop.setPaneSize(comparing ? w / 2 : w, h);
                    dirty = true;
                }

                @Override
                public void dispose(GLAutoDrawable drawable) {
                    GL3 gl = drawable.getGL().getGL3();
                    overlay.dispose(gl);
                    gl.glDeleteFramebuffers(2, readFramebuffers, 0);
                    gl.glDeleteTextures(2, textures, 0);
                }
            });
            window.addKeyListener(new KeyAdapter() {
                @Override
                public void keyPressed(KeyEvent e) {
                    if (e.isAutoRepeat()) return; // a held key is one press
                    press(e.getKeyCode(), e.getKeyChar(), e.getWhen());
                }
            });
            window.addWindowListener(new WindowAdapter() {
                @Override
                public void windowDestroyed(WindowEvent e) {
                    loop.stop(); // the frame being drawn finishes on its own thread; nothing here waits for it
                    closed.countDown();
                }

                @Override
                public void windowRepaint(WindowUpdateEvent e) {
                    dirty = true;
                }
            });
            loop.setPaneSize(comparing ? settings.width() / 2 : settings.width(), settings.height());
            window.setVisible(true);
            if (settings.fullscreen()) window.setFullscreen(true);
            animator.start();
            try {
                loop.start();
            } catch (RuntimeException e) {
                failure = e;
                closeWindow();
                throw e;
            }
            printKeys();
        }

        // ---- the window's GL thread: show the newest picture with the caption -----------------------------

        private void show(GLAutoDrawable drawable) {
            GL3 gl = drawable.getGL().getGL3();
            FrameLoop.Frameset fs = loop.latest();
            boolean fresh = fs != null && fs.number() != shownNumber;
            if (fresh) {
                upload(gl, fs);
                shownNumber = fs.number();
                shown = fs;
            }
            int w = drawable.getSurfaceWidth(), h = drawable.getSurfaceHeight();
            List<Rect> panes = panes(w, h);
            List<TextBlock> blocks = blocks(panes, w, h);
            boolean shot = screenshotRequested;
            if (!fresh && !dirty && !shot && blocks.equals(drawnBlocks)) return;
            dirty = false;
            drawnBlocks = blocks;

            int screen = gl.getDefaultDrawFramebuffer();
            gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, screen);
            gl.glViewport(0, 0, w, h);
            gl.glClearColor(0, 0, 0, 1);
            gl.glClear(GL.GL_COLOR_BUFFER_BIT);
            if (shown != null) {
                for (int i = 0; i < shown.pictures().size(); i++) {
                    Rect pane = panes.get(i);
                    gl.glBindFramebuffer(GL3.GL_READ_FRAMEBUFFER, readFramebuffers[i]);
                    gl.glBindFramebuffer(GL3.GL_DRAW_FRAMEBUFFER, screen);
                    int y = h - pane.bottom();
                    // NEAREST: a picture drawn smaller shows its pixels as blocks, not as a blur that is no filter of the lab's
                    gl.glBlitFramebuffer(0, 0, textureWidth[i], textureHeight[i], pane.x(), y, pane.right(), y + pane.height(),
                            GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST);
                }
            }
            gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, screen);
            for (int i = 0; i < blocks.size(); i++) {
                TextBlock b = blocks.get(i);
                if (b.lines().isEmpty()) continue;
                Rect at = placed(i, b, panes, w, h);
                overlay.draw(gl, "box " + i, b, h, at.x(), at.y());
            }
            gl.glViewport(0, 0, w, h);
            if (shot) {
                screenshotRequested = false;
                gl.glBindFramebuffer(GL3.GL_READ_FRAMEBUFFER, gl.getDefaultReadFramebuffer());
                gl.glReadBuffer(gl.getDefaultReadBuffer());
                BufferedImage image = RenderTarget.readPixels(gl, w, h);
                screenshots.execute(() -> screenshotWriter.accept(image));
            }
            drawable.swapBuffers();
            String title = titleOfShown();
            if (!title.equals(window.getTitle())) window.setTitle(title);
            // Counted last: whoever waits for a frame (awaitFrames) then also sees the title that goes with it.
            if (fresh) framesShown.incrementAndGet();
        }

        private void upload(GL3 gl, FrameLoop.Frameset fs) {
            gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
            for (int i = 0; i < fs.pictures().size(); i++) {
                FrameLoop.Picture p = fs.pictures().get(i);
                gl.glBindTexture(GL.GL_TEXTURE_2D, textures[i]);
                p.rgba().rewind();
                if (p.width() != textureWidth[i] || p.height() != textureHeight[i]) {
                    gl.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, p.width(), p.height(), 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, p.rgba());
                    gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST);
                    gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST);
                    gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, readFramebuffers[i]);
                    gl.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_TEXTURE_2D, textures[i], 0);
                    textureWidth[i] = p.width();
                    textureHeight[i] = p.height();
                } else {
                    gl.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 0, 0, p.width(), p.height(), GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, p.rgba());
                }
                loop.recycle(p);
            }
            gl.glBindTexture(GL.GL_TEXTURE_2D, 0);
            shownFacts = fs.pictures().stream().map(FrameLoop.Picture::facts).toList();
        }

        /** The panes in the window: all of it, or its halves (both w / 2 wide, so both pictures have one size). */
        private List<Rect> panes(int w, int h) {
            if (!comparing) return List.of(new Rect(0, 0, w, h));
            return List.of(new Rect(0, 0, w / 2, h), new Rect(w / 2, 0, w / 2, h));
        }

        /** The boxes over the picture: a caption per pane, then the help (two boxes: keys, modes) while H has it on. */
        private List<TextBlock> blocks(List<Rect> panes, int w, int h) {
            List<TextBlock> blocks = new ArrayList<>();
            List<String> texts = new ArrayList<>();
            for (int i = 0; i < panes.size(); i++) {
                Rect pane = panes.get(i);
                List<Line> lines;
                if (shown == null) {
                    lines = detail == Caption.Detail.OFF
                            ? List.of()
                            : List.of(new Line(labs.get(i).name() + ": starting (making the lab's GL context)", Tone.TITLE));
                } else {
                    FrameLoop.Picture p = shown.pictures().get(i);
                    Caption.Size drawn = new Caption.Size(p.width(), p.height());
                    Caption.Size full = shown.step() == 0 ? drawn : new Caption.Size(pane.width(), pane.height());
                    Caption.Live live = live(drawn, full);
                    Caption.Side side = !comparing ? Caption.Side.ALONE : i == 0 ? Caption.Side.LEFT : Caption.Side.RIGHT;
                    boolean keysHere = comparing && (keysSide < 0 || keysSide == i);
                    lines = Caption.lines(p.facts(), live, side, keysHere, detail);
                }
                if (helpShown) lines = List.of(); // the help covers the window; it marks the modes on screen instead
                TextBlock b = Caption.block(lines, h, Caption.maxWidth(pane, h), comparing && (keysSide < 0 || keysSide == i));
                blocks.add(b);
                texts.add(b.text());
            }
            captionTexts = List.copyOf(texts);
            if (helpShown) {
                List<TextBlock> help = help(w, h);
                blocks.addAll(help);
                helpText = help.get(0).text() + "\n" + help.get(1).text();
            }
            return blocks;
        }

        private Caption.Live liveShown;
        private long liveShownAt;

        /** How the demo runs, for the caption: new numbers twice a second (a caption that changes every frame cannot be read). */
        private Caption.Live live(Caption.Size drawn, Caption.Size full) {
            long now = System.nanoTime();
            if (liveShown == null || now - liveShownAt > 500_000_000L || !liveShown.drawn().equals(drawn)
                    || !liveShown.shown().equals(full)) {
                liveShown = new Caption.Live(shown.fps(), shown.frameMillis(), loop.budgetMillis(), loop.renderer(), loop.software(), drawn,
                        full, loop.busyMillis());
                liveShownAt = now;
            }
            return liveShown;
        }

        private List<TextBlock> helpCache = List.of();
        private String helpCacheKey = "";

        /** The keys (left box) and the modes by number (right box), in the largest font up to the caption's that fits. */
        private List<TextBlock> help(int w, int h) {
            List<Caption.Facts> facts = shownFacts;
            String key = w + "x" + h + " " + facts.stream().map(Caption.Facts::modeNumber).toList();
            if (key.equals(helpCacheKey)) return helpCache;
            GlLab<?> lab = labs.get(0);
            List<Line> keys = new ArrayList<>();
            keys.add(new Line("Keys (H hides them)", Tone.TITLE));
            for (DemoKeys.Help k : DemoKeys.common(comparing, lab.modes().size())) keys.add(new Line(k.key() + ": " + k.what(), Tone.NOTE));
            if (!lab.keys().isEmpty()) keys.add(new Line(lab.name() + "'s own keys", Tone.TITLE));
            for (LabKey k : lab.keys()) keys.add(new Line(Character.toUpperCase(k.key()) + ": " + k.description(), Tone.VALUE));
            List<Line> modes = new ArrayList<>();
            modes.add(new Line("Modes", Tone.TITLE));
            for (int i = 0; i < lab.modes().size(); i++) {
                int number = i + 1;
                boolean onScreen = facts.stream().anyMatch(f -> f.modeNumber() == number); // marked, as the caption is hidden
                modes.add(new Line((onScreen ? "\u25b8 " : "   ") + number + "  " + lab.modes().get(i).id(),
                        onScreen ? Tone.VALUE : Tone.NOTE));
            }
            int margin = Math.max(4, h / 40);
            for (int px = Caption.fontPixels(h);; px = Math.max(8, px * 9 / 10)) {
                TextBlock left = TextBlock.dense(keys, px, (w - 3 * margin) * 2 / 3);
                TextBlock right = TextBlock.dense(modes, px, (w - 3 * margin) / 3);
                boolean fits = Math.max(left.height(), right.height()) <= h - 2 * margin;
                if (fits || px == 8) {
                    helpCache = List.of(left, right);
                    helpCacheKey = key;
                    return helpCache;
                }
            }
        }

        /** Where box {@code i} goes: captions at their pane's top left, the help's two boxes centred side by side. */
        private Rect placed(int i, TextBlock b, List<Rect> panes, int w, int h) {
            if (i < panes.size()) return Caption.place(panes.get(i), b, h);
            TextBlock left = drawnBlocks.get(panes.size()), right = drawnBlocks.get(panes.size() + 1);
            int gap = Math.max(4, h / 40);
            int x0 = Math.max(0, (w - left.width() - gap - right.width()) / 2);
            int top = Math.max(0, (h - Math.max(left.height(), right.height())) / 2);
            return i == panes.size()
                    ? new Rect(x0, top, b.width(), b.height())
                    : new Rect(x0 + left.width() + gap, top, b.width(), b.height());
        }

        /** The window's title: what the caption says, on one line. */
        private String titleOfShown() {
            List<Caption.Facts> facts = shownFacts;
            if (facts.isEmpty()) return window.getTitle();
            if (!comparing) return Caption.title(facts.get(0));
            return Caption.title(facts.get(0)) + "  |  right: " + facts.get(1).modeId() + " (" + facts.get(1).modeNumber() + "/"
                    + facts.get(1).modeCount() + ")";
        }

        // ---- keys (NEWT's event thread) ---------------------------------------------------------------------

        /** What a key press does (NEWT key code, and the character it types), as if pressed now. */
        public void press(short code, char typed) {
            press(code, typed, System.currentTimeMillis());
        }

        /** What a key press does; {@code whenMillis} is when it was pressed (two digits close together are one number). */
        public void press(short code, char typed, long whenMillis) {
            char c = Character.toLowerCase(typed);
            int side = keysSide;
            if (code == KeyEvent.VK_ESCAPE) {
                closeWindow();
            } else if (code == KeyEvent.VK_SPACE || code == KeyEvent.VK_RIGHT) {
                loop.post(side, lab -> lab.stepMode(1));
            } else if (code == KeyEvent.VK_LEFT) {
                loop.post(side, lab -> lab.stepMode(-1));
            } else if (code == KeyEvent.VK_TAB && comparing) {
                keysSide = keysSide == -1 ? 0 : keysSide == 0 ? 1 : -1;
                dirty = true;
                out.println(labs.get(0).name() + ": keys act on "
                        + (keysSide < 0 ? "both sides" : keysSide == 0 ? "the left side" : "the right side"));
            } else if (c >= '0' && c <= '9') {
                digit(c - '0', whenMillis, side);
            } else if (c == 'p') {
                screenshotRequested = true;
            } else if (c == 'h') {
                helpShown = !helpShown;
                dirty = true;
                if (helpShown) printKeys();
            } else if (c == 'i') {
                detail = detail.next();
                dirty = true;
            } else {
                for (LabKey key : labs.get(0).keys()) {
                    if (Character.toLowerCase(key.key()) != c) continue;
                    out.println(labs.get(0).name() + ": " + key.description());
                    // each side's lab has its own key objects: run the one of the same letter there
                    loop.post(side, lab -> lab.keys().stream().filter(k -> Character.toLowerCase(k.key()) == c).findFirst()
                            .ifPresent(k -> k.action().run()));
                }
            }
        }

        /** 1-9 pick a mode at once; a second digit soon after makes a two-digit number if the lab has that many modes. */
        private void digit(int d, long when, int side) {
            int count = labs.get(0).modes().size();
            int number;
            if (lastDigit > 0 && when - lastDigitWhen <= DemoKeys.TWO_DIGIT_MILLIS && lastDigit * 10 + d <= count) {
                number = lastDigit * 10 + d;
                lastDigit = -1;
            } else {
                number = d == 0 ? 10 : d;
                lastDigit = d;
                lastDigitWhen = when;
            }
            if (number > count) return;
            loop.post(side, lab -> selectNumber(lab, number));
        }

        // ---- for the command and for tests --------------------------------------------------------------------

        /** The window's title: the lab, the mode, the live parameters and what the mode shows. */
        public String title() {
            return window.getTitle();
        }

        /** What each pane's caption said when last drawn (empty strings while it is off). */
        public List<String> captions() {
            return captionTexts;
        }

        /** The facts of the pictures on screen: lab, mode, live parameters, one per pane. */
        public List<Caption.Facts> shown() {
            return shownFacts;
        }

        /** What the help overlay says while H has it on (empty before it was first shown). */
        public String help() {
            return helpText;
        }

        public boolean helpShown() {
            return helpShown;
        }

        /** The side the keys act on: -1 both, 0 left, 1 right. */
        public int keysSide() {
            return keysSide;
        }

        /** New pictures shown so far. */
        public long frames() {
            return framesShown.get();
        }

        /** Waits until {@code more} further pictures are on screen; false if the time ran out or the demo ended. */
        public boolean awaitFrames(long more, Duration timeout) throws InterruptedException {
            long target = framesShown.get() + more;
            long deadline = System.nanoTime() + timeout.toNanos();
            while (framesShown.get() < target) {
                if (System.nanoTime() > deadline || closed.getCount() == 0) return false;
                Thread.sleep(5);
            }
            return true;
        }

        /** The first exception a frame threw, or null. */
        public Throwable failure() {
            return failure;
        }

        /** Whether the window is gone (Esc, the window manager, a failure). */
        public boolean isClosed() { return closed.getCount() == 0; }

        /** Whether the lab's frame loop has ended and released the labs (it may still be inside a slow frame). */
        public boolean labsReleased() {
            return loop.isStopped();
        }

        /** Waits until the labs are released; false if a frame is still drawing after {@code timeout}. */
        public boolean awaitLabsReleased(Duration timeout) throws InterruptedException {
            return loop.awaitStopped(timeout.toMillis(), TimeUnit.MILLISECONDS);
        }

        /** Waits until the window is closed (Esc, the window manager, or a failure). */
        public void awaitClosed() throws InterruptedException {
            closed.await();
            animator.stop();
            finishScreenshots();
        }

        /** Lets screenshots asked for before the window closed finish writing. */
        private void finishScreenshots() throws InterruptedException {
            screenshots.shutdown();
            screenshots.awaitTermination(20, TimeUnit.SECONDS);
        }

        /** Waits at most {@code timeout} for the window to close; false if it is still open. */
        public boolean awaitClosed(Duration timeout) throws InterruptedException {
            boolean done = closed.await(timeout.toMillis(), TimeUnit.MILLISECONDS);
            if (done) {
                animator.stop();
                finishScreenshots();
            }
            return done;
        }

        /** Closes the window (as Esc does) and waits for it. */
        public void close() throws InterruptedException {
            closeWindow();
            if (!awaitClosed(Duration.ofSeconds(20))) throw new IllegalStateException("the demo window did not close");
        }

        /** What the window manager's close button does: the window goes; a frame still drawing is left to finish alone. */
        public void closeWindow() {
            loop.stop();
            new Thread(() -> {
                animator.stop(); // first: an animator tick on a window being destroyed fails in NEWT
                window.destroy();
            }, "viscomp-close").start();
        }

        private void printKeys() {
            for (String line : DemoKeys.helpLines(labs.get(0), comparing)) out.println(line);
            Path dir = settings.screenshotDir();
            if (dir != null && !Files.isDirectory(dir)) out.println("  (screenshots go to " + dir + ")");
        }
    }

    /** Keys 1-9 (and two digits): the mode of that number, as the H key and {@code labs} list them. */
    private static <M extends Enum<M> & LabMode> void selectNumber(GlLab<M> lab, int number) {
        lab.selectMode(lab.modes().get(number - 1));
    }
}
