package viscomp.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.newt.event.KeyEvent;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * A demo answers while a frame takes any time: a lab whose frame blocks (until the test lets it go) stands for
 * anisotropic-16x on a software renderer. Counts, not seconds: the window closes and the keys act while the
 * frame is still blocked; the frame loop's sizes step down and back up by what frames cost.
 */
@Tag("instructor") // the lecture hall's tools: an instructor's, not in the student's skeleton
@ExtendWith(GlExtension.class)
class DemoResponsivenessTest {
    static final Duration WAIT = Duration.ofSeconds(30);

    enum Mode implements LabMode {
        BLOCKING;

        @Override
        public String description() {
            return "every frame waits for the test";
        }
    }

    /** A lab whose frame does not end until {@link #release} is counted down. */
    static final class BlockedLab extends GlLab<Mode> {
        final CountDownLatch entered = new CountDownLatch(1);
        final CountDownLatch release = new CountDownLatch(1);
        final AtomicInteger framesFinished = new AtomicInteger();
        final AtomicInteger released = new AtomicInteger();

        BlockedLab() {
            super("blocked", Mode.class, "a frame that takes as long as the test wants");
        }

        @Override
        protected void initProgram(GL3 gl) {}

        @Override
        protected void render(GL3 gl, Frame frame) {
            entered.countDown();
            try {
                if (!release.await(2, TimeUnit.MINUTES)) throw new IllegalStateException("never released");
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            gl.glClearColor(0, 0, 1, 1);
            gl.glClear(GL.GL_COLOR_BUFFER_BIT);
            framesFinished.incrementAndGet();
        }

        @Override
        protected void release(GL3 gl) {
            released.incrementAndGet();
        }
    }

    @Test
    @Timeout(120)
    void escClosesTheWindowWhileAFrameIsStillBlocked() throws Exception {
        closesWhileBlocked(demo -> demo.press(KeyEvent.VK_ESCAPE, '\u001b'));
    }

    @Test
    @Timeout(120)
    void theCloseButtonClosesTheWindowWhileAFrameIsStillBlocked() throws Exception {
        closesWhileBlocked(WindowRunner.Demo::closeWindow);
    }

    interface Closing {
        void close(WindowRunner.Demo demo);
    }

    private void closesWhileBlocked(Closing how) throws Exception {
        BlockedLab lab = new BlockedLab();
        ByteArrayOutputStream console = new ByteArrayOutputStream();
        WindowRunner.Demo demo = new WindowRunner(List.of(lab), WindowRunner.Settings.of(200, 150), new PrintStream(console, true),
                image -> {}).open();
        try {
            assertTrue(lab.entered.await(WAIT.toSeconds(), TimeUnit.SECONDS), "the first frame started");
            // The keys act while the frame is blocked: H's help is drawn over the window, from the window's own thread.
            demo.press((short) 0, 'h');
            for (int i = 0; i < 300 && demo.help().isEmpty(); i++) Thread.sleep(100);
            assertTrue(demo.help().contains("Keys (H hides them)"), "H shows the keys while a frame is still drawing");
            assertEquals(0, demo.frames(), "no picture of the lab was shown: its first frame is still drawing");

            how.close(demo);
            assertTrue(demo.awaitClosed(WAIT), "the window closed");
            assertEquals(1, lab.release.getCount(), "the frame was still blocked when the window closed");
            assertEquals(0, lab.framesFinished.get());
            assertFalse(demo.labsReleased(), "the lab is released only after its frame ends, on its own thread");
        } finally {
            lab.release.countDown();
        }
        assertTrue(demo.awaitLabsReleased(WAIT), "the frame ended, then the loop released the lab");
        assertEquals(1, lab.framesFinished.get(), "no frame after the one that was drawing when the window closed");
        assertEquals(1, lab.released.get(), "released once");
        assertEquals(null, demo.failure(), console.toString());
    }

    @Test
    void slowFramesStepTheSizeDownAndQuickOnesBackUpButNotStraightIntoASizeThatWasTooSlow() {
        FrameLoop loop = new FrameLoop(List.of(), false, 100, new PrintStream(new ByteArrayOutputStream()), e -> {});
        long t = 0, second = 1_000_000_000L;
        assertEquals(1, loop.nextStep(0, 150, t), "over the budget: a step smaller");
        assertEquals(2, loop.nextStep(1, 101, t), "again");
        assertEquals(2, loop.nextStep(2, 70, t), "under the budget but over half of it: stays");
        assertEquals(2, loop.nextStep(2, 20, t + second), "quick, but step 1 was too slow a second ago: stays");
        assertEquals(1, loop.nextStep(2, 20, t + 3 * second), "quick, and step 1 was too slow long ago: tries it again");
        assertEquals(FrameLoop.MAX_STEP, loop.nextStep(FrameLoop.MAX_STEP, 5000, t), "the smallest size is the smallest");
        assertEquals(0, loop.nextStep(0, 1, t), "full size is the largest");

        FrameLoop unlimited = new FrameLoop(List.of(), false, 0, new PrintStream(new ByteArrayOutputStream()), e -> {});
        assertEquals(0, unlimited.nextStep(0, 5000, t), "--budget 0: always full size");
        assertEquals(40, FrameLoop.scaled(320, FrameLoop.MAX_STEP), "the smallest is 1/8 of the width");
        assertEquals(227, FrameLoop.scaled(320, 1), "one step: half the pixels");
    }
}
