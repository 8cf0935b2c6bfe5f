package viscomp.sampling;

import java.awt.image.BufferedImage;
import java.util.function.BiPredicate;

/**
 * Which pixels a comparison leaves out. From an image, as the CSE167 grader's watermark mask is drawn:
 * a pixel that is not black (any of r, g, b above 0) is excluded, a black pixel is compared.
 */
public final class Mask {
    private final int width;
    private final int height;
    private final boolean[] excluded;

    private Mask(int width, int height, boolean[] excluded) {
        this.width = width;
        this.height = height;
        this.excluded = excluded;
    }

    /** Excludes the non-black pixels of {@code image}. */
    public static Mask excludingNonBlack(BufferedImage image) {
        int[] argb = Image.argb8(image);
        boolean[] excluded = new boolean[argb.length];
        for (int i = 0; i < argb.length; i++) excluded[i] = (argb[i] & 0xffffff) != 0;
        return new Mask(image.getWidth(), image.getHeight(), excluded);
    }

    /** Excludes pixel (x, y) (y = 0 the top row) where {@code exclude} says so. */
    public static Mask of(int width, int height, BiPredicate<Integer, Integer> exclude) {
        boolean[] excluded = new boolean[width * height];
        for (int y = 0; y < height; y++) for (int x = 0; x < width; x++) excluded[y * width + x] = exclude.test(x, y);
        return new Mask(width, height, excluded);
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    public boolean excluded(int x, int y) {
        return excluded[y * width + x];
    }

    public long excludedCount() {
        long n = 0;
        for (boolean e : excluded) if (e) n++;
        return n;
    }
}
