package viscomp.gl;

import java.awt.image.BufferedImage;
import java.time.Duration;

/** Renders one frame of a lab offscreen, on a {@link GlThread}, and reads it back. */
public final class Snapshots {
    private Snapshots() {}

    /**
     * Initialises the lab, selects the mode, draws {@code frames} frames into a {@code width x height}
     * offscreen target at time 0, reads the last one back and disposes the lab.
     * Labs whose first frame differs from later ones (a cached shadow pass) can be asked for more.
     */
    public static BufferedImage render(GlThread gl, GlLab lab, int mode, int width, int height, int frames, Duration timeout) {
        return gl.call(g -> {
            RenderTarget target = RenderTarget.create(g, width, height);
            try {
                lab.setErrorChecks(true);
                lab.selectMode(mode);
                lab.init(g);
                try {
                    for (int i = 0; i < frames; i++) {
                        lab.display(g, new Frame(width, height, target.framebuffer(), 0.0, i));
                    }
                    g.glFinish();
                    return target.read(g);
                } finally {
                    lab.dispose(g);
                }
            } finally {
                target.delete(g);
            }
        }, timeout);
    }

    public static BufferedImage render(GlThread gl, GlLab lab, int mode, int width, int height) {
        return render(gl, lab, mode, width, height, 1, Duration.ofMinutes(1));
    }
}
