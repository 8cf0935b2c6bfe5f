package viscomp.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.newt.event.KeyEvent;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.time.Duration;
import java.util.concurrent.atomic.AtomicReference;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;

import viscomp.texture.Labs;

/**
 * The instructor's path through every lab, in a real NEWT window (under Xvfb in CI): open the demo,
 * Space through every mode, press each of the lab's own keys, take a screenshot with P, quit with Esc.
 * The keys go through the same handler the keyboard uses. Instructor-only: it checks the kit's demo harness, not a
 * lab step, and was a third of the skeleton's suite (24 of 72 s).
 */
@Tag("instructor")
@ExtendWith(GlExtension.class)
class DemoWindowTest {
    static final Duration FRAME_WAIT = Duration.ofSeconds(20);

    @Test
    @Timeout(300)
    void everyLabsDemoWalksThroughAllItsModesAndKeysAndQuitsWithEscape() throws Exception {
        for (GlLab<?> lab : Labs.all()) {
            AtomicReference<BufferedImage> screenshot = new AtomicReference<>();
            ByteArrayOutputStream console = new ByteArrayOutputStream();
            WindowRunner.Demo demo = new WindowRunner(lab, 160, 120, true, null, new PrintStream(console, true),
                    screenshot::set).open();
            try {
                assertTrue(demo.awaitFrames(2, FRAME_WAIT), lab.name() + ": the first frames were drawn");
                for (int i = 1; i <= lab.modes().size(); i++) {
                    demo.press(KeyEvent.VK_SPACE, ' ');
                    // the lab draws on its own thread: the frame being drawn and the one after it may predate the key
                    assertTrue(demo.awaitFrames(3, FRAME_WAIT), lab.name() + ": frames after Space");
                    LabMode expected = lab.modes().get(i % lab.modes().size());
                    assertTrue(titleShows(demo, " - " + expected.id() + " ("),
                            lab.name() + ": after " + i + " presses of Space the title names mode " + expected.id()
                                    + ", but it is: " + demo.title() + "");
                }
                for (LabKey key : lab.keys()) {
                    demo.press((short) 0, key.key());
                    assertTrue(demo.awaitFrames(2, FRAME_WAIT), lab.name() + ": frames after its key " + key.key());
                }
                demo.press(KeyEvent.VK_LEFT, '\0');
                assertTrue(demo.awaitFrames(3, FRAME_WAIT), lab.name() + ": frames after Left");
                assertTrue(titleShows(demo, " - " + lab.modes().get(lab.modes().size() - 1).id() + " ("),
                        lab.name() + ": Left from the first mode goes to the last: " + demo.title());
                demo.press((short) 0, 'p');
                assertTrue(demo.awaitFrames(3, FRAME_WAIT), lab.name() + ": frames after P");
                assertNull(demo.failure(), lab.name() + ": no frame failed");
            } finally {
                demo.close();
            }
            assertNull(demo.failure(), lab.name() + ": no frame failed (console: " + console + ")");
            BufferedImage shot = screenshot.get();
            assertNotNull(shot, lab.name() + ": P wrote a screenshot");
            assertEquals(160, shot.getWidth(), lab.name() + ": screenshot width");
            assertEquals(120, shot.getHeight(), lab.name() + ": screenshot height");
        }
    }

    /**
     * Whether the title names {@code text} within FRAME_WAIT: the frames counted after a key may include ones drawn before
     * the lab took it (its own thread), so the title is waited for, not read after a fixed number of frames.
     */
    static boolean titleShows(WindowRunner.Demo demo, String text) throws InterruptedException {
        long deadline = System.nanoTime() + FRAME_WAIT.toNanos();
        while (!demo.title().contains(text)) {
            if (System.nanoTime() > deadline) return false;
            Thread.sleep(10);
        }
        return true;
    }
}
