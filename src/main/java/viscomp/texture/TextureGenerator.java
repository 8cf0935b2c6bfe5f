package viscomp.texture;

import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;

/**
 * Images whose every texel is known, for tests and for seeing what a lab does with texture
 * coordinates: a checkerboard and a UV grid whose cells each have their own colour and label.
 */
public final class TextureGenerator {
    private TextureGenerator() {}

    /** A checkerboard of {@code cells x cells} squares; the top-left square has colour {@code a}. */
    public static BufferedImage checkerboard(int width, int height, int cells, int a, int b) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                int cx = x * cells / width;
                int cy = y * cells / height;
                image.setRGB(x, y, ((cx + cy) & 1) == 0 ? a : b);
            }
        }
        return image;
    }

    /**
     * The colour of UV-grid cell (column i from the left, row j from the top) of an n x m grid:
     * red grows to the right, green grows downwards, blue marks the checker parity. Every cell differs.
     */
    public static int uvCellColour(int i, int j, int columns, int rows) {
        int r = columns == 1 ? 0 : 40 + 200 * i / (columns - 1);
        int g = rows == 1 ? 0 : 40 + 200 * j / (rows - 1);
        int b = ((i + j) & 1) == 0 ? 60 : 200;
        return r << 16 | g << 8 | b;
    }

    /**
     * A UV grid: {@code columns x rows} cells of {@link #uvCellColour}; with {@code labels} each cell
     * carries its "i,j" in its top-left quarter (the rest of the cell is the plain colour).
     */
    public static BufferedImage uvGrid(int width, int height, int columns, int rows, boolean labels) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                image.setRGB(x, y, uvCellColour(x * columns / width, y * rows / height, columns, rows));
            }
        }
        if (labels) {
            Graphics2D g = image.createGraphics();
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            int cw = width / columns;
            int ch = height / rows;
            g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, Math.max(8, Math.min(cw, ch) / 5)));
            g.setColor(Color.BLACK);
            for (int j = 0; j < rows; j++) {
                for (int i = 0; i < columns; i++) {
                    g.drawString(i + "," + j, i * cw + Math.max(2, cw / 16), j * ch + Math.max(9, ch / 4));
                }
            }
            g.dispose();
        }
        return image;
    }
}
