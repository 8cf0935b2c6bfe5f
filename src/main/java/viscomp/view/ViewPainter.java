package viscomp.view;

import java.awt.AlphaComposite;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

/**
 * Draws what {@code view} shows into a width x height area: the picture scaled to fit (its aspect kept, bars
 * around it), the caption in a band across the top, and the keys when asked. Text is Java2D's (antialiased system
 * fonts), sized to the area so that it stays readable on a projector; the window and its PNGs use the same drawing.
 */
public final class ViewPainter {
    private ViewPainter() {}

    private static final Color BAND = new Color(0, 0, 0, 170);
    private static final Color TEXT = new Color(255, 255, 240);

    public static void paint(Graphics2D g, BufferedImage picture, int width, int height, List<String> caption, List<String> help) {
        g.setColor(Color.BLACK);
        g.fillRect(0, 0, width, height);
        double scale = Math.min((double) width / picture.getWidth(), (double) height / picture.getHeight());
        int w = (int) Math.round(picture.getWidth() * scale), h = (int) Math.round(picture.getHeight() * scale);
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION,
                scale < 1.5 ? RenderingHints.VALUE_INTERPOLATION_BILINEAR : RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
        g.drawImage(picture, (width - w) / 2, (height - h) / 2, w, h, null);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        if (!caption.isEmpty()) band(g, caption, width, 0, height);
        if (!help.isEmpty()) box(g, help, width, height);
    }

    /** The picture with the caption (and the keys) drawn over it, at the picture's own size: what P writes. */
    public static BufferedImage compose(BufferedImage picture, List<String> caption, List<String> help) {
        BufferedImage out = new BufferedImage(picture.getWidth(), picture.getHeight(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = out.createGraphics();
        paint(g, picture, out.getWidth(), out.getHeight(), caption, help);
        g.dispose();
        return out;
    }

    /** Where a caption line may be broken when it is wider than the area: between its parts. */
    public static final String SEPARATOR = "   ";

    /**
     * Lines in a translucent band across the area's top. The font grows with the area (a 24th of its height, a 45th of
     * its width, 11 to 40 pixels), so it reads from the back of a lecture hall on a projector; a line wider than the
     * area is broken between its parts ({@link #SEPARATOR}).
     */
    private static void band(Graphics2D g, List<String> lines, int width, int top, int height) {
        Font font = new Font(Font.SANS_SERIF, Font.BOLD, 1)
                .deriveFont((float) Math.max(11, Math.min(40, Math.min(height / 24.0, width / 45.0))));
        g.setFont(font);
        FontMetrics m = g.getFontMetrics();
        int lineHeight = m.getHeight(), pad = Math.max(3, lineHeight / 4);
        List<String> wrapped = new ArrayList<>();
        for (String line : lines) wrapped.addAll(wrap(line, m, width - 4 * pad));
        g.setComposite(AlphaComposite.SrcOver);
        g.setColor(BAND);
        g.fillRect(0, top, width, wrapped.size() * lineHeight + 2 * pad);
        g.setColor(TEXT);
        for (int i = 0; i < wrapped.size(); i++) g.drawString(wrapped.get(i), pad * 2, top + pad + i * lineHeight + m.getAscent());
    }

    /** {@code line} broken between its parts into lines no wider than {@code maxWidth} (a single part wider stays whole). */
    static List<String> wrap(String line, FontMetrics m, int maxWidth) {
        List<String> out = new ArrayList<>();
        StringBuilder current = new StringBuilder();
        for (String part : line.split(SEPARATOR)) {
            String tried = current.length() == 0 ? part : current + SEPARATOR + part;
            if (current.length() > 0 && m.stringWidth(tried) > maxWidth) {
                out.add(current.toString());
                current = new StringBuilder(part);
            } else {
                current = new StringBuilder(tried);
            }
        }
        if (current.length() > 0) out.add(current.toString());
        return out;
    }

    /** Lines in a translucent box in the middle of the area. */
    private static void box(Graphics2D g, List<String> lines, int width, int height) {
        Font font = fitting(g, lines, width * 0.8, Math.min(height * 0.8 / (lines.size() + 1) / 1.2, height / 20.0));
        g.setFont(font);
        FontMetrics m = g.getFontMetrics();
        int lineHeight = m.getHeight(), pad = lineHeight / 2;
        int boxWidth = 0;
        for (String line : lines) boxWidth = Math.max(boxWidth, m.stringWidth(line));
        boxWidth += 2 * pad;
        int boxHeight = lines.size() * lineHeight + 2 * pad;
        int x = (width - boxWidth) / 2, y = (height - boxHeight) / 2;
        g.setColor(new Color(0, 0, 0, 200));
        g.fillRoundRect(x, y, boxWidth, boxHeight, pad, pad);
        g.setColor(TEXT);
        for (int i = 0; i < lines.size(); i++) g.drawString(lines.get(i), x + pad, y + pad + i * lineHeight + m.getAscent());
    }

    /** The bold sans-serif font, at most {@code maxSize} points, whose widest line fits in {@code maxWidth}. */
    private static Font fitting(Graphics2D g, List<String> lines, double maxWidth, double maxSize) {
        Font font = new Font(Font.SANS_SERIF, Font.BOLD, 100);
        FontMetrics m = g.getFontMetrics(font);
        int widest = 1;
        for (String line : lines) widest = Math.max(widest, m.stringWidth(line));
        double size = Math.max(8, Math.min(maxSize, 100 * maxWidth / widest));
        return font.deriveFont((float) size);
    }
}
