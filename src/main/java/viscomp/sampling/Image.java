package viscomp.sampling;

import java.awt.image.BufferedImage;
import java.awt.image.ColorModel;
import java.awt.image.Raster;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import javax.imageio.ImageIO;

import viscomp.AtomicFiles;
import viscomp.BadInputException;

/**
 * An image of linear floating-point RGBA values, the form the sampler filters. Row 0 is the top row of
 * the file, as in every image viewer; texture coordinates run the other way ({@link Sampler}: t = 0 is
 * the bottom row, row {@code height - 1}).
 *
 * <p>Reading decodes the file's 8-bit values with a {@link ColorSpace}; writing encodes them again, so
 * {@code read(f, space).write(g, space)} gives back the same bytes.
 */
public final class Image {
    private final int width;
    private final int height;
    // Interleaved r, g, b, a, row by row from the top: the sampler reads this array directly.
    final float[] rgba;

    /** A transparent black image. */
    public Image(int width, int height) {
        if (width < 1 || height < 1) {
            throw new IllegalArgumentException("an image needs at least one pixel, got " + width + "x" + height);
        }
        if ((long) width * height > Integer.MAX_VALUE / 4) {
            throw new IllegalArgumentException("image too large: " + width + "x" + height);
        }
        this.width = width;
        this.height = height;
        this.rgba = new float[width * height * 4];
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    /** Channel 0..3 (r, g, b, a) of pixel (x, y), y = 0 the top row. */
    public float get(int x, int y, int channel) {
        return rgba[index(x, y) + checkChannel(channel)];
    }

    public void set(int x, int y, int channel, float v) {
        rgba[index(x, y) + checkChannel(channel)] = v;
    }

    /** Copies the four channels of pixel (x, y) into {@code out[0..3]}. */
    public void getRgba(int x, int y, float[] out) {
        System.arraycopy(rgba, index(x, y), out, 0, 4);
    }

    public void setRgba(int x, int y, float r, float g, float b, float a) {
        int i = index(x, y);
        rgba[i] = r;
        rgba[i + 1] = g;
        rgba[i + 2] = b;
        rgba[i + 3] = a;
    }

    /** Every pixel set to one colour. */
    public Image fill(float r, float g, float b, float a) {
        for (int i = 0; i < rgba.length; i += 4) {
            rgba[i] = r;
            rgba[i + 1] = g;
            rgba[i + 2] = b;
            rgba[i + 3] = a;
        }
        return this;
    }

    public Image copy() {
        Image copy = new Image(width, height);
        System.arraycopy(rgba, 0, copy.rgba, 0, rgba.length);
        return copy;
    }

    /**
     * This image as an 8-bit file in {@code space} would hold it: every value encoded, rounded and decoded
     * again. A GL texture made from the file holds exactly these values, so CPU references compare fairly.
     */
    public Image quantized(ColorSpace space) {
        Image q = new Image(width, height);
        for (int i = 0; i < rgba.length; i++) {
            boolean alpha = (i & 3) == 3;
            ColorSpace s = alpha ? ColorSpace.LINEAR : space;
            q.rgba[i] = s.decode(s.encode(rgba[i]));
        }
        return q;
    }

    /**
     * Reads a PNG or JPEG (or anything ImageIO reads).
     *
     * @throws BadInputException naming the file when it is missing, unreadable or not an image
     */
    public static Image read(Path file, ColorSpace space) {
        return fromBufferedImage(readFile(file), space);
    }

    /**
     * Reads an image file as ImageIO decodes it (8 bits a channel for PNG and JPEG).
     *
     * @throws BadInputException naming the file when it is missing, unreadable, not an image or empty
     */
    public static BufferedImage readFile(Path file) {
        if (!Files.isRegularFile(file)) throw new BadInputException(file, "no such image file");
        BufferedImage image;
        try {
            image = ImageIO.read(file.toFile());
        } catch (IOException | RuntimeException e) {
            throw new BadInputException(file, "cannot decode the image: " + e.getMessage(), e);
        }
        if (image == null) throw new BadInputException(file, "not an image ImageIO can read (expected PNG or JPEG)");
        if (image.getWidth() < 1 || image.getHeight() < 1) throw new BadInputException(file, "the image has no pixels");
        return image;
    }

    /** Decodes any BufferedImage: grey images from their samples, the rest through their sRGB ARGB values. */
    public static Image fromBufferedImage(BufferedImage image, ColorSpace space) {
        Image result = new Image(image.getWidth(), image.getHeight());
        if (isGrey(image)) {
            Raster raster = image.getRaster();
            boolean hasAlpha = raster.getNumBands() > 1;
            double greyMax = (1 << image.getColorModel().getComponentSize(0)) - 1;
            double alphaMax = hasAlpha ? (1 << image.getColorModel().getComponentSize(1)) - 1 : 1;
            for (int y = 0; y < result.height; y++) {
                for (int x = 0; x < result.width; x++) {
                    int sample = raster.getSample(x, y, 0);
                    float v = greyMax == 255 ? space.decode(sample) : (float) space.decode(sample / greyMax);
                    float a = hasAlpha ? (float) (raster.getSample(x, y, 1) / alphaMax) : 1f;
                    result.setRgba(x, y, v, v, v, a);
                }
            }
            return result;
        }
        int[] row = new int[result.width];
        for (int y = 0; y < result.height; y++) {
            image.getRGB(0, y, result.width, 1, row, 0, result.width);
            for (int x = 0; x < result.width; x++) {
                int argb = row[x];
                result.setRgba(x, y, space.decode(argb >> 16 & 0xff), space.decode(argb >> 8 & 0xff),
                        space.decode(argb & 0xff), (argb >>> 24) / 255f);
            }
        }
        return result;
    }

    /**
     * Encodes every channel to 8 bits: TYPE_INT_ARGB when some pixel is not opaque, else TYPE_INT_RGB.
     */
    public BufferedImage toBufferedImage(ColorSpace space) {
        int[] argb = new int[width * height];
        boolean opaque = true;
        for (int p = 0, i = 0; p < argb.length; p++, i += 4) {
            int a = ColorSpace.LINEAR.encode(rgba[i + 3]);
            opaque &= a == 255;
            argb[p] = a << 24 | space.encode(rgba[i]) << 16 | space.encode(rgba[i + 1]) << 8 | space.encode(rgba[i + 2]);
        }
        BufferedImage image = new BufferedImage(width, height, opaque ? BufferedImage.TYPE_INT_RGB : BufferedImage.TYPE_INT_ARGB);
        image.setRGB(0, 0, width, height, argb, 0, width);
        return image;
    }

    /** Writes a PNG completely or not at all ({@link AtomicFiles}). */
    public void write(Path png, ColorSpace space) {
        BufferedImage image = toBufferedImage(space);
        AtomicFiles.write(png, out -> {
            if (!ImageIO.write(image, "png", out)) throw new IOException("no PNG writer");
        });
    }

    /**
     * The 8-bit values of a BufferedImage as 0xAARRGGBB, one int a pixel, row by row from the top. Grey
     * images are read from their samples: {@code getRGB} would treat Java's grey colour space as linear and
     * brighten every value on its way to sRGB (8 becomes 50).
     */
    static int[] argb8(BufferedImage image) {
        int w = image.getWidth(), h = image.getHeight();
        int[] argb = new int[w * h];
        if (!isGrey(image)) {
            image.getRGB(0, 0, w, h, argb, 0, w);
            return argb;
        }
        Raster raster = image.getRaster();
        boolean hasAlpha = raster.getNumBands() > 1;
        int greyShift = Math.max(0, image.getColorModel().getComponentSize(0) - 8);
        int alphaShift = hasAlpha ? Math.max(0, image.getColorModel().getComponentSize(1) - 8) : 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int v = raster.getSample(x, y, 0) >> greyShift;
                int a = hasAlpha ? raster.getSample(x, y, 1) >> alphaShift : 255;
                argb[y * w + x] = a << 24 | v << 16 | v << 8 | v;
            }
        }
        return argb;
    }

    private static boolean isGrey(BufferedImage image) {
        ColorModel cm = image.getColorModel();
        return cm.getColorSpace().getType() == java.awt.color.ColorSpace.TYPE_GRAY
                && !(cm instanceof java.awt.image.IndexColorModel)
                && cm.getNumComponents() <= 2;
    }

    private int index(int x, int y) {
        if (x < 0 || x >= width || y < 0 || y >= height) {
            throw new IndexOutOfBoundsException("pixel (" + x + ", " + y + ") is outside the " + width + "x" + height + " image");
        }
        return (y * width + x) * 4;
    }

    private static int checkChannel(int channel) {
        if (channel < 0 || channel > 3) throw new IndexOutOfBoundsException("channel " + channel + " is not one of 0..3 (r, g, b, a)");
        return channel;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Image other && other.width == width && other.height == height && Arrays.equals(other.rgba, rgba);
    }

    @Override
    public int hashCode() {
        return 31 * (31 * width + height) + Arrays.hashCode(rgba);
    }

    @Override
    public String toString() {
        return "Image " + width + "x" + height;
    }
}
