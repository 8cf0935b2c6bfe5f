package viscomp.raytrace.render;

import java.awt.image.BufferedImage;

import viscomp.raytrace.math.Color;
import viscomp.raytrace.scene.FilmEncoding;
import viscomp.raytrace.scene.Quantization;

/**
 * The image being rendered: one linear RGB colour per pixel (a flat array: rows are written by different threads). Kept as
 * float, not double, which halves the film, the largest thing a render allocates ({@link RenderMemory}): the output is 8
 * bits a channel, and a float is within 2^-24 (relative) of the double it stores, a 65,000th of one step of 255. That is
 * exact enough everywhere but at a rounding boundary, where scene files put many colours (0.9 x 255 = 229.5: the double
 * 0.9 rounds up to 230, the float 0.9f down to 229); there {@link #set} stores the neighbouring float on the double's
 * side, so the bytes are those of a double film for the encoding and quantization the film was made for.
 */
public final class Film {
    /** Bytes per pixel: three floats. */
    public static final int BYTES_PER_PIXEL = 3 * Float.BYTES;

    private final int width, height;
    private final float[] rgb;
    private final FilmEncoding encoding;
    private final Quantization quantization;

    /** A film for linear values rounded to bytes (the defaults). */
    public Film(int width, int height) {
        this(width, height, FilmEncoding.LINEAR, Quantization.ROUND);
    }

    /** A film whose bytes will be encoded and quantized so (the floats it keeps give the bytes a double would). */
    public Film(int width, int height, FilmEncoding encoding, Quantization quantization) {
        if (width < 1 || height < 1 || 3L * width * height > Integer.MAX_VALUE - 8) {
            throw new IllegalArgumentException("a film of " + width + "x" + height + " pixels cannot be held in one array");
        }
        this.width = width;
        this.height = height;
        this.rgb = new float[3 * width * height];
        this.encoding = encoding;
        this.quantization = quantization;
    }

    public int width() { return width; }

    public int height() { return height; }

    public void set(int x, int y, Color c) {
        int i = 3 * (y * width + x);
        rgb[i] = keep(c.r());
        rgb[i + 1] = keep(c.g());
        rgb[i + 2] = keep(c.b());
    }

    /** The float nearest to {@code c} that gives c's byte: (float) c, or its neighbour on c's side of a rounding boundary. */
    private float keep(double c) {
        float f = (float) c;
        if (toByte(f, encoding, quantization) == toByte(c, encoding, quantization)) return f;
        return c > f ? Math.nextUp(f) : Math.nextDown(f);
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
