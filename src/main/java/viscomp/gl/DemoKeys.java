package viscomp.gl;

import java.util.ArrayList;
import java.util.List;

/**
 * The keys of every demo, beside a lab's own ({@link GlLab#keys}): what H shows over the window, prints on the
 * terminal, and {@code labs} lists.
 */
public final class DemoKeys {
    private DemoKeys() {}

    /** A key and what it does, for the help. */
    public record Help(String key, String what) {
        @Override
        public String toString() {
            return key + " = " + what;
        }
    }

    /** Two digits typed within this many milliseconds of each other are one mode number (1 then 3: mode 13). */
    public static final long TWO_DIGIT_MILLIS = 1000;

    /** The keys of every demo, as they are for a lab of {@code modeCount} modes; Tab only when {@code comparing}. */
    public static List<Help> common(boolean comparing, int modeCount) {
        Help numbers = modeCount >= 10
                ? new Help("1-9", "mode by number; 1 then 3 quickly = mode 13, 0 = mode 10")
                : new Help("1-" + modeCount, "mode by number");
        List<Help> keys = new ArrayList<>(List.of(
                new Help("Space/Right", "next mode"),
                new Help("Left", "previous mode"),
                numbers,
                new Help("I", "caption: full, brief, off"),
                new Help("H", "these keys on screen, or not"),
                new Help("P", "screenshot (what the window shows, caption and all)"),
                new Help("Esc", "quit (also while a slow frame is still drawing)")));
        if (comparing) keys.add(3, new Help("Tab", "which side the keys act on: both, left, right"));
        return keys;
    }

    /** The common keys on one line (with the comparison's Tab, and two-digit mode numbers), as {@code labs} prints them. */
    public static String commonLine() {
        return String.join(", ", common(true, 10).stream().map(Help::toString).toList());
    }

    /** A lab's keys and its modes by number, after the common ones: what H prints on the terminal. */
    public static List<String> helpLines(GlLab<?> lab, boolean comparing) {
        List<String> lines = new ArrayList<>();
        lines.add(lab.name() + ": " + String.join(", ", common(comparing, lab.modes().size()).stream().map(Help::toString).toList()));
        for (LabKey key : lab.keys()) lines.add("  " + key);
        for (int i = 0; i < lab.modes().size(); i++) {
            LabMode m = lab.modes().get(i);
            lines.add("  " + (i + 1) + " " + m.id() + ": " + m.description());
        }
        return lines;
    }
}
