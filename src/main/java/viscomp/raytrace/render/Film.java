package viscomp.raytrace.render;

import java.awt.image.BufferedImage;

import viscomp.raytrace.math.Color;
import viscomp.raytrace.scene.FilmEncoding;
import viscomp.raytrace.scene.Quantization;

/** The image being rendered: one linear RGB colour per pixel (a flat array: rows are written by different threads). */
public final class Film {
    private final int width, height;
    private final double[] rgb;

    public Film(int width, int height) {
        this.width = width;
        this.height = height;
        this.rgb = new double[3 * width * height];
    }

    public int width() { return width; }

    public int height() { return height; }

    public void set(int x, int y, Color c) {
        int i = 3 * (y * width + x);
        rgb[i] = c.r();
        rgb[i + 1] = c.g();
        rgb[i + 2] = c.b();
    }

    public Color get(int x, int y) {
        int i = 3 * (y * width + x);
        return new Color(rgb[i], rgb[i + 1], rgb[i + 2]);
    }

    /** The bytes: each channel clamped to [0, 1], encoded, then 255 c rounded or truncated. */
    public BufferedImage toImage(FilmEncoding encoding, Quantization quantization) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        int[] row = new int[width];
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                int i = 3 * (y * width + x);
                row[x] = toByte(rgb[i], encoding, quantization) << 16 | toByte(rgb[i + 1], encoding, quantization) << 8
                        | toByte(rgb[i + 2], encoding, quantization);
            }
            image.setRGB(0, y, width, 1, row, 0, width);
        }
        return image;
    }

    /** One channel to a byte; NaN becomes 0 (it never should arrive here, see {@link RayTracer#tracePrimary}). */
    public static int toByte(double c, FilmEncoding encoding, Quantization quantization) {
        double v = c > 0 ? Math.min(c, 1) : 0;
        if (encoding == FilmEncoding.SRGB) v = v <= 0.0031308 ? 12.92 * v : 1.055 * Math.pow(v, 1 / 2.4) - 0.055;
        return quantization == Quantization.TRUNCATE ? Math.min(255, (int) (255 * v)) : (int) (255 * v + 0.5);
    }
}
