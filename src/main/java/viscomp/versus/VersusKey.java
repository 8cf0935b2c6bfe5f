package viscomp.versus;

import java.awt.image.BufferedImage;
import java.io.PrintStream;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicBoolean;

import javax.imageio.ImageIO;
import javax.swing.ImageIcon;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;

import viscomp.AtomicFiles;
import viscomp.gl.GlThread;
import viscomp.gl.LabKey;
import viscomp.texture.ShadowMapLab;
import viscomp.texture.ShadowMapScene;

/**
 * {@code demo shadow-map}'s X: the demo's scene and settings as they are now (after the b, v, r, f, l, g keys) against
 * the ray tracer's exact shadow, made beside the demo (its own offscreen GL context and the CPU, so the demo keeps
 * running), shown in a window of its own (pressed again, the window shows the new comparison) and written as a PNG.
 */
public final class VersusKey {
    private final ShadowMapLab lab;
    private final int width, height;
    private final Path folder;
    private final PrintStream out;
    private final AtomicBoolean busy = new AtomicBoolean();
    private JFrame frame;
    private JLabel picture;
    private int made;

    private VersusKey(ShadowMapLab lab, int width, int height, Path folder, PrintStream out) {
        this.lab = lab;
        this.width = width;
        this.height = height;
        this.folder = folder;
        this.out = out;
    }

    /** The key for a demo of {@code lab} whose window is width x height; the PNGs go to {@code folder}. */
    public static LabKey forDemo(ShadowMapLab lab, int width, int height, Path folder, PrintStream out) {
        VersusKey key = new VersusKey(lab, width, height, folder, out);
        return new LabKey('x',
                "the shadow map against the ray tracer's exact shadow, side by side, disagreements marked (a window and a PNG)",
                key::press);
    }

    /** On the GL thread: takes the scene and settings now, then works on a thread of its own. */
    private void press() {
        ShadowMapScene scene = lab.scene();
        ShadowMapLab.Settings settings = lab.settings();
        if (!busy.compareAndSet(false, true)) {
            out.println("x: the previous comparison is still being made");
            return;
        }
        out.println("x: tracing the exact shadows and drawing the shadow map offscreen ...");
        Thread worker = new Thread(() -> {
            try (GlThread gl = GlThread.start()) {
                ShadowMapVersusRayTraced.Result r = ShadowMapVersusRayTraced.render(gl, scene, settings, width, height,
                        Duration.ofMinutes(2));
                Path file = folder.resolve("shadow-map-versus-ray-traced-" + (++made) + ".png");
                AtomicFiles.write(file, o -> ImageIO.write(r.image(), "png", o));
                out.printf(Locale.ROOT,
                        "wrote %s: %d pixels compared, %d shadowed that the light reaches (red), %d lit that are in shadow (yellow)%n",
                        file, r.compared(), r.falseShadows(), r.missedShadows());
                SwingUtilities.invokeLater(() -> show(r.image()));
            } catch (RuntimeException e) {
                out.println("x: the comparison failed: " + e);
            } finally {
                busy.set(false);
            }
        }, "shadow-map-versus-ray-traced");
        worker.setDaemon(true);
        worker.start();
    }

    private void show(BufferedImage image) {
        if (frame == null) {
            frame = new JFrame("shadow-map against ray traced");
            frame.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
            picture = new JLabel();
            frame.add(picture);
        }
        picture.setIcon(new ImageIcon(image));
        frame.pack();
        frame.setVisible(true);
    }
}
