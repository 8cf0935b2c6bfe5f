package viscomp.sampling;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("sampling")
class MipPyramidTest {
    static Image random(int w, int h, long seed) {
        Random random = new Random(seed);
        Image image = new Image(w, h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) image.setRgba(x, y, random.nextFloat(), random.nextFloat(), random.nextFloat(), 1);
        return image;
    }

    static double mean(Image image, int channel) {
        double sum = 0;
        for (int y = 0; y < image.height(); y++) for (int x = 0; x < image.width(); x++) sum += image.get(x, y, channel);
        return sum / (image.width() * image.height());
    }

    @Test
    void levelSizesFollowGlsFloorRuleDownToOneByOne() {
        MipPyramid p = MipPyramid.build(random(13, 7, 1));
        String[] expected = {"13x7", "6x3", "3x1", "1x1"};
        assertEquals(expected.length, p.levels(), "levels of 13x7: floor(log2 13) + 1");
        for (int i = 0; i < expected.length; i++) assertEquals(expected[i], p.level(i).width() + "x" + p.level(i).height(), "level " + i);
        assertEquals(10, MipPyramid.levelCount(512, 512));
        assertEquals(9, MipPyramid.levelCount(1, 300));
        assertEquals(1, MipPyramid.levelCount(1, 1));
    }

    @Test
    void theBoxFilterAveragesEachTwoByTwoBlockOfAPowerOfTwoImage() {
        Image base = random(4, 2, 2);
        Image level1 = MipPyramid.build(base).level(1);
        for (int x = 0; x < 2; x++) {
            double expected = (base.get(2 * x, 0, 1) + base.get(2 * x + 1, 0, 1) + base.get(2 * x, 1, 1) + base.get(2 * x + 1, 1, 1)) / 4;
            assertEquals(expected, level1.get(x, 0, 1), 1e-6, "level 1 texel " + x);
        }
    }

    @Test
    void theBoxFilterKeepsTheMeanOfEveryLevelEvenForOddSizes() {
        Image base = random(13, 7, 3);
        MipPyramid p = MipPyramid.build(base);
        for (int i = 1; i < p.levels(); i++) {
            assertEquals(mean(base, 0), mean(p.level(i), 0), 1e-5,
                    "mean of level " + i + " (" + p.level(i).width() + "x" + p.level(i).height() + ")");
        }
    }

    @Test
    void lanczosKeepsAConstantAndTreatsARepeatingTextureAsTiling() {
        Image grey = new Image(16, 8).fill(0.4f, 0.4f, 0.4f, 1);
        MipPyramid flat = MipPyramid.build(grey, PyramidFilter.LANCZOS3, WrapMode.CLAMP_TO_EDGE);
        for (int i = 0; i < flat.levels(); i++) assertEquals(0.4, flat.level(i).get(0, 0, 0), 1e-6, "constant at level " + i);

        // Shifting a tiling texture by two texels shifts its level 1 by one texel, edges included.
        Image base = random(16, 8, 4), shifted = new Image(16, 8);
        float[] px = new float[4];
        for (int y = 0; y < 8; y++) {
            for (int x = 0; x < 16; x++) {
                base.getRgba(x, y, px);
                shifted.setRgba((x + 2) % 16, y, px[0], px[1], px[2], px[3]);
            }
        }
        Image a = MipPyramid.build(base, PyramidFilter.LANCZOS3, WrapMode.REPEAT).level(1);
        Image b = MipPyramid.build(shifted, PyramidFilter.LANCZOS3, WrapMode.REPEAT).level(1);
        for (int y = 0; y < 4; y++) {
            for (int x = 0; x < 8; x++)
                assertEquals(a.get(x, y, 0), b.get((x + 1) % 8, y, 0), 1e-5, "level-1 texel (" + x + ", " + y + ")");
        }
    }

    @Test
    void lanczosIsSharperThanTheBoxOnTheSameImage() {
        // A smooth ramp survives Lanczos better than box: compare the variance left at level 2.
        Image base = new Image(64, 64);
        for (int y = 0; y < 64; y++) for (int x = 0; x < 64; x++) {
            float v = (float) (0.5 + 0.4 * Math.sin(2 * Math.PI * x / 10.0));
            base.setRgba(x, y, v, v, v, 1);
        }
        double box = variance(MipPyramid.build(base, PyramidFilter.BOX, WrapMode.REPEAT).level(2));
        double lanczos = variance(MipPyramid.build(base, PyramidFilter.LANCZOS3, WrapMode.REPEAT).level(2));
        assertTrue(lanczos > box,
                "a period of 10 texels is 2.5 texels at level 2: Lanczos keeps more of it (" + lanczos + ") than box (" + box + ")");
    }

    @Test
    void levelsOfTheWrongSizeAreRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> MipPyramid.of(List.of(new Image(8, 8), new Image(3, 4))));
        assertTrue(e.getMessage().contains("4x4"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> MipPyramid.of(List.of(new Image(1, 1), new Image(1, 1))));
    }

    private static double variance(Image image) {
        double m = mean(image, 0), sum = 0;
        for (int y = 0; y < image.height(); y++) for (int x = 0; x < image.width(); x++) sum += Math.pow(image.get(x, y, 0) - m, 2);
        return sum / (image.width() * image.height());
    }
}
