package viscomp.sampling;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;

/**
 * The sampling lab's marks. Step 1: {@link WrapMode#wrap}; step 2: the bilinear filter in
 * {@code Sampler.bilinear} (it needs step 1); step 3: {@link Sampler#lambdaBase(int, int, double, double, double, double)}.
 * Every expected value here follows from the OpenGL 4.5 core specification, sections 8.14 and 8.15.
 */
@Tag("sampling")
class SamplerGradedTest {
    private static void expectWraps(WrapMode mode, int size, long[] coords, int[] expected) {
        for (int k = 0; k < coords.length; k++) {
            assertEquals(expected[k], mode.wrap(coords[k], size),
                    mode + ".wrap(" + coords[k] + ", " + size + "): expected texel index " + expected[k]);
        }
    }

    @Test
    @Graded(lab = "sampling", points = 1, hint = "Step 1: WrapMode.wrap for REPEAT (use s, t modulo 1, on texel indices)")
    void repeatWrapsTexelIndicesModuloTheSize() {
        expectWraps(WrapMode.REPEAT, 4, new long[] {0, 3, 4, 9, -1, -4, -5, 4_000_000_001L}, new int[] {0, 3, 0, 1, 3, 0, 3, 1});
    }

    @Test
    @Graded(lab = "sampling", points = 1, hint = "Step 1: WrapMode.wrap for MIRRORED_REPEAT (every other copy of the texture is reflected)")
    void mirroredRepeatReflectsEveryOtherCopyOfTheTexture() {
        // Size 3: ... 2 1 0 | 0 1 2 | 2 1 0 | 0 1 2 ...
        expectWraps(WrapMode.MIRRORED_REPEAT, 3, new long[] {0, 2, 3, 4, 5, 6, 8, -1, -3, -4, -6},
                new int[] {0, 2, 2, 1, 0, 0, 2, 0, 2, 2, 0});
    }

    @Test
    @Graded(lab = "sampling", points = 1, hint = "Step 1: WrapMode.wrap for CLAMP_TO_EDGE (if s, t > 1 use 1, if s, t < 0 use 0)")
    void clampToEdgeStopsAtTheFirstAndLastTexel() {
        expectWraps(WrapMode.CLAMP_TO_EDGE, 5, new long[] {-7, -1, 0, 2, 4, 5, 99}, new int[] {0, 0, 0, 2, 4, 4, 4});
    }

    @Test
    @Graded(lab = "sampling", points = 1, hint = "Step 1: WrapMode.wrap for CLAMP_TO_BORDER (outside the texture is one ring of border texels)")
    void clampToBorderReachesOneTexelBeyondEachEdge() {
        expectWraps(WrapMode.CLAMP_TO_BORDER, 5, new long[] {-7, -1, 0, 2, 4, 5, 99}, new int[] {-1, -1, 0, 2, 4, 5, 5});
    }

    /** A 2x2 texture, texel (i, j) with j = 0 the bottom row: red 10, 20 below and 30, 40 above. */
    private static Sampler twoByTwo(WrapMode wrap) {
        return new Sampler(MipPyramid.single(twoByTwoImage()), wrap, wrap, MinFilter.LINEAR, MagFilter.LINEAR);
    }

    private static Image twoByTwoImage() {
        Image image = new Image(2, 2);
        image.setRgba(0, 1, 10, 0, 0, 1); // file row 1 is texel row j = 0
        image.setRgba(1, 1, 20, 0, 0, 1);
        image.setRgba(0, 0, 30, 0, 0, 1);
        image.setRgba(1, 0, 40, 0, 0, 1);
        return image;
    }

    private static float linear(Sampler sampler, double s, double t) {
        float[] out = new float[4];
        sampler.sampleLevel(0, MagFilter.LINEAR, s, t, out);
        return out[0];
    }

    @Test
    @Graded(lab = "sampling", points = 2, hint = "Step 2: Sampler.bilinear, texel centres (after step 1)")
    void bilinearAtATexelCentreIsExactlyThatTexel() {
        Sampler sampler = twoByTwo(WrapMode.CLAMP_TO_EDGE);
        assertEquals(10, linear(sampler, 0.25, 0.25), 1e-5, "LINEAR at (s, t) = (0.25, 0.25), the centre of texel (0, 0)");
        assertEquals(20, linear(sampler, 0.75, 0.25), 1e-5, "LINEAR at (0.75, 0.25), the centre of texel (1, 0)");
        assertEquals(30, linear(sampler, 0.25, 0.75), 1e-5, "LINEAR at (0.25, 0.75), the centre of texel (0, 1)");
        assertEquals(40, linear(sampler, 0.75, 0.75), 1e-5, "LINEAR at (0.75, 0.75), the centre of texel (1, 1)");
    }

    @Test
    @Graded(lab = "sampling", points = 2, hint = "Step 2: Sampler.bilinear, weights from the fractions of u - 1/2 and v - 1/2 (after step 1)")
    void bilinearWeighsTheFourTexelsByTheFractionsOfUAndV() {
        Sampler sampler = twoByTwo(WrapMode.CLAMP_TO_EDGE);
        assertEquals(25, linear(sampler, 0.5, 0.5), 1e-5, "LINEAR at (0.5, 0.5), where all four texels meet");
        // u = 1.25, v = 0.75: alpha = 0.75, beta = 0.25.
        double expected = 0.25 * 0.75 * 10 + 0.75 * 0.75 * 20 + 0.25 * 0.25 * 30 + 0.75 * 0.25 * 40;
        assertEquals(expected, linear(sampler, 0.625, 0.375), 1e-5, "LINEAR at (s, t) = (0.625, 0.375)");
    }

    @Test
    @Graded(lab = "sampling", points = 1, hint = "Step 2: Sampler.bilinear, the texels below zero, each axis by its own wrap mode (after step 1)")
    void bilinearAtTheEdgeOfARepeatingTextureBlendsItsFirstAndLastTexels() {
        Sampler sampler = twoByTwo(WrapMode.REPEAT);
        assertEquals(15, linear(sampler, 0, 0.25), 1e-5, "LINEAR at (s, t) = (0, 0.25): texels (1, 0) and (0, 0), half each");
        assertEquals(25, linear(sampler, -1, 0), 1e-5, "LINEAR at (s, t) = (-1, 0): a corner where four texels meet");
        // GL_REPEAT in s only, GL_CLAMP_TO_EDGE in t: s wraps round, t stays on the bottom row.
        Sampler mixed = new Sampler(MipPyramid.single(twoByTwoImage()), WrapMode.REPEAT, WrapMode.CLAMP_TO_EDGE, MinFilter.LINEAR,
                MagFilter.LINEAR);
        assertEquals(15, linear(mixed, 0, 0), 1e-5, "LINEAR at (s, t) = (0, 0) with REPEAT in s and CLAMP_TO_EDGE in t:"
                + " texels (1, 0) and (0, 0), half each, and nothing from the top row");
    }

    @Test
    @Graded(lab = "sampling", points = 1, hint = "Step 3: Sampler.lambdaBase, the scale factor rho in texels")
    void lambdaIsZeroWhenOnePixelStepMovesOneTexel() {
        assertEquals(0, Sampler.lambdaBase(256, 64, 1.0 / 256, 0, 0, 1.0 / 64), 1e-12,
                "λ for a 256x64 texture with ds/dx = 1/256, dt/dy = 1/64");
        assertEquals(-1, Sampler.lambdaBase(256, 64, 0.5 / 256, 0, 0, 0.5 / 64), 1e-12,
                "λ when a pixel step moves half a texel (magnified)");
    }

    @Test
    @Graded(lab = "sampling", points = 2, hint = "Step 3: Sampler.lambdaBase, the longer side of the footprint")
    void lambdaIsLog2OfTheLongerSideOfThePixelsFootprint() {
        assertEquals(2, Sampler.lambdaBase(64, 64, 4.0 / 64, 0, 0, 1.0 / 64), 1e-12,
                "λ for a footprint 4 texels wide and 1 high");
        assertEquals(2, Sampler.lambdaBase(64, 64, 1.0 / 64, 0, 0, -4.0 / 64), 1e-12,
                "λ for a footprint 1 texel wide and 4 high (t falling)");
        // Each side is 8 texels long at 45 degrees: (du, dv) = (8/sqrt 2, 8/sqrt 2) across and (-8/sqrt 2, 8/sqrt 2) up.
        double d = 8 / Math.sqrt(2);
        assertEquals(3, Sampler.lambdaBase(128, 32, d / 128, d / 32, -d / 128, d / 32), 1e-12,
                "λ for a rotated footprint, sides of 8 texels, on a 128x32 texture");
        // One pixel step right moves (3, 4) texels, 5 long; one step up moves (0, 1).
        assertEquals(Math.log(5) / Math.log(2), Sampler.lambdaBase(64, 64, 3.0 / 64, 4.0 / 64, 0, 1.0 / 64), 1e-12,
                "λ for a slanted footprint whose side across the pixel is (du, dv) = (3, 4) texels and whose side up is (0, 1)");
    }
}
