package viscomp.sampling;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("sampling")
class SamplerTest {
    /** A width x height image whose pixel (x, y) (y = 0 the top row) has red x/255 and green y/255. */
    static Image ramp(int width, int height) {
        Image image = new Image(width, height);
        for (int y = 0; y < height; y++) for (int x = 0; x < width; x++) image.setRgba(x, y, x / 255f, y / 255f, 0.5f, 1);
        return image;
    }

    /** A pyramid whose level i is filled with i / 8, so that a lookup tells which levels it read. */
    static MipPyramid levelIndexPyramid(int size) {
        List<Image> levels = new ArrayList<>();
        for (int i = 0; i < MipPyramid.levelCount(size, size); i++) {
            int s = MipPyramid.levelSize(size, i);
            levels.add(new Image(s, s).fill(i / 8f, i / 8f, i / 8f, 1));
        }
        return MipPyramid.of(levels);
    }

    static float[] sample(Sampler sampler, double s, double t, double lambda) {
        float[] out = new float[4];
        sampler.sample(s, t, lambda, out);
        return out;
    }

    @Test
    void tZeroIsTheBottomRowOfTheFileAndSZeroItsLeftColumn() {
        Image image = ramp(4, 3);
        Sampler sampler = new Sampler(MipPyramid.single(image), WrapMode.REPEAT, WrapMode.REPEAT, MinFilter.NEAREST, MagFilter.NEAREST);
        float[] bottomLeft = sample(sampler, 0.5 / 4, 0.5 / 3, 0);
        assertEquals(0, bottomLeft[0] * 255, 1e-4, "s near 0 is column 0");
        assertEquals(2, bottomLeft[1] * 255, 1e-4, "t near 0 is the file's last row (y = 2)");
        float[] topRight = sample(sampler, 3.5 / 4, 2.5 / 3, 0);
        assertEquals(3, topRight[0] * 255, 1e-4, "s near 1 is the last column");
        assertEquals(0, topRight[1] * 255, 1e-4, "t near 1 is the file's first row (y = 0)");
    }

    @Test
    void nearestAndLinearAtATexelCentreReturnThatTexelInEveryWrapMode() {
        Image image = ramp(5, 3);
        float[] expected = new float[4];
        for (WrapMode wrap : WrapMode.values()) {
            for (MagFilter mag : MagFilter.values()) {
                Sampler sampler = new Sampler(MipPyramid.single(image), wrap, wrap, MinFilter.NEAREST, mag);
                for (int j = 0; j < 3; j++) {
                    for (int i = 0; i < 5; i++) {
                        image.getRgba(i, 2 - j, expected);
                        assertArrayEquals(expected, sample(sampler, (i + 0.5) / 5, (j + 0.5) / 3, -1), 1e-6f,
                                wrap + " " + mag + " at the centre of texel (" + i + ", " + j + ")");
                    }
                }
            }
        }
    }

    @Test
    void clampToBorderBlendsHalfTheBorderColourAtTheTexturesEdge() {
        Image image = new Image(2, 2).fill(1, 1, 1, 1);
        Sampler sampler = new Sampler(MipPyramid.single(image), WrapMode.CLAMP_TO_BORDER, WrapMode.CLAMP_TO_EDGE,
                MinFilter.LINEAR, MagFilter.LINEAR).borderColour(0, 0, 1, 0);
        // At s = 0 the linear filter straddles border texel -1 and texel 0 equally.
        assertArrayEquals(new float[] {0.5f, 0.5f, 1, 0.5f}, sample(sampler, 0, 0.5, 0), 1e-6f);
        // Beyond half a texel outside, only the border is left.
        assertArrayEquals(new float[] {0, 0, 1, 0}, sample(sampler, -0.3, 0.5, 0), 1e-6f);
        // CLAMP_TO_EDGE (on t) never reads the border.
        assertArrayEquals(new float[] {1, 1, 1, 1}, sample(sampler, 0.5, -7, 0), 1e-6f);
    }

    @Test
    void theMagnificationFilterReadsWhileLambdaIsAtMostZeroAndTheMinificationFilterAfter() {
        Image image = new Image(2, 1);
        image.setRgba(0, 0, 0, 0, 0, 1);
        image.setRgba(1, 0, 1, 1, 1, 1);
        Sampler sampler = new Sampler(MipPyramid.single(image), WrapMode.CLAMP_TO_EDGE, WrapMode.CLAMP_TO_EDGE, MinFilter.NEAREST,
                MagFilter.LINEAR);
        assertEquals(0.25f, sample(sampler, 0.375, 0.5, 0)[0], 1e-6, "λ = 0 is magnified: LINEAR");
        assertEquals(0f, sample(sampler, 0.375, 0.5, 1e-9)[0], 1e-6, "λ just above 0 is minified: NEAREST");
    }

    @Test
    void mipmapLinearBlendsTheTwoLevelsAroundLambdaByItsFraction() {
        Sampler sampler = new Sampler(levelIndexPyramid(64), WrapMode.REPEAT, WrapMode.REPEAT, MinFilter.LINEAR_MIPMAP_LINEAR,
                MagFilter.LINEAR);
        for (double lambda : new double[] {0.25, 1, 2.7, 5.5, 6}) {
            assertEquals(lambda / 8, sample(sampler, 0.3, 0.8, lambda)[0], 1e-6, "trilinear at λ = " + lambda);
        }
        assertEquals(6 / 8f, sample(sampler, 0.3, 0.8, 9.3)[0], 1e-6, "beyond the last level (6) only that level");
        assertEquals(0, sample(sampler, 0.3, 0.8, -3)[0], 1e-6, "magnified: the base level");
    }

    @Test
    void nearestMipmapPicksLevelCeilLambdaPlusAHalfMinusOneSoHalvesRoundDown() {
        double[] lambdas = {0.3, 0.5, 0.51, 1.5, 2.5, 3.49, 4.6};
        int[] expected = {0, 0, 1, 1, 2, 3, 4};
        for (int k = 0; k < lambdas.length; k++) {
            assertEquals(expected[k], Sampler.nearestMipLevel(lambdas[k], 4), "level at λ = " + lambdas[k]);
        }
        assertEquals(4, Sampler.nearestMipLevel(4.51, 4), "beyond q + 1/2: the last level");
        Sampler sampler = new Sampler(levelIndexPyramid(16), WrapMode.REPEAT, WrapMode.REPEAT, MinFilter.NEAREST_MIPMAP_NEAREST,
                MagFilter.NEAREST);
        assertEquals(1 / 8f, sample(sampler, 0.1, 0.1, 1.5)[0], 1e-6, "λ = 1.5 reads level 1");
    }

    @Test
    void aNanOrInfiniteCoordinateReadsTheBorderColourInEveryWrapMode() {
        for (WrapMode wrap : WrapMode.values()) {
            Sampler sampler = new Sampler(MipPyramid.build(ramp(8, 8)), wrap, wrap, MinFilter.LINEAR_MIPMAP_LINEAR, MagFilter.LINEAR)
                    .borderColour(0.1f, 0.2f, 0.3f, 0.4f);
            float[] border = {0.1f, 0.2f, 0.3f, 0.4f};
            for (double bad : new double[] {Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY}) {
                assertArrayEquals(border, sample(sampler, bad, 0.5, 0), wrap + ": s = " + bad);
                assertArrayEquals(border, sample(sampler, 0.5, bad, 2), wrap + ": t = " + bad);
                float[] out = new float[4];
                sampler.sampleGrad(0.5, bad, 0.1, 0, 0, 0.1, out);
                assertArrayEquals(border, out, wrap + ": sampleGrad with t = " + bad);
            }
        }
    }

    @Test
    void nanDerivativesReadTheBaseLevelAndInfiniteOnesTheLast() {
        Sampler sampler = new Sampler(levelIndexPyramid(32), WrapMode.REPEAT, WrapMode.REPEAT, MinFilter.LINEAR_MIPMAP_LINEAR,
                MagFilter.LINEAR);
        float[] out = new float[4];
        sampler.sampleGrad(0.2, 0.2, Double.NaN, 0, 0, 0.01, out);
        assertEquals(0, out[0], 1e-6, "NaN λ counts as 0: the base level");
        sampler.sampleGrad(0.2, 0.2, Double.POSITIVE_INFINITY, 0, 0, 0.01, out);
        assertEquals(5 / 8f, out[0], 1e-6, "infinite λ: the last level (5)");
        assertEquals(0, sample(sampler, 0.2, 0.2, Double.NaN)[0], 1e-6, "NaN λ for textureLod too");
        assertEquals(Double.NEGATIVE_INFINITY, sampler.lambdaBase(0, 0, 0, 0), "no footprint at all: λ = -infinity, magnified");
    }

    @Test
    void aLodBiasBeyondTheRangeIsClampedToSixteenEitherWay() {
        Sampler plain = new Sampler(levelIndexPyramid(64), WrapMode.REPEAT, WrapMode.REPEAT, MinFilter.LINEAR_MIPMAP_LINEAR,
                MagFilter.LINEAR);
        assertEquals(4, plain.lodBias(-1e9).levelOfDetail(20), 0, "20 - 16");
        assertEquals(16.5, plain.lodBias(Double.POSITIVE_INFINITY).levelOfDetail(0.5), 0, "0.5 + 16");
        assertEquals(4 / 8f, sample(plain.lodBias(-1e9), 0.5, 0.5, 20)[0], 1e-6, "the lookup uses the clamped bias");
        assertEquals(1.5, plain.lodRange(1.5, 2).levelOfDetail(-40), 0, "min LOD");
        assertThrows(IllegalArgumentException.class, () -> plain.lodRange(3, 2), "min LOD above max LOD");
        assertThrows(IllegalArgumentException.class, () -> plain.lodBias(Double.NaN), "a NaN bias");
    }

    @Test
    void coordinatesFarOutsideZeroToOneStillReadATexelOfTheTexture() {
        Image image = ramp(7, 5);
        for (WrapMode wrap : new WrapMode[] {WrapMode.REPEAT, WrapMode.MIRRORED_REPEAT, WrapMode.CLAMP_TO_EDGE}) {
            for (MinFilter min : MinFilter.values()) {
                Sampler sampler = new Sampler(MipPyramid.build(image), wrap, wrap, min, MagFilter.LINEAR);
                for (double far : new double[] {1e30, -1e30, 9.3e18, -4.1e15, 123456.789}) {
                    float[] out = sample(sampler, far, -far, 1.3);
                    assertTrue(out[0] >= 0 && out[0] <= 6 / 255f + 1e-6 && Math.abs(out[3] - 1) < 1e-5,
                            wrap + " " + min + " at s = " + far + ": " + out[0] * 255);
                }
            }
        }
    }

    @Test
    void anImageOfNoPixelsIsRefusedWithAMessage() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new Image(0, 5));
        assertTrue(e.getMessage().contains("0x5"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> MipPyramid.of(List.of()));
    }

    @Test
    void anisotropicProbesAlongTheLongSideKeepDetailAcrossItThatIsotropicMippingBlurs() {
        // Horizontal stripes one texel high; the footprint is 8 texels wide and 1 high, along the stripes.
        Image stripes = new Image(64, 64);
        for (int y = 0; y < 64; y++) for (int x = 0; x < 64; x++) stripes.setRgba(x, y, y % 2, y % 2, y % 2, 1);
        Sampler isotropic = new Sampler(MipPyramid.build(stripes), WrapMode.REPEAT, WrapMode.REPEAT, MinFilter.LINEAR_MIPMAP_LINEAR,
                MagFilter.LINEAR);
        Sampler anisotropic = isotropic.maxAnisotropy(8);
        double s = 0.3, t = (10 + 0.5) / 64; // the centre of a texel row
        float[] iso = new float[4], aniso = new float[4], sharp = new float[4];
        isotropic.sampleGrad(s, t, 8.0 / 64, 0, 0, 1.0 / 64, iso);
        anisotropic.sampleGrad(s, t, 8.0 / 64, 0, 0, 1.0 / 64, aniso);
        isotropic.sample(s, t, 0, sharp);
        assertEquals(0.5, iso[0], 0.01, "isotropic λ = log2 8 = 3 averages the stripes away");
        assertEquals(sharp[0], aniso[0], 1e-6, "8 probes at λ = log2(8 / 8) = 0 along the stripe see the stripe");
        assertEquals(3, isotropic.lambdaBase(8.0 / 64, 0, 0, 1.0 / 64), 1e-12);
    }
}
