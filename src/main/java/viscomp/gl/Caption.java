package viscomp.gl;

import java.awt.Color;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;

import viscomp.gl.TextBlock.Line;
import viscomp.gl.TextBlock.Tone;

/**
 * What the caption over a demo (and over a snapshot taken with {@code --caption}) says about one picture: the
 * lab, the mode, the live parameters the frame was drawn with ({@link GlLab#liveParameters}), and in a demo the
 * frame rate and, when frames are slow, what the harness did about it. Its text is sized for a projector: the
 * font is {@link #FONT_SHARE} of the frame's height, so capitals are over 3% of it.
 */
public final class Caption {
    private Caption() {}

    /** How much the caption says; the demo's I key steps through them. */
    public enum Detail {
        /** Lab, mode, live parameters, the mode's description, frame rate and warnings. */
        FULL,
        /** Without the description. */
        BRIEF,
        /** No caption. */
        OFF;

        public Detail next() {
            return values()[(ordinal() + 1) % values().length];
        }
    }

    /** The font's size (its em) as a share of the frame's height; DejaVu Sans capitals are 0.73 em. */
    public static final double FONT_SHARE = 0.042;
    /** A frame over this many milliseconds is called slow on screen when the demo has no budget (--budget 0). */
    public static final int SLOW_MILLIS = 100;
    /** The smallest font, for small windows. */
    public static final int MIN_FONT_PIXELS = 14;
    /** The accent down the edge of the caption whose side the keys act on, in a comparison. */
    public static final Color KEYS_ACCENT = new Color(255, 200, 40);

    /**
     * What one picture was drawn with, read from the lab on its GL thread right after the frame.
     *
     * @param changedByKeys whether the parameters differ from those the mode started with (a key changed them)
     * @param notDoneYet    the step still a stub, if the picture is the placeholder or a shader's stub
     */
    public record Facts(String lab, int modeNumber, int modeCount, String modeId, String description, List<String> parameters,
            boolean changedByKeys, Optional<String> notDoneYet) {
        public Facts {
            parameters = List.copyOf(parameters);
        }

        /** The lab's mode and parameters as they are now. */
        public static Facts of(GlLab<?> lab, boolean changedByKeys, Optional<String> notDoneYet) {
            LabMode m = lab.mode();
            return new Facts(lab.name(), lab.modes().indexOf(m) + 1, lab.modes().size(), m.id(), m.description(), lab.liveParameters(),
                    changedByKeys, notDoneYet);
        }
    }

    /**
     * How a demo is running (a snapshot has none of it).
     *
     * @param fps          new pictures a second, over the last second or so
     * @param frameMillis  what the last frame cost: the lab's drawing and reading it back
     * @param budgetMillis a frame over it makes the demo draw smaller
     * @param renderer     the driver's GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)" (the caption names the part before the brackets)
     * @param software     whether that is a software renderer (llvmpipe, softpipe, swrast)
     * @param drawn        the size the picture was drawn at; smaller than {@code shown} when frames were slow
     * @param busyMillis   how long the frame being drawn now has taken so far (0: none is late)
     */
    public record Live(double fps, double frameMillis, int budgetMillis, String renderer, boolean software, Size drawn, Size shown,
            double busyMillis) {}

    public record Size(int width, int height) {
        @Override
        public String toString() {
            return width + " x " + height;
        }
    }

    /** The font size for a frame of this height. */
    public static int fontPixels(int frameHeight) {
        return Math.max(MIN_FONT_PIXELS, (int) Math.round(frameHeight * FONT_SHARE));
    }

    /** Where a picture is: alone, or a half of a comparison. */
    public enum Side {
        ALONE, LEFT, RIGHT
    }

    /**
     * The caption's lines. The left half of a comparison names the lab, the right one only its mode.
     *
     * @param keysHere in a comparison, whether the keys act on this side (it says so, and the box has an accent)
     */
    public static List<Line> lines(Facts f, Live live, Side side, boolean keysHere, Detail detail) {
        List<Line> lines = new ArrayList<>();
        if (detail == Detail.OFF) return lines;
        String mode = f.modeNumber() + "/" + f.modeCount() + " " + f.modeId();
        String heading = side == Side.RIGHT ? mode : f.lab() + " \u00b7 " + mode;
        String right = live == null ? "" : rate(live);
        if (side != Side.ALONE && keysHere) right = right.isEmpty() ? "keys here" : right + " \u00b7 keys here";
        lines.add(new Line(heading, right, Tone.TITLE));
        if (!f.parameters().isEmpty()) {
            lines.add(new Line(String.join(" \u00b7 ", f.parameters()) + (f.changedByKeys() ? " (changed by keys)" : ""),
                    Tone.VALUE));
        }
        if (detail == Detail.FULL) lines.add(new Line(f.description(), Tone.NOTE));
        f.notDoneYet().ifPresent(stub -> lines.add(new Line("NOT DONE YET: " + stub, Tone.WARNING)));
        if (live != null) warnings(live).forEach(w -> lines.add(new Line(w, Tone.WARNING)));
        return lines;
    }

    /** The caption as a box to draw over a frame {@code frameHeight} high, at most {@code maxWidth} wide. */
    public static TextBlock block(List<Line> lines, int frameHeight, int maxWidth, boolean accent) {
        return new TextBlock(lines, fontPixels(frameHeight), maxWidth, accent ? KEYS_ACCENT : null);
    }

    /** The caption over a pane: its top-left corner a small margin in from the pane's. */
    public static Rect place(Rect pane, TextBlock block, int frameHeight) {
        int margin = margin(frameHeight);
        return new Rect(pane.x() + margin, pane.y() + margin, block.width(), block.height());
    }

    /** The caption's widest, for a pane this wide. */
    public static int maxWidth(Rect pane, int frameHeight) {
        return pane.width() - 2 * margin(frameHeight);
    }

    private static int margin(int frameHeight) {
        return Math.max(4, frameHeight / 60);
    }

    /** The window's title: the same facts on one line (a projector may crop it; the caption is what the room reads). */
    public static String title(Facts f) {
        String what = f.notDoneYet().map(stub -> "NOT DONE YET: " + stub).orElse(f.description());
        String parameters = f.parameters().isEmpty()
                ? ""
                : String.join(", ", f.parameters()) + (f.changedByKeys() ? " (changed by keys)" : "") + " - ";
        return "viscomp " + f.lab() + " - " + f.modeId() + " (" + f.modeNumber() + "/" + f.modeCount() + "): " + parameters + what;
    }

    private static String rate(Live live) {
        String fps = live.fps() >= 10 ? String.format(Locale.ROOT, "%.0f", live.fps()) : String.format(Locale.ROOT, "%.1f", live.fps());
        return fps + " fps \u00b7 " + duration(live.frameMillis()) + " a frame";
    }

    private static List<String> warnings(Live live) {
        List<String> w = new ArrayList<>();
        String name = live.renderer().contains(" (") ? live.renderer().substring(0, live.renderer().indexOf(" (")) : live.renderer();
        String driver = live.software() ? name + " (software)" : name;
        int slow = live.budgetMillis() > 0 ? live.budgetMillis() : SLOW_MILLIS; // --budget 0 draws full size, but slow is still slow
        if (live.busyMillis() > slow) {
            w.add("drawing the next frame: " + duration(live.busyMillis()) + " so far (" + driver + "); keys act after it");
        }
        if (!live.drawn().equals(live.shown())) {
            w.add("drawn at " + live.drawn() + ", not " + live.shown() + ": " + driver + " took over " + live.budgetMillis()
                    + " ms a frame");
        } else if (live.frameMillis() > slow) {
            w.add("slow: " + duration(live.frameMillis()) + " a frame on " + driver);
        }
        return w;
    }

    static String duration(double millis) {
        if (millis < 1000) return String.format(Locale.ROOT, "%.0f ms", millis);
        return String.format(Locale.ROOT, "%.1f s", millis / 1000);
    }
}
