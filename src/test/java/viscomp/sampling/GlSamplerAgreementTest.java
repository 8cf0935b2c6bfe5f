package viscomp.sampling;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

import com.jogamp.opengl.GL3;

import viscomp.gl.GlExtension;
import viscomp.gl.GlThread;
import viscomp.testing.Diagnostics;

/**
 * The CPU sampler against Mesa's llvmpipe, for every wrap mode and every filter, with λ pinned by
 * textureLod: the lookups must agree within 2/255 per channel at every probe.
 *
 * <p>Where the two may differ, and why (each bounded below):
 * <ul>
 *   <li>RGBA8 with REPEAT or CLAMP_TO_EDGE on both axes goes through llvmpipe's 8-bit fixed-point path
 *       (its "AoS" sampler), whose bilinear and level weights are rounded: up to 1.7/255. The other wrap
 *       modes are filtered in float and agree to 0.2/255.</li>
 *   <li>NEAREST exactly on a texel edge (u an integer): the spec takes floor(u). llvmpipe takes the other
 *       texel in mirrored copies (it mirrors the float coordinate, then truncates), and where one SIMD
 *       vector holds both magnified and minified pixels with different filters (it runs NEAREST there as
 *       LINEAR with weights forced to 0 or 1, and a weight of exactly 1/2 goes down). Such a probe must
 *       match the CPU's texel on one side of the edge.</li>
 * </ul>
 */
@ExtendWith(GlExtension.class)
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@Tag("sampling")
class GlSamplerAgreementTest {
    private static final float[] LODS = {-2f, -0.25f, 0f, 0.001f, 0.2f, 0.49f, 0.51f, 0.75f, 1f, 1.25f, 1.49f, 1.51f,
            2f, 2.3f, 2.75f, 3f, 3.2f, 4.9f, 7f, 20f};

    private final List<String> summary = new ArrayList<>();
    private int program;

    @BeforeAll
    void compile(GlThread gl) {
        program = gl.call(GlProbe::program);
    }

    @AfterAll
    void printSummary(GlThread gl) {
        gl.call(g -> { g.glDeleteProgram(program); return null; });
        Diagnostics.out().println("GL versus CPU, textureLod (max difference over all probes, in 1/255):");
        summary.forEach(System.out::println);
    }

    static Stream<Arguments> modes() {
        List<Arguments> list = new ArrayList<>();
        for (WrapMode wrap : WrapMode.values()) {
            for (MinFilter min : MinFilter.values()) {
                for (MagFilter mag : MagFilter.values()) list.add(Arguments.of(wrap, wrap, min, mag));
            }
        }
        // Mixed axes: each axis must use its own mode.
        list.add(Arguments.of(WrapMode.REPEAT, WrapMode.CLAMP_TO_BORDER, MinFilter.LINEAR_MIPMAP_LINEAR, MagFilter.LINEAR));
        list.add(Arguments.of(WrapMode.CLAMP_TO_BORDER, WrapMode.MIRRORED_REPEAT, MinFilter.NEAREST_MIPMAP_LINEAR, MagFilter.NEAREST));
        list.add(Arguments.of(WrapMode.MIRRORED_REPEAT, WrapMode.CLAMP_TO_EDGE, MinFilter.LINEAR_MIPMAP_NEAREST, MagFilter.LINEAR));
        list.add(Arguments.of(WrapMode.CLAMP_TO_EDGE, WrapMode.REPEAT, MinFilter.LINEAR, MagFilter.NEAREST));
        return list.stream();
    }

    @ParameterizedTest(name = "{0} x {1}, min {2}, mag {3}")
    @MethodSource("modes")
    void textureLodAgreesWithLlvmpipeWithinTwoLevels(WrapMode wrapS, WrapMode wrapT, MinFilter min, MagFilter mag, GlThread gl) {
        double worst = 0;
        int ties = 0, otherWay = 0;
        StringBuilder detail = new StringBuilder();
        for (int[] size : new int[][] {{8, 4}, {6, 5}}) {
            MipPyramid pyramid = GlAgreement.randomLevels(size[0], size[1], 31L * size[0] + size[1], ColorSpace.LINEAR);
            Sampler sampler = new Sampler(pyramid, wrapS, wrapT, min, mag).borderColour(0.2f, 0.4f, 0.6f, 0.8f);
            ProbeSet set = new ProbeSet();
            set.addWithLods(GlAgreement.hardCoordinates(size[0], size[1], size[0] * 7L), LODS);
            float[][] inputs = set.gridInputs();
            float[] result = gl.call((GL3 g) -> {
                int texture = GlProbe.texture(g, pyramid, GlProbe.Format.RGBA8, sampler);
                float[] r = GlProbe.run(g, program, texture, GlProbe.Lookup.TEXTURE_LOD, inputs[0], inputs[1], ProbeSet.GRID_WIDTH,
                        set.gridHeight());
                g.glDeleteTextures(1, new int[] {texture}, 0);
                return r;
            });
            GlAgreement.Difference d = GlAgreement.compare(set, result, (p, s, t, out) -> sampler.sample(s, t, set.lod(p), out), 2,
                    p -> GlAgreement.onTexelEdge(pyramid, set.s(p), set.t(p)), 1.0 / 4096 / size[0], 1.0 / 4096 / size[1]);
            worst = Math.max(worst, d.max255());
            otherWay += d.tiesOtherWay();
            ties += d.ties();
            detail.append(String.format(Locale.ROOT,
                    "%n  %dx%d texture, %d probes: max %.3f/255, %d over 2/255, %d of %d edge ties the other way; worst %s",
                    size[0], size[1], d.count(), d.max255(), d.over(), d.tiesOtherWay(), d.ties(), d.where(set)));
        }
        summary.add(String.format(Locale.ROOT, "  %-16s x %-16s min %-22s mag %-7s max %.3f  (edge ties taken the other way: %d of %d)",
                wrapS.id(), wrapT.id(), min.id(), mag.id(), worst, otherWay, ties));
        final double w = worst;
        assertTrue(w <= 2, () -> "GL and the CPU sampler differ by more than 2/255:" + detail);
    }

    @ParameterizedTest(name = "{0}, min {1}, mag {2}")
    @MethodSource("mixedFilters")
    void whereOneSimdVectorMixesMagnifiedAndMinifiedPixelsOnlyEdgeTiesDiffer(WrapMode wrap, MinFilter min, MagFilter mag, GlThread gl) {
        // λ changes every 2x2 quad, so llvmpipe's vectors of two quads often hold both kinds of pixel.
        MipPyramid pyramid = GlAgreement.randomLevels(8, 4, 12, ColorSpace.LINEAR);
        Sampler sampler = new Sampler(pyramid, wrap, wrap, min, mag);
        ProbeSet set = new ProbeSet(2);
        set.addWithLods(GlAgreement.hardCoordinates(8, 4, 5), new float[] {-0.5f, 0.75f, 0f, 1.4f, 0.25f, -2f, 2.25f});
        float[][] inputs = set.gridInputs();
        float[] result = gl.call((GL3 g) -> {
            int texture = GlProbe.texture(g, pyramid, GlProbe.Format.RGBA8, sampler);
            float[] r = GlProbe.run(g, program, texture, GlProbe.Lookup.TEXTURE_LOD, inputs[0], inputs[1], ProbeSet.GRID_WIDTH,
                    set.gridHeight());
            g.glDeleteTextures(1, new int[] {texture}, 0);
            return r;
        });
        GlAgreement.Difference d = GlAgreement.compare(set, result, (p, s, t, out) -> sampler.sample(s, t, set.lod(p), out), 2,
                p -> GlAgreement.onTexelEdge(pyramid, set.s(p), set.t(p)), 1.0 / 4096 / 8, 1.0 / 4096 / 4);
        summary.add(String.format(Locale.ROOT,
                "  quads of mixed λ, %-16s min %-22s mag %-7s max %.3f  (edge ties taken the other way: %d of %d)",
                wrap.id(), min.id(), mag.id(), d.max255(), d.tiesOtherWay(), d.ties()));
        assertTrue(d.max255() <= 2, () -> "GL and the CPU sampler differ by more than 2/255 away from texel edges: worst " + d.where(set));
    }

    static Stream<Arguments> mixedFilters() {
        return Stream.of(
                Arguments.of(WrapMode.REPEAT, MinFilter.LINEAR, MagFilter.NEAREST),
                Arguments.of(WrapMode.CLAMP_TO_EDGE, MinFilter.NEAREST_MIPMAP_LINEAR, MagFilter.LINEAR),
                Arguments.of(WrapMode.CLAMP_TO_BORDER, MinFilter.LINEAR_MIPMAP_NEAREST, MagFilter.NEAREST));
    }
}
