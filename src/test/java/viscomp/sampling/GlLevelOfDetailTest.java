package viscomp.sampling;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.extension.ExtendWith;

import com.jogamp.opengl.GL3;

import viscomp.gl.GlExtension;
import viscomp.gl.GlThread;
import viscomp.testing.Diagnostics;

/**
 * The level of detail: where the specification leaves the implementation room. λ from derivatives is
 * compared through a texture whose levels hold their own index, so GL's λ can be read off the result;
 * llvmpipe's differs from the exact log2 ρ by its piecewise-linear log2, and with that modelled the
 * colours agree within 2/255 again.
 */
@ExtendWith(GlExtension.class)
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@Tag("sampling")
class GlLevelOfDetailTest {
    /**
     * llvmpipe's largest shortfall of λ: it takes log2 of ρ² piecewise linearly (exponent + mantissa - 1),
     * which is low by at most max over m in [1, 2) of log2 m - (m - 1) = 0.0861 at m = 1/ln 2, and λ is half of it.
     */
    static final double PIECEWISE_LOG2_SHORTFALL = 0.5 * (Math.log(1 / Math.log(2)) / Math.log(2) - (1 / Math.log(2) - 1));

    private int program;
    private final List<String> summary = new ArrayList<>();

    @BeforeAll
    void compile(GlThread gl) {
        program = gl.call(GlProbe::program);
    }

    @AfterAll
    void printSummary(GlThread gl) {
        gl.call(g -> { g.glDeleteProgram(program); return null; });
        Diagnostics.out().println("GL versus CPU, level of detail:");
        summary.forEach(System.out::println);
    }

    /**
     * λ the way llvmpipe computes it (Mesa gallivm lp_build_lod_selector with its default flags): ρ² in
     * float32 from the derivatives in texels, then λ = 0.5 (e + m - 1) for ρ² = m 2^e, m in [1, 2).
     */
    static double llvmpipeLambda(int width, int height, float dsdx, float dtdx, float dsdy, float dtdy) {
        float ux = width * dsdx, vx = height * dtdx, uy = width * dsdy, vy = height * dtdy;
        float rho2 = Math.max(ux * ux + vx * vx, uy * uy + vy * vy);
        int e = Math.getExponent(rho2);
        double m = rho2 / Math.scalb(1.0, e);
        return 0.5 * (e + m - 1);
    }

    /** Random footprints: λ from 0.1 to 7.8, rotated, anisotropic up to 8:1, sides not always at right angles. */
    static ProbeSet footprints(int width, int height, long seed, int blocks) {
        Random random = new Random(seed);
        ProbeSet set = new ProbeSet();
        for (int b = 0; b < blocks; b++) {
            double lambda = 0.1 + 7.7 * random.nextDouble();
            double major = Math.pow(2, lambda), minor = major / (1 + 7 * random.nextDouble());
            double angle = 2 * Math.PI * random.nextDouble(), skew = (random.nextDouble() - 0.5) * 0.6;
            boolean xMajor = random.nextBoolean();
            double lx = xMajor ? major : minor, ly = xMajor ? minor : major;
            float dsdx = (float) (lx * Math.cos(angle) / width), dtdx = (float) (lx * Math.sin(angle) / height);
            float dsdy = (float) (-ly * Math.sin(angle + skew) / width), dtdy = (float) (ly * Math.cos(angle + skew) / height);
            float[] coords = new float[2 * set.perBlock()];
            for (int i = 0; i < coords.length; i++) coords[i] = random.nextFloat() * 3 - 1;
            set.addBlock(coords, 0, dsdx, dtdx, dsdy, dtdy);
        }
        return set;
    }

    @Test
    void llvmpipesLambdaFromDerivativesIsTheSpecsUpToItsPiecewiseLinearLog2(GlThread gl) {
        // Level i of a 256x256 float texture holds i / 8 everywhere: trilinear filtering then returns λ / 8.
        int size = 256;
        List<Image> levels = new ArrayList<>();
        for (int i = 0; i < MipPyramid.levelCount(size, size); i++) {
            int s = MipPyramid.levelSize(size, i);
            levels.add(new Image(s, s).fill(i / 8f, i / 8f, i / 8f, 1));
        }
        MipPyramid pyramid = MipPyramid.of(levels);
        Sampler sampler = new Sampler(pyramid, WrapMode.REPEAT, WrapMode.REPEAT, MinFilter.LINEAR_MIPMAP_LINEAR, MagFilter.LINEAR);
        ProbeSet set = footprints(size, size, 7, 600);
        float[] result = run(gl, pyramid, GlProbe.Format.RGBA32F, sampler, set, GlProbe.Lookup.TEXTURE_GRAD);

        double worstSpec = 0, worstModel = 0, meanSpec = 0;
        int worstSpecProbe = 0;
        for (int p = 0; p < set.size(); p++) {
            double glLambda = 8 * result[set.pixelOf(p) * 4];
            double spec = sampler.lambdaBase(set.dsdx(p), set.dtdx(p), set.dsdy(p), set.dtdy(p));
            double model = llvmpipeLambda(size, size, set.dsdx(p), set.dtdx(p), set.dsdy(p), set.dtdy(p));
            double dSpec = glLambda - spec;
            meanSpec += dSpec / set.size();
            if (Math.abs(dSpec) > Math.abs(worstSpec)) {
                worstSpec = dSpec;
                worstSpecProbe = p;
            }
            worstModel = Math.max(worstModel, Math.abs(glLambda - model));
            assertTrue(dSpec <= 1e-4 && dSpec >= -PIECEWISE_LOG2_SHORTFALL - 1e-4,
                    "GL's λ may only fall short of log2 ρ, by at most " + PIECEWISE_LOG2_SHORTFALL + "; probe " + p + " expected "
                            + spec + " but GL took " + glLambda);
        }
        summary.add(String.format(Locale.ROOT, "  λ from derivatives, %d probes: GL - spec from %.4f (probe %d) to 0, mean %.4f;"
                + " bound %.4f; GL - llvmpipe model at most %.5f",
                set.size(), worstSpec, worstSpecProbe, meanSpec, -PIECEWISE_LOG2_SHORTFALL, worstModel));
        assertTrue(worstModel <= 1e-3, "llvmpipe's λ should be the piecewise-linear model within 1e-3, was " + worstModel + " off");
    }

    @Test
    void textureGradColoursAgreeWithinTwoLevelsOnceLambdaIsLlvmpipes(GlThread gl) {
        int w = 32, h = 16;
        MipPyramid pyramid = GlAgreement.randomLevels(w, h, 99, ColorSpace.LINEAR);
        for (MinFilter min : new MinFilter[] {MinFilter.LINEAR_MIPMAP_LINEAR, MinFilter.NEAREST_MIPMAP_LINEAR,
                MinFilter.LINEAR_MIPMAP_NEAREST, MinFilter.NEAREST_MIPMAP_NEAREST}) {
            Sampler sampler = new Sampler(pyramid, WrapMode.REPEAT, WrapMode.MIRRORED_REPEAT, min, MagFilter.LINEAR);
            ProbeSet set = footprints(w, h, 11, 300);
            float[] result = run(gl, pyramid, GlProbe.Format.RGBA8, sampler, set, GlProbe.Lookup.TEXTURE_GRAD);
            GlAgreement.Difference exact = GlAgreement.compare(set, result,
                    (p, s, t, out) -> sampler.sampleGrad(s, t, set.dsdx(p), set.dtdx(p), set.dsdy(p), set.dtdy(p), out), 2,
                    p -> GlAgreement.onTexelEdge(pyramid, set.s(p), set.t(p)), 1.0 / 4096 / w, 1.0 / 4096 / h);
            GlAgreement.Difference modelled = GlAgreement.compare(set, result,
                    (p, s, t, out) -> sampler.sample(s, t, llvmpipeLambda(w, h, set.dsdx(p), set.dtdx(p), set.dsdy(p), set.dtdy(p)), out),
                    2,
                    p -> GlAgreement.onTexelEdge(pyramid, set.s(p), set.t(p)), 1.0 / 4096 / w, 1.0 / 4096 / h);
            summary.add(String.format(Locale.ROOT, "  textureGrad %-22s exact λ: max %.2f/255, %d of %d probes over 2/255;"
                    + " llvmpipe's λ: max %.3f/255, %d over", min.id(), exact.max255(), exact.over(), exact.count(), modelled.max255(),
                    modelled.over()));
            assertTrue(modelled.max255() <= 2,
                    () -> min.id() + " with llvmpipe's λ should agree within 2/255: worst " + modelled.where(set));
            if (min.blendsLevels()) {
                // A λ off by at most 0.043 moves the blend weight by as much: at most 0.043 of the largest
                // level-to-level difference (255 for random levels), plus the 2/255 above.
                double bound = PIECEWISE_LOG2_SHORTFALL * 255 + 2;
                assertTrue(exact.max255() <= bound,
                        () -> min.id() + " with the exact λ should stay within " + bound + "/255: worst " + exact.where(set));
            }
        }
    }

    @Test
    void atExactHalvesNearestMipmapRoundsAsTheSpecSaysOrOneLevelUp(GlThread gl) {
        // Spec: *_MIPMAP_NEAREST reads level ceil(λ + 1/2) - 1, so λ = 1.5 reads level 1 (halves round down).
        int size = 64;
        List<Image> levels = new ArrayList<>();
        for (int i = 0; i < MipPyramid.levelCount(size, size); i++) {
            int s = MipPyramid.levelSize(size, i);
            levels.add(new Image(s, s).fill(i / 8f, 0, 0, 1));
        }
        MipPyramid pyramid = MipPyramid.of(levels);
        Sampler sampler = new Sampler(pyramid, WrapMode.REPEAT, WrapMode.REPEAT, MinFilter.NEAREST_MIPMAP_NEAREST, MagFilter.NEAREST);
        float[] lods = {0.5f, 1.5f, 2.5f, 3.5f, 4.5f, 5.5f};
        ProbeSet set = new ProbeSet();
        for (float lod : lods) set.addBlock(new float[] {0.3f, 0.6f}, lod, 0, 0, 0, 0);
        float[] result = run(gl, pyramid, GlProbe.Format.RGBA32F, sampler, set, GlProbe.Lookup.TEXTURE_LOD);
        StringBuilder seen = new StringBuilder();
        for (int k = 0; k < lods.length; k++) {
            int p = k * set.perBlock();
            int glLevel = Math.round(8 * result[set.pixelOf(p) * 4]);
            int specLevel = Sampler.nearestMipLevel(lods[k], pyramid.levels() - 1);
            assertEquals((int) (lods[k] - 0.5f), specLevel, "the spec's level at λ = " + lods[k]);
            seen.append(String.format(Locale.ROOT, " λ %.1f: spec %d, GL %d;", lods[k], specLevel, glLevel));
            assertTrue(glLevel == specLevel || glLevel == specLevel + 1, "at λ = " + lods[k] + " GL read level " + glLevel);
        }
        summary.add("  NEAREST_MIPMAP_NEAREST at exact halves:" + seen);
    }

    private float[] run(GlThread gl, MipPyramid pyramid, GlProbe.Format format, Sampler sampler, ProbeSet set, GlProbe.Lookup lookup) {
        float[][] inputs = set.gridInputs();
        return gl.call((GL3 g) -> {
            int texture = GlProbe.texture(g, pyramid, format, sampler);
            float[] r = GlProbe.run(g, program, texture, lookup, inputs[0], inputs[1], ProbeSet.GRID_WIDTH, set.gridHeight());
            g.glDeleteTextures(1, new int[] {texture}, 0);
            return r;
        });
    }
}
