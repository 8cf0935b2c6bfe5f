package viscomp.testing;

import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

import javax.imageio.ImageIO;

/**
 * Pixel assertions for image tests. A failure says what was expected, what was seen and where, and an
 * image comparison writes {@code actual}, {@code expected} and {@code diff} PNGs under
 * {@code target/image-failures/} (the jogl-samples habit).
 */
public final class Images {
    private Images() {}

    public static final Path FAILURES = Path.of("target", "image-failures");

    public static int r(int rgb) { return rgb >> 16 & 0xff; }

    public static int g(int rgb) { return rgb >> 8 & 0xff; }

    public static int b(int rgb) { return rgb & 0xff; }

    /** Largest per-channel difference of two RGB values. */
    public static int channelDistance(int a, int b) {
        return Math.max(Math.abs(r(a) - r(b)), Math.max(Math.abs(g(a) - g(b)), Math.abs(b(a) - b(b))));
    }

    public static String hex(int rgb) {
        return String.format("#%06x", rgb & 0xffffff);
    }

    /** Asserts that pixel (x, y) (top-left origin) is {@code expected} within {@code tolerance} per channel (of 255). */
    public static void assertPixel(BufferedImage image, int x, int y, int expected, int tolerance, String what) {
        int seen = image.getRGB(x, y) & 0xffffff;
        if (channelDistance(seen, expected) > tolerance) {
            fail(what + ": at pixel (" + x + ", " + y + ") expected " + hex(expected) + " (within " + tolerance
                    + "/255 per channel) but saw " + hex(seen));
        }
    }

    /**
     * Asserts two images of one size agree: at most {@code allowedOver} pixels may differ by more than
     * {@code tolerance}/255 in a channel. On failure writes actual, expected and diff PNGs named {@code name}.
     */
    public static void assertSimilar(BufferedImage expected, BufferedImage actual, int tolerance, int allowedOver, String name) {
        if (expected.getWidth() != actual.getWidth() || expected.getHeight() != actual.getHeight()) {
            writeFailure(name, expected, actual, null);
            fail(name + ": expected a " + expected.getWidth() + "x" + expected.getHeight() + " image but saw "
                    + actual.getWidth() + "x" + actual.getHeight());
        }
        int w = expected.getWidth(), h = expected.getHeight();
        BufferedImage diff = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        int over = 0, worst = 0, wx = -1, wy = -1;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int e = expected.getRGB(x, y), a = actual.getRGB(x, y);
                int d = channelDistance(e, a);
                if (d > tolerance) over++;
                if (d > worst) { worst = d; wx = x; wy = y; }
                int v = Math.min(255, d * 8);
                diff.setRGB(x, y, d > tolerance ? 0xff0000 | (255 - v) / 2 << 8 : v << 16 | v << 8 | v);
            }
        }
        if (over > allowedOver) {
            Path dir = writeFailure(name, expected, actual, diff);
            fail(name + ": " + over + " pixels differ by more than " + tolerance + "/255 (allowed " + allowedOver
                    + "); worst " + worst + "/255 at (" + wx + ", " + wy + "): expected " + hex(expected.getRGB(wx, wy))
                    + ", saw " + hex(actual.getRGB(wx, wy)) + "; images in " + dir);
        }
    }

    /** How many pixels of two images of one size differ by more than {@code tolerance}/255 in a channel. */
    public static int pixelsOver(BufferedImage expected, BufferedImage actual, int tolerance) {
        int over = 0;
        for (int y = 0; y < expected.getHeight(); y++) {
            for (int x = 0; x < expected.getWidth(); x++)
                if (channelDistance(expected.getRGB(x, y), actual.getRGB(x, y)) > tolerance) over++;
        }
        return over;
    }

    /** The image with its rows in reverse order (upside down). */
    public static BufferedImage flippedVertically(BufferedImage image) {
        int w = image.getWidth(), h = image.getHeight();
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) out.setRGB(x, h - 1 - y, image.getRGB(x, y));
        return out;
    }

    /**
     * Whether {@code actual} is {@code expected} upside down: it does not match as it is, but flipped top to bottom it
     * does (at most {@code allowedOver} pixels over {@code tolerance}). Images of different sizes are not.
     */
    public static boolean isUpsideDown(BufferedImage expected, BufferedImage actual, int tolerance, int allowedOver) {
        if (expected.getWidth() != actual.getWidth() || expected.getHeight() != actual.getHeight()) return false;
        return pixelsOver(expected, actual, tolerance) > allowedOver
                && pixelsOver(expected, flippedVertically(actual), tolerance) <= allowedOver;
    }

    /** Writes actual/expected/diff for a failed comparison; returns the folder. */
    public static Path writeFailure(String name, BufferedImage expected, BufferedImage actual, BufferedImage diff) {
        try {
            Files.createDirectories(FAILURES);
            if (actual != null) ImageIO.write(actual, "png", FAILURES.resolve(name + "-actual.png").toFile());
            if (expected != null) ImageIO.write(expected, "png", FAILURES.resolve(name + "-expected.png").toFile());
            if (diff != null) ImageIO.write(diff, "png", FAILURES.resolve(name + "-diff.png").toFile());
            return FAILURES.toAbsolutePath();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    public static File write(BufferedImage image, Path file, String format) {
        try {
            Files.createDirectories(file.toAbsolutePath().getParent());
            if (!ImageIO.write(image, format, file.toFile())) throw new IOException("no ImageIO writer for " + format);
            return file.toFile();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** A 3-byte BGR copy (JPEG and BMP writers refuse images with alpha or packed int layouts in some JDKs). */
    public static BufferedImage toBgr(BufferedImage image) {
        BufferedImage copy = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_3BYTE_BGR);
        copy.getGraphics().drawImage(image, 0, 0, null);
        return copy;
    }
}
