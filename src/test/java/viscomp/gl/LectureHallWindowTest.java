package viscomp.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.newt.event.KeyEvent;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;

import viscomp.testing.Images;
import viscomp.texture.MipmapFiltersLab;
import viscomp.texture.ShadowMapLab;

/**
 * The demo as an instructor drives it in a real window (under Xvfb in CI): keys change the picture and the
 * caption's values, two digits reach modes 10-14, M stops the camera, Tab picks the side of a comparison, H and I
 * show and hide the boxes. Pictures are the window's own (P's screenshot, what the screen shows). The frame
 * budget is off (0) where pictures are compared, so every picture is drawn at the window's size.
 */
@Tag("instructor") // the lecture hall's tools: an instructor's, not in the student's skeleton
@ExtendWith(GlExtension.class)
class LectureHallWindowTest {
    static final Duration WAIT = Duration.ofSeconds(30);
    static final int W = 320, H = 240;

    /** A demo whose P screenshots a test can take one at a time. */
    static final class Window implements AutoCloseable {
        final BlockingQueue<BufferedImage> shots = new LinkedBlockingQueue<>();
        final ByteArrayOutputStream console = new ByteArrayOutputStream();
        final WindowRunner.Demo demo;

        Window(List<GlLab<?>> labs, int width, int height, int budgetMillis) throws InterruptedException {
            demo = new WindowRunner(labs, WindowRunner.Settings.of(width, height).withBudgetMillis(budgetMillis),
                    new PrintStream(console, true), shots::add).open();
            assertTrue(demo.awaitFrames(2, WAIT), "the first frames are shown");
        }

        /** Presses a key and waits until the picture on screen was drawn after it (the frame being drawn, then one more). */
        void press(short code, char c) throws InterruptedException {
            demo.press(code, c);
            assertTrue(demo.awaitFrames(3, WAIT), "frames after " + (c != 0 ? "'" + c + "'" : "key " + code));
        }

        void press(char c) throws InterruptedException {
            press((short) 0, c);
        }

        /** What the window shows now, as P saves it. */
        BufferedImage screenshot() throws InterruptedException {
            demo.press((short) 0, 'p');
            BufferedImage shot = shots.poll(WAIT.toSeconds(), TimeUnit.SECONDS);
            assertNotNull(shot, "P wrote a screenshot");
            return shot;
        }

        /** The caption's text of pane {@code i}, once it is drawn after what came before. */
        String caption(int i) throws InterruptedException {
            assertTrue(demo.awaitFrames(1, WAIT));
            return demo.captions().get(i);
        }

        @Override
        public void close() throws InterruptedException {
            demo.close();
            assertEquals(null, demo.failure(), "no frame failed; console: " + console);
        }
    }

    @Test
    @Timeout(300)
    void parameterKeysChangeTheCaptionTheTitleAndThePicture() throws Exception {
        ShadowMapLab lab = new ShadowMapLab();
        try (Window w = new Window(List.of(lab), W, H, 0)) {
            String before = w.caption(0);
            assertTrue(before.startsWith("shadow-map \u00b7 1/7 shadowed"), before);
            assertTrue(before.contains("shadow map 2048 x 2048 \u00b7 bias 0.02 \u00b7 PCF off"), before);
            assertFalse(before.contains("changed by keys"), before);
            w.press('r');
            w.press('f');
            w.press('b');
            String after = w.caption(0);
            assertTrue(after.contains("shadow map 4096 x 4096 \u00b7 bias 0.04 \u00b7 PCF on (changed by keys)"), after);
            assertTrue(w.demo.title().contains("shadowed (1/7): shadow map 4096 x 4096, bias 0.04, PCF on (changed by keys)"),
                    "the title follows the keys: " + w.demo.title());

            // Pictures with the caption off (its frame rate changes by itself): the same without a key, another after L.
            w.press('i');
            w.press('i');
            assertEquals("", w.caption(0), "I twice: full, brief, off");
            BufferedImage still = w.screenshot();
            w.press((short) 0, '\0'); // nothing: frames go on
            BufferedImage again = w.screenshot();
            assertEquals(0, CompareSnapshotTest.differ(still, again), "the shadow-map scene stands still without keys");
            w.press('l');
            BufferedImage moved = w.screenshot();
            int changed = CompareSnapshotTest.differ(still, moved);
            if (changed < W * H / 100) Images.writeFailure("window-key-l", still, moved, null);
            assertTrue(changed >= W * H / 100, "L moves the light, so the shadow: " + changed + " pixels changed");
        }
    }

    @Test
    @Timeout(300)
    void captionAndHelpAreOnTheScreenAndTheirKeysTakeThemOff() throws Exception {
        try (Window w = new Window(List.of(new ShadowMapLab()), W, H, 0)) {
            w.press('i');
            w.press('i');
            BufferedImage bare = w.screenshot();
            w.press('i'); // off -> full
            assertTrue(w.caption(0).startsWith("shadow-map"), w.caption(0));
            BufferedImage captioned = w.screenshot();
            assertTrue(CompareSnapshotTest.differ(bare, captioned) > W * H / 20, "the caption is on the screen");

            w.press('h');
            assertTrue(w.demo.helpShown());
            assertTrue(w.demo.help().contains("shadow-map's own keys") && w.demo.help().contains("B: bias up"), w.demo.help());
            assertTrue(w.demo.help().contains("\u25b8 1  shadowed"), "the help marks the mode on screen: " + w.demo.help());
            BufferedImage help = w.screenshot();
            assertTrue(CompareSnapshotTest.differ(captioned, help) > W * H / 10, "the keys are on the screen, not only on the terminal");
            w.press('h');
            w.press('i');
            w.press('i');
            assertEquals(0, CompareSnapshotTest.differ(bare, w.screenshot()), "H and I again: the bare picture");
        }
    }

    @Test
    @Timeout(300)
    void twoDigitsReachModesTenToFourteenAndMStopsTheCamera() throws Exception {
        MipmapFiltersLab lab = new MipmapFiltersLab();
        try (Window w = new Window(List.of(lab), 160, 120, 0)) {
            long t = System.currentTimeMillis();
            w.demo.press((short) 0, '1', t);
            w.demo.press((short) 0, '3', t + 200);
            assertTrue(w.demo.awaitFrames(3, WAIT));
            assertEquals(13, w.demo.shown().get(0).modeNumber(), "1 then 3: mode 13");
            assertEquals("mip-levels", w.demo.shown().get(0).modeId());
            w.demo.press((short) 0, '0', t + 5000);
            assertTrue(w.demo.awaitFrames(3, WAIT));
            assertEquals(10, w.demo.shown().get(0).modeNumber(), "0 alone: mode 10");
            w.demo.press((short) 0, '1', t + 10_000);
            w.demo.press((short) 0, '2', t + 12_000); // too late to be 12
            assertTrue(w.demo.awaitFrames(3, WAIT));
            assertEquals(2, w.demo.shown().get(0).modeNumber(), "1, then 2 over a second later: mode 2");

            w.press('i');
            w.press('i');
            BufferedImage first = w.screenshot();
            assertTrue(w.demo.awaitFrames(3, WAIT)); // a few frames: the camera slides on
            assertTrue(CompareSnapshotTest.differ(first, w.screenshot()) > 0, "the camera slides while it runs");
            w.press('m');
            assertTrue(w.demo.shown().get(0).parameters().contains("camera stopped (M starts)"), w.demo.shown().get(0).toString());
            BufferedImage stopped = w.screenshot();
            assertTrue(w.demo.awaitFrames(3, WAIT));
            assertEquals(0, CompareSnapshotTest.differ(stopped, w.screenshot()), "M stops the camera where it is");
            assertTrue(CompareSnapshotTest.differ(first, stopped) > 0, "where it is, not back at the start");
        }
    }

    @Test
    @Timeout(300)
    void tabPicksTheSideTheModeKeysActOnAndEachHalfIsLabelled() throws Exception {
        MipmapFiltersLab left = new MipmapFiltersLab(), right = new MipmapFiltersLab();
        left.selectMode(MipmapFiltersLab.Mode.NEAREST);
        right.selectMode(MipmapFiltersLab.Mode.LINEAR_MIPMAP_LINEAR);
        try (Window w = new Window(List.of(left, right), 2 * W, H, 0)) {
            assertTrue(w.caption(0).startsWith("mipmap-filters \u00b7 1/14 nearest"), w.caption(0));
            assertTrue(w.caption(1).startsWith("6/14 linear-mipmap-linear"), w.caption(1));
            assertTrue(w.caption(0).contains("keys here") && w.caption(1).contains("keys here"), "at first keys act on both");
            assertFalse(w.caption(0).contains(left.mode().description()), "a comparison's labels start brief: " + w.caption(0));
            assertTrue(w.demo.title().contains("nearest (1/14)") && w.demo.title().contains("right: linear-mipmap-linear (6/14)"),
                    w.demo.title());
            w.press(KeyEvent.VK_TAB, '\t');
            assertEquals(0, w.demo.keysSide());
            w.press('2');
            assertEquals(List.of(2, 6), modeNumbers(w), "Tab once: the left side's mode changes");
            assertTrue(w.caption(0).contains("keys here") && !w.caption(1).contains("keys here"), w.caption(1));
            w.press(KeyEvent.VK_TAB, '\t');
            w.press(KeyEvent.VK_SPACE, ' ');
            assertEquals(List.of(2, 7), modeNumbers(w), "Tab twice: the right side's");
            w.press(KeyEvent.VK_TAB, '\t');
            w.press(KeyEvent.VK_LEFT, '\0');
            assertEquals(List.of(1, 6), modeNumbers(w), "Tab thrice: both");

            BufferedImage shot = w.screenshot();
            assertEquals(2 * W, shot.getWidth());
            // Same camera, same time: the halves' boxes differ (different modes), the picture below the boxes too.
            assertTrue(CompareSnapshotTest.differ(shot.getSubimage(0, 0, W, H), shot.getSubimage(W, 0, W, H)) > 0);
        }
    }

    private static List<Integer> modeNumbers(Window w) {
        return w.demo.shown().stream().map(Caption.Facts::modeNumber).toList();
    }
}
