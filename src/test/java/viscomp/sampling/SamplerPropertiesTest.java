package viscomp.sampling;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.Tag;

/**
 * Whatever the coordinates, derivatives and bias (huge, tiny, negative, NaN, infinite), a lookup returns a
 * blend of the texture's texels and the border colour: every channel lies between the smallest and the
 * largest value those hold, and no index ever leaves the texture.
 *
 * <p>Instructor-only ({@code hidden}): in the student skeleton these properties would run into the stubbed
 * sampler steps, and jqwik, unlike the Jupiter tests, cannot report that as "not done yet".
 */
@Tag("hidden")
@Tag("sampling")
class SamplerPropertiesTest {
    private static final Image TEXTURE = MipPyramidTest.random(13, 6, 9);
    private static final MipPyramid PYRAMID = MipPyramid.build(TEXTURE, PyramidFilter.LANCZOS3, WrapMode.REPEAT);
    private static final float[] BORDER = {0.9f, 0.05f, 0.5f, 0.25f};

    @Provide
    Arbitrary<Double> anyCoordinate() {
        return Arbitraries.oneOf(
                Arbitraries.doubles().between(-3, 4),
                Arbitraries.doubles().between(-1e12, 1e12),
                Arbitraries.of(Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, -0.0, 0.0, 1.0, -1.0,
                        Double.MAX_VALUE, -Double.MAX_VALUE, Double.MIN_VALUE, 9.3e18, -9.3e18, 1e300));
    }

    @Property(tries = 3000)
    void aTextureLodLookupIsAlwaysABlendOfTexelsAndBorder(@ForAll("anyCoordinate") double s, @ForAll("anyCoordinate") double t,
            @ForAll("anyCoordinate") double lambda, @ForAll("anyCoordinate") double bias,
            @ForAll WrapMode wrapS, @ForAll WrapMode wrapT,
            @ForAll MinFilter min, @ForAll MagFilter mag) {
        Sampler sampler = sampler(wrapS, wrapT, min, mag, bias);
        float[] out = new float[4];
        sampler.sample(s, t, lambda, out);
        check(out, "sample(" + s + ", " + t + ", " + lambda + ") with bias " + bias + ", " + sampler);
    }

    @Property(tries = 3000)
    void aTextureGradLookupIsAlwaysABlendOfTexelsAndBorder(@ForAll("anyCoordinate") double s, @ForAll("anyCoordinate") double t,
            @ForAll("anyCoordinate") double dsdx, @ForAll("anyCoordinate") double dtdy,
            @ForAll WrapMode wrap, @ForAll MinFilter min,
            @ForAll("anisotropy") int anisotropy) {
        Sampler sampler = sampler(wrap, wrap, min, MagFilter.LINEAR, 0).maxAnisotropy(anisotropy);
        float[] out = new float[4];
        sampler.sampleGrad(s, t, dsdx, dsdx * 0.3, dtdy * -0.2, dtdy, out);
        check(out, "sampleGrad at (" + s + ", " + t + ") with derivatives " + dsdx + ", " + dtdy + ", " + sampler);
    }

    @Provide
    Arbitrary<Integer> anisotropy() {
        return Arbitraries.of(1, 2, 16);
    }

    private static Sampler sampler(WrapMode wrapS, WrapMode wrapT, MinFilter min, MagFilter mag, double bias) {
        Sampler s = new Sampler(PYRAMID, wrapS, wrapT, min, mag).borderColour(BORDER[0], BORDER[1], BORDER[2], BORDER[3]);
        return Double.isNaN(bias) ? s : s.lodBias(bias);
    }

    private static void check(float[] out, String where) {
        for (int c = 0; c < 4; c++) {
            float lo = BORDER[c], hi = BORDER[c];
            for (int l = 0; l < PYRAMID.levels(); l++) {
                Image level = PYRAMID.level(l);
                for (int y = 0; y < level.height(); y++) for (int x = 0; x < level.width(); x++) {
                    lo = Math.min(lo, level.get(x, y, c));
                    hi = Math.max(hi, level.get(x, y, c));
                }
            }
            if (!(out[c] >= lo - 1e-5f && out[c] <= hi + 1e-5f)) {
                throw new AssertionError(
                        where + ": channel " + c + " is " + out[c] + ", outside the texels' and border's range " + lo + " .. " + hi);
            }
        }
    }
}
