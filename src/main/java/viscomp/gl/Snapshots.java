package viscomp.gl;

import com.jogamp.opengl.GL3;

import java.awt.image.BufferedImage;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * Renders one frame of a lab offscreen, on a {@link GlThread}, and reads it back. A lab step that throws
 * (a stub a student has not written yet) fails the snapshot: only demos show a placeholder.
 */
public final class Snapshots {
    private Snapshots() {}

    /**
     * Initialises the lab, selects the mode, draws {@code frames} frames into a {@code width x height}
     * offscreen target at time 0, reads the last one back and disposes the lab.
     * Labs whose first frame differs from later ones (a cached shadow pass) can be asked for more.
     */
    public static <M extends Enum<M> & LabMode> BufferedImage render(GlThread gl, GlLab<M> lab, M mode, int width, int height,
            int frames, Duration timeout) {
        lab.selectMode(mode);
        return renderSelectedMode(gl, lab, width, height, frames, timeout);
    }

    public static <M extends Enum<M> & LabMode> BufferedImage render(GlThread gl, GlLab<M> lab, M mode, int width, int height) {
        return render(gl, lab, mode, width, height, 1, Duration.ofMinutes(1));
    }

    /** As {@link #render(GlThread, GlLab, Enum, int, int, int, Duration)}, in the mode the lab has (e.g. from {@code --mode}). */
    public static BufferedImage renderSelectedMode(GlThread gl, GlLab<?> lab, int width, int height, int frames, Duration timeout) {
        return gl.call(g -> {
            RenderTarget target = RenderTarget.create(g, width, height);
            try {
                lab.setErrorChecks(true);
                try {
                    lab.init(g);
                } catch (RuntimeException e) {
                    throw releasedAfter(g, lab, e);
                } catch (Error e) {
                    throw releasedAfter(g, lab, e);
                }
                BufferedImage image;
                try {
                    for (int i = 0; i < frames; i++) {
                        lab.display(g, new Frame(width, height, target.framebuffer(), 0.0, i));
                    }
                    g.glFinish();
                    image = target.read(g);
                } catch (RuntimeException e) {
                    throw releasedAfter(g, lab, e);
                } catch (Error e) {
                    throw releasedAfter(g, lab, e);
                }
                lab.dispose(g);
                return image;
            } finally {
                target.delete(g);
            }
        }, timeout);
    }

    /**
     * As {@link #renderSelectedMode}, with the caption drawn over the picture as a demo shows it (without the frame
     * rate: a snapshot has none). The picture under the caption is the same as without it.
     */
    public static BufferedImage renderCaptioned(GlThread gl, GlLab<?> lab, int width, int height, int frames, Duration timeout,
            Caption.Detail detail) {
        return renderPanes(gl, List.of(lab), width, height, frames, timeout, detail);
    }

    /**
     * Two labs (two instances of one lab, each in its own mode) side by side in one {@code width x height} picture,
     * as {@code --compare A,B} shows them: the left half is {@code width / 2} wide, the right one the rest, and each
     * half is exactly the snapshot of its lab at that size (the same camera, the same time). {@code labels}: how
     * much each half's caption says ({@link Caption.Detail#OFF}: none).
     */
    public static BufferedImage renderSideBySide(GlThread gl, GlLab<?> left, GlLab<?> right, int width, int height, int frames,
            Duration timeout, Caption.Detail labels) {
        return renderPanes(gl, List.of(left, right), width, height, frames, timeout, labels);
    }

    /** The halves of a {@code width x height} comparison: left, right. */
    public static List<Rect> sideBySide(int width, int height) {
        return List.of(new Rect(0, 0, width / 2, height), new Rect(width / 2, 0, width - width / 2, height));
    }

    private static BufferedImage renderPanes(GlThread gl, List<GlLab<?>> labs, int width, int height, int frames, Duration timeout,
            Caption.Detail detail) {
        List<Rect> panes = labs.size() == 1 ? List.of(new Rect(0, 0, width, height)) : sideBySide(width, height);
        return gl.call(g -> {
            RenderTarget out = RenderTarget.create(g, width, height);
            List<RenderTarget> targets = new ArrayList<>();
            List<GlLab<?>> initialised = new ArrayList<>();
            TextOverlay overlay = new TextOverlay();
            try {
                for (int i = 0; i < labs.size(); i++) {
                    targets.add(labs.size() == 1 ? out : RenderTarget.create(g, panes.get(i).width(), height));
                }
                for (GlLab<?> lab : labs) {
                    lab.setErrorChecks(true);
                    initialised.add(lab);
                    lab.init(g);
                }
                for (int f = 0; f < frames; f++) {
                    for (int i = 0; i < labs.size(); i++) {
                        RenderTarget t = targets.get(i);
                        labs.get(i).display(g, new Frame(t.width(), t.height(), t.framebuffer(), 0.0, f));
                    }
                }
                for (int i = 0; i < labs.size(); i++) {
                    if (targets.get(i) != out) blit(g, targets.get(i), out, panes.get(i));
                }
                if (detail != Caption.Detail.OFF) {
                    overlay.init(g);
                    g.glBindFramebuffer(GL3.GL_FRAMEBUFFER, out.framebuffer());
                    for (int i = 0; i < labs.size(); i++) {
                        Caption.Side side = labs.size() == 1 ? Caption.Side.ALONE : i == 0 ? Caption.Side.LEFT : Caption.Side.RIGHT;
                        Caption.Facts facts = Caption.Facts.of(labs.get(i), false, Optional.empty());
                        TextBlock block = Caption.block(Caption.lines(facts, null, side, false, detail), height,
                                Caption.maxWidth(panes.get(i), height), false);
                        Rect at = Caption.place(panes.get(i), block, height);
                        overlay.draw(g, "caption " + i, block, height, at.x(), at.y());
                    }
                    overlay.dispose(g);
                }
                g.glFinish();
                BufferedImage image = out.read(g);
                for (GlLab<?> lab : labs) lab.dispose(g);
                return image;
            } catch (RuntimeException | Error e) {
                GlCheck.drain(g); // errors of the step that stopped half-way belong to it, not to the release
                for (GlLab<?> lab : initialised) {
                    try {
                        lab.dispose(g);
                    } catch (RuntimeException | Error suppressed) {
                        e.addSuppressed(suppressed);
                    }
                }
                GlCheck.drain(g);
                throw e;
            } finally {
                for (RenderTarget t : targets) if (t != out) t.delete(g);
                out.delete(g);
            }
        }, timeout);
    }

    /** Copies a pane's picture, pixel for pixel, into its rectangle of the whole. */
    static void blit(GL3 g, RenderTarget from, RenderTarget to, Rect pane) {
        g.glBindFramebuffer(GL3.GL_READ_FRAMEBUFFER, from.framebuffer());
        g.glBindFramebuffer(GL3.GL_DRAW_FRAMEBUFFER, to.framebuffer());
        int y = to.height() - pane.bottom(); // GL counts rows from the bottom
        g.glBlitFramebuffer(0, 0, from.width(), from.height(), pane.x(), y, pane.x() + pane.width(), y + pane.height(),
                GL3.GL_COLOR_BUFFER_BIT, GL3.GL_NEAREST);
        g.glBindFramebuffer(GL3.GL_FRAMEBUFFER, 0);
    }

    /**
     * Releases a lab whose init or render failed half-way (a stub not written yet, bad input), so the next
     * test on this context starts clean, and returns the failure to throw. The failure stays the one
     * reported: a failure of the release is only attached to it.
     */
    private static <T extends Throwable> T releasedAfter(GL3 g, GlLab<?> lab, T failure) {
        GlCheck.drain(g); // errors of the step that stopped half-way belong to it, not to the release
        try {
            lab.dispose(g);
        } catch (RuntimeException | Error suppressed) {
            failure.addSuppressed(suppressed);
        }
        GlCheck.drain(g);
        return failure;
    }
}
