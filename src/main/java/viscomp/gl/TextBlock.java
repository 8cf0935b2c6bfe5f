package viscomp.gl;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.stream.Collectors;

/**
 * Lines of text on a translucent dark box, laid out and drawn with Java2D (a real font, antialiased, words
 * wrapped to a width): what the demos' caption and help overlay show. {@link TextOverlay} puts the picture on
 * screen; {@link #text()} is what it says, for tests.
 */
public final class TextBlock {
    /** How a line looks: the heading, the live values, a note, a warning. */
    public enum Tone {
        TITLE(Font.BOLD, new Color(255, 255, 255)), VALUE(Font.BOLD, new Color(255, 222, 110)), NOTE(Font.PLAIN,
                new Color(228, 228, 228)), WARNING(Font.BOLD, new Color(255, 140, 96));

        final int style;
        final Color colour;

        Tone(int style, Color colour) {
            this.style = style;
            this.colour = colour;
        }
    }

    /** One line: {@code text} from the left (wrapped), {@code right} at the right edge (empty: none). */
    public record Line(String text, String right, Tone tone) {
        public Line {
            Objects.requireNonNull(text, "text");
            Objects.requireNonNull(right, "right");
            Objects.requireNonNull(tone, "tone");
        }

        public Line(String text, Tone tone) {
            this(text, "", tone);
        }
    }

    /** The box: dark, and translucent enough that the picture shows under a caption (the help's is denser). */
    private static final Color BACKGROUND = new Color(12, 12, 16, 178);
    private static final Color DENSE_BACKGROUND = new Color(12, 12, 16, 230);
    private static final String FONT_FAMILY = Font.SANS_SERIF; // DejaVu Sans on Debian (fontconfig)

    private final List<Line> lines;
    private final int fontPixels;
    private final int maxWidth;
    private final Color accent;
    private final boolean dense;
    private BufferedImage image; // drawn once, when first asked for

    /**
     * @param fontPixels the font's size in pixels (its em; capitals are about 0.73 of it)
     * @param maxWidth   the widest the box may be, in pixels; longer lines wrap at spaces
     * @param accent     a bar down the box's left edge (e.g. the side of a comparison the keys act on), or null
     */
    public TextBlock(List<Line> lines, int fontPixels, int maxWidth, Color accent) {
        this(lines, fontPixels, maxWidth, accent, false);
    }

    private TextBlock(List<Line> lines, int fontPixels, int maxWidth, Color accent, boolean dense) {
        this.lines = List.copyOf(lines);
        this.fontPixels = Math.max(6, fontPixels);
        this.maxWidth = Math.max(4 * this.fontPixels, maxWidth);
        this.accent = accent;
        this.dense = dense;
    }

    /** A box that covers what is under it more (the help over the picture). */
    public static TextBlock dense(List<Line> lines, int fontPixels, int maxWidth) {
        return new TextBlock(lines, fontPixels, maxWidth, null, true);
    }

    public List<Line> lines() {
        return lines;
    }

    public int fontPixels() {
        return fontPixels;
    }

    /** What the box says: one line of text per line (the right-hand part after a tab). */
    public String text() {
        return lines.stream().map(l -> l.right().isEmpty() ? l.text() : l.text() + "\t" + l.right()).collect(Collectors.joining("\n"));
    }

    public int width() {
        return image().getWidth();
    }

    public int height() {
        return image().getHeight();
    }

    /** The box as an image (premultiplied alpha, so it can be blended with GL_ONE, GL_ONE_MINUS_SRC_ALPHA). */
    public BufferedImage image() {
        if (image == null) image = draw();
        return image;
    }

    private Font font(Tone tone) {
        return new Font(FONT_FAMILY, tone.style, fontPixels);
    }

    private record Row(String left, String right, Tone tone) {}

    private BufferedImage draw() {
        int pad = Math.max(3, Math.round(fontPixels * 0.4f));
        int bar = accent == null ? 0 : Math.max(3, fontPixels / 5);
        int inner = maxWidth - 2 * pad - bar;
        Graphics2D scratch = new BufferedImage(1, 1, BufferedImage.TYPE_INT_ARGB_PRE).createGraphics();
        List<Row> rows = new ArrayList<>();
        int widest = 0;
        for (Line line : lines) {
            FontMetrics fm = scratch.getFontMetrics(font(line.tone()));
            List<String> wrapped = wrap(line.text(), fm, inner);
            int gap = fontPixels;
            String last = wrapped.get(wrapped.size() - 1);
            boolean rightBeside = line.right().isEmpty() || fm.stringWidth(last) + gap + fm.stringWidth(line.right()) <= inner;
            for (int i = 0; i < wrapped.size(); i++) {
                boolean lastRow = i == wrapped.size() - 1;
                String right = lastRow && rightBeside ? line.right() : "";
                rows.add(new Row(wrapped.get(i), right, line.tone()));
                widest = Math.max(widest, fm.stringWidth(wrapped.get(i)) + (right.isEmpty() ? 0 : gap + fm.stringWidth(right)));
            }
            if (!rightBeside) {
                rows.add(new Row("", line.right(), line.tone()));
                widest = Math.max(widest, fm.stringWidth(line.right()));
            }
        }
        FontMetrics fm = scratch.getFontMetrics(font(Tone.TITLE));
        scratch.dispose();
        int rowHeight = fm.getAscent() + fm.getDescent();
        int width = Math.min(maxWidth, widest + 2 * pad + bar);
        int height = rows.size() * rowHeight + 2 * pad - fm.getDescent() / 2;

        BufferedImage box = new BufferedImage(width, height, BufferedImage.TYPE_INT_ARGB_PRE);
        Graphics2D g = box.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_FRACTIONALMETRICS, RenderingHints.VALUE_FRACTIONALMETRICS_ON);
        g.setColor(dense ? DENSE_BACKGROUND : BACKGROUND);
        g.fillRect(0, 0, width, height);
        if (accent != null) {
            g.setColor(accent);
            g.fillRect(0, 0, bar, height);
        }
        int baseline = pad + fm.getAscent() - fm.getDescent() / 4;
        for (Row row : rows) {
            g.setFont(font(row.tone()));
            g.setColor(row.tone().colour);
            g.drawString(row.left(), bar + pad, baseline);
            if (!row.right().isEmpty()) g.drawString(row.right(), width - pad - g.getFontMetrics().stringWidth(row.right()), baseline);
            baseline += rowHeight;
        }
        g.dispose();
        return box;
    }

    /** Words into rows no wider than {@code width}; a word wider than a row is cut. Never empty. */
    static List<String> wrap(String text, FontMetrics fm, int width) {
        List<String> rows = new ArrayList<>();
        StringBuilder row = new StringBuilder();
        for (String word : text.split(" ", -1)) {
            String candidate = row.length() == 0 ? word : row + " " + word;
            if (fm.stringWidth(candidate) <= width) {
                row.setLength(0);
                row.append(candidate);
                continue;
            }
            if (row.length() > 0) rows.add(row.toString());
            row.setLength(0);
            while (fm.stringWidth(word) > width && word.length() > 1) { // one word wider than the row: cut it
                int fit = 1;
                while (fit < word.length() && fm.stringWidth(word.substring(0, fit + 1)) <= width) fit++;
                rows.add(word.substring(0, fit));
                word = word.substring(fit);
            }
            row.append(word);
        }
        rows.add(row.toString());
        return rows;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof TextBlock b && b.fontPixels == fontPixels && b.maxWidth == maxWidth && b.lines.equals(lines)
                && Objects.equals(b.accent, accent) && b.dense == dense;
    }

    @Override
    public int hashCode() {
        return Objects.hash(lines, fontPixels, maxWidth, accent, dense);
    }
}
