package viscomp.view;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.AWTException;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.time.Duration;
import java.util.concurrent.atomic.AtomicReference;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.scene.Scene;

/**
 * {@code view} in a real window (under Xvfb in CI): keys pressed through the X server (java.awt.Robot), the screen read
 * back. The window must show the session's picture pixel for pixel, a key must change what is on the screen where the
 * scene says it must, and Esc must close the window within a second. Needs a display, as the GL tests do:
 * skipped without one, a failure with {@code -Dviscomp.gl.required=true}.
 */
class ViewWindowTest {
    private static final Duration WAIT = Duration.ofSeconds(60);

    @Test
    @Timeout(120)
    void aKeyPressedInTheWindowChangesThePictureOnTheScreenAndEscapeClosesItWithinASecond() throws Exception {
        String why = ViewWindow.whyUnavailable();
        if (why != null) {
            if (Boolean.getBoolean("viscomp.gl.required")) fail("a display is required (-Dviscomp.gl.required=true) but: " + why);
            Assumptions.abort("view window test skipped: " + why);
        }
        Scene small = ViewScenes.mirrorAndGlass();
        Scene scene = small.withSettings(small.settings().toBuilder().size(160, 120).build());
        String[][] objects = ViewScenes.objects(scene);
        AtomicReference<BufferedImage> screenshot = new AtomicReference<>();
        ByteArrayOutputStream console = new ByteArrayOutputStream();
        ViewSession session = new ViewSession(scene, "mirror-and-glass.yaml", Accelerators.best(), 2);
        ViewWindow window = new ViewWindow(session, false, new PrintStream(console, true), screenshot::set).open();
        try {
            Robot robot = new Robot();
            robot.setAutoDelay(20);
            assertEquals("viscomp view - mirror-and-glass.yaml", window.title(), "the title names the scene file");
            assertTrue(session.awaitComplete(WAIT), "the first picture is complete");
            Rectangle panel = window.panelOnScreen();
            // A click gives the window the keyboard (under Xvfb there is no window manager to do it).
            robot.mouseMove(panel.x + panel.width / 2, panel.y + panel.height - 5);
            robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
            robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
            type(robot, KeyEvent.VK_C);
            awaitTrue(() -> !window.isCaptionShown(), "C hides the caption");
            BufferedImage depth3 = session.picture();
            BufferedImage before = awaitScreen(robot, panel, depth3);

            type(robot, KeyEvent.VK_0);
            awaitTrue(() -> session.maxDepth() == 0, "the key 0 reaches the session (depth now " + session.maxDepth() + ")");
            assertTrue(session.awaitComplete(WAIT), "the depth-0 picture is complete");
            BufferedImage depth0 = session.picture();
            BufferedImage after = awaitScreen(robot, panel, depth0);
            int[] mirror = ViewScenes.changed(before, after, (x, y) -> objects[y][x].equals("mirror"));
            assertTrue(mirror[1] > 200 && mirror[0] >= mirror[1] * 9 / 10,
                    "on the screen, depth 0 changes the mirror sphere's pixels: " + mirror[0] + " of " + mirror[1]);
            int[] floor = ViewScenes.changed(before, after, (x, y) -> objects[y][x].equals("floor"));
            assertEquals(0, floor[0], "and none of the diffuse floor's " + floor[1]);

            type(robot, KeyEvent.VK_P);
            awaitTrue(() -> screenshot.get() != null, "P writes a screenshot");
            assertArrayEquals(rgb(depth0), rgb(screenshot.get()), "the screenshot is what the window shows (caption off)");

            long escape = System.nanoTime();
            type(robot, KeyEvent.VK_ESCAPE);
            awaitTrue(window::isClosed, "Esc closes the window");
            double seconds = (System.nanoTime() - escape) / 1e9;
            assertTrue(seconds < 1, "Esc closed the window in " + seconds + " s (under 1 s)");
            assertTrue(session.render() == null || session.render().isCancelled() || session.render().isComplete(),
                    "the rendering stops with the window");
        } catch (AWTException e) {
            fail("no java.awt.Robot on this display: " + e);
        } finally {
            if (!window.isClosed()) window.close(5000);
        }
        assertFalse(console.toString().isEmpty(), "the keys are printed when the window opens");
    }

    private static void type(Robot robot, int key) {
        robot.keyPress(key);
        robot.keyRelease(key);
    }

    /** The panel as the screen shows it, once it equals {@code expected} (the window repaints 25 times a second). */
    private static BufferedImage awaitScreen(Robot robot, Rectangle panel, BufferedImage expected) throws InterruptedException {
        assertEquals(expected.getWidth(), panel.width, "the panel is the picture's size");
        assertEquals(expected.getHeight(), panel.height);
        BufferedImage shot = null;
        for (int i = 0; i < 100; i++) {
            shot = robot.createScreenCapture(panel);
            if (java.util.Arrays.equals(rgb(shot), rgb(expected))) return shot;
            Thread.sleep(50);
        }
        assertNotNull(shot);
        assertArrayEquals(rgb(expected), rgb(shot), "the screen shows the session's picture, pixel for pixel");
        return shot;
    }

    private static int[] rgb(BufferedImage image) {
        int[] p = image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
        for (int i = 0; i < p.length; i++) p[i] &= 0xffffff;
        return p;
    }

    private static void awaitTrue(java.util.function.BooleanSupplier condition, String what) throws InterruptedException {
        for (int i = 0; i < 200; i++) {
            if (condition.getAsBoolean()) return;
            Thread.sleep(10);
        }
        fail(what + ": not within 2 s");
    }
}
