package viscomp.sampling;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.ByteBuffer;
import java.nio.file.Path;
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
import org.junit.jupiter.api.io.TempDir;

import com.jogamp.common.nio.Buffers;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES3;
import com.jogamp.opengl.GL3;
import com.jogamp.opengl.util.texture.Texture;
import com.jogamp.opengl.util.texture.TextureIO;

import viscomp.gl.GlExtension;
import viscomp.gl.GlThread;
import viscomp.testing.Images;
import viscomp.testing.Diagnostics;

/**
 * The rest of the texture state against the real GL: sRGB decoding, the LOD bias and range, how
 * glGenerateMipmap builds levels, and the orientation contract with TextureIO's upload.
 */
@ExtendWith(GlExtension.class)
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@Tag("sampling")
class GlTextureStateTest {
    @TempDir
    Path dir;

    private int program;
    private final List<String> summary = new ArrayList<>();

    @BeforeAll
    void compile(GlThread gl) {
        program = gl.call(GlProbe::program);
    }

    @AfterAll
    void printSummary(GlThread gl) {
        gl.call(g -> { g.glDeleteProgram(program); return null; });
        Diagnostics.out().println("GL versus CPU, texture state:");
        summary.forEach(System.out::println);
    }

    @Test
    void anSrgbTextureIsDecodedBeforeFilteringAsColorSpaceSrgbDecodesIt(GlThread gl) {
        // GL_SRGB8_ALPHA8 decodes each texel to linear, then filters; the CPU image holds the decoded values.
        MipPyramid pyramid = GlAgreement.randomLevels(16, 8, 5, ColorSpace.SRGB);
        double worstEncoded = 0, worstLinear = 0;
        for (MinFilter min : new MinFilter[] {MinFilter.NEAREST, MinFilter.LINEAR_MIPMAP_LINEAR}) {
            Sampler sampler = new Sampler(pyramid, WrapMode.REPEAT, WrapMode.CLAMP_TO_EDGE, min, MagFilter.LINEAR);
            ProbeSet set = new ProbeSet();
            set.addWithLods(GlAgreement.hardCoordinates(16, 8, 3), new float[] {-1, 0.3f, 1.7f, 2.5f, 3.9f});
            float[] result = run(gl, pyramid, GlProbe.Format.SRGB8_ALPHA8, sampler, set, GlProbe.Lookup.TEXTURE_LOD);
            float[] cpu = new float[4];
            for (int p = 0; p < set.size(); p++) {
                sampler.sample(set.s(p), set.t(p), set.lod(p), cpu);
                int i = set.pixelOf(p) * 4;
                for (int c = 0; c < 3; c++) {
                    worstLinear = Math.max(worstLinear, 255 * Math.abs(result[i + c] - cpu[c]));
                    worstEncoded = Math.max(worstEncoded, Math.abs(255 * ColorSpace.linearToSrgb(clamp01(result[i + c]))
                            - 255 * ColorSpace.linearToSrgb(clamp01(cpu[c]))));
                }
                worstLinear = Math.max(worstLinear, 255 * Math.abs(result[i + 3] - cpu[3]));
            }
        }
        summary.add(String.format(Locale.ROOT, "  SRGB8_ALPHA8: max %.3f/255 in linear values, %.3f/255 once encoded to sRGB", worstLinear,
                worstEncoded));
        assertTrue(worstEncoded <= 2, "sRGB lookups should agree within 2/255 once encoded, were " + worstEncoded + "/255 apart");
    }

    @Test
    void theLodBiasIsClampedToTheMaximumGlReportsAndTheLodRangeClampsLambda(GlThread gl) {
        float[] maxBias = new float[1];
        gl.call(g -> { g.glGetFloatv(GL2ES3.GL_MAX_TEXTURE_LOD_BIAS, maxBias, 0); return null; });
        assertEquals(Sampler.MAX_LOD_BIAS, maxBias[0], 0, "GL_MAX_TEXTURE_LOD_BIAS");

        // Level i holds i / 8, so trilinear filtering returns λ / 8 and λ can be read off.
        int size = 64;
        List<Image> levels = new ArrayList<>();
        for (int i = 0; i < MipPyramid.levelCount(size, size); i++) {
            int s = MipPyramid.levelSize(size, i);
            levels.add(new Image(s, s).fill(i / 8f, 0, 0, 1));
        }
        MipPyramid pyramid = MipPyramid.of(levels);
        Sampler plain = new Sampler(pyramid, WrapMode.REPEAT, WrapMode.REPEAT, MinFilter.LINEAR_MIPMAP_LINEAR, MagFilter.LINEAR);
        Sampler[] samplers = {
                plain.lodBias(-100), // clamped to -16: λ 20 becomes 4
                plain.lodBias(1.25), // λ 1 becomes 2.25
                plain.lodRange(1.25, 2.5), // λ 0.5 becomes 1.25, λ 4 becomes 2.5
                plain.lodBias(100).lodRange(-1000, 3.75),
        };
        float[] lods = {20f, 1f, 0.5f, 4f, 0.2f};
        for (Sampler sampler : samplers) {
            ProbeSet set = new ProbeSet();
            for (float lod : lods) set.addBlock(new float[] {0.4f, 0.7f}, lod, 0, 0, 0, 0);
            float[] result = run(gl, pyramid, GlProbe.Format.RGBA32F, sampler, set, GlProbe.Lookup.TEXTURE_LOD);
            float[] cpu = new float[4];
            for (int k = 0; k < lods.length; k++) {
                int p = k * set.perBlock();
                sampler.sample(set.s(p), set.t(p), lods[k], cpu);
                double glLambda = 8 * result[set.pixelOf(p) * 4], cpuLambda = 8 * cpu[0];
                assertEquals(cpuLambda, glLambda, 1e-4, "λ after bias " + sampler.lodBias() + " and range " + sampler.minLod() + ".."
                        + sampler.maxLod() + " for textureLod " + lods[k]);
            }
        }
        summary.add("  LOD bias (clamped to ±" + maxBias[0] + ") and LOD range: λ as GL's within 1e-4");
    }

    @Test
    void theBoxPyramidIsWhatGlGenerateMipmapMakesForPowersOfTwo(GlThread gl) {
        for (int[] size : new int[][] {{64, 32}, {13, 7}}) {
            Image base = randomImage(size[0], size[1], 17).quantized(ColorSpace.LINEAR);
            MipPyramid cpu = MipPyramid.build(base);
            List<Image> glLevels = gl.call((GL3 g) -> generateAndReadBack(g, base));
            assertEquals(cpu.levels(), glLevels.size(), "levels of a " + size[0] + "x" + size[1] + " texture");
            // Level by level, each from GL's own (8-bit) level before it, so rounding does not pile up.
            int worst = 0, worstChain = 0;
            double worstBilinear = 0;
            for (int l = 0; l < cpu.levels(); l++) {
                Image seen = glLevels.get(l);
                Image expected = (l == 0 ? base : MipPyramid.build(glLevels.get(l - 1)).level(1)).quantized(ColorSpace.LINEAR);
                assertEquals(cpu.level(l).width() + "x" + cpu.level(l).height(), seen.width() + "x" + seen.height(), "size of level " + l);
                worst = Math.max(worst, Metrics.compare(expected, seen, ColorSpace.LINEAR, null, 1).maxAbsError());
                worstChain = Math.max(worstChain, Metrics.compare(cpu.level(l), seen, ColorSpace.LINEAR, null, 1).maxAbsError());
                if (l > 0) worstBilinear = Math.max(worstBilinear, bilinearDifference(glLevels.get(l - 1), seen));
            }
            boolean powerOfTwo = Integer.bitCount(size[0]) == 1 && Integer.bitCount(size[1]) == 1;
            summary.add(String.format(Locale.ROOT,
                    "  glGenerateMipmap, %dx%d: sizes as MipPyramid; each level within %d/255 of the box filter"
                            + " of GL's level before (%d/255 from the CPU's float pyramid), %.2f/255 of a bilinear lookup of it at each texel's centre",
                    size[0], size[1], worst, worstChain, worstBilinear));
            if (powerOfTwo) {
                assertTrue(worst <= 1, "a power-of-two box pyramid should match glGenerateMipmap within 1/255 (rounding), was " + worst);
            } else {
                // Not a power of two: Mesa does not average the texels a level's texel covers; it reads the level
                // before bilinearly at that texel's centre, skipping some texels. The spec leaves the filter open.
                assertTrue(worstBilinear <= 1,
                        "Mesa's non-power-of-two levels should be bilinear lookups, were " + worstBilinear + "/255 off");
            }
        }
    }

    /** How far {@code level} is from bilinear lookups of {@code before} at the centres of its texels, in 1/255. */
    private static double bilinearDifference(Image before, Image level) {
        Sampler bilinear = new Sampler(MipPyramid.single(before), WrapMode.CLAMP_TO_EDGE, WrapMode.CLAMP_TO_EDGE, MinFilter.LINEAR,
                MagFilter.LINEAR);
        float[] out = new float[4];
        double worst = 0;
        for (int y = 0; y < level.height(); y++) {
            for (int x = 0; x < level.width(); x++) {
                bilinear.sample((x + 0.5) / level.width(), (level.height() - 0.5 - y) / level.height(), -1, out);
                for (int c = 0; c < 4; c++) worst = Math.max(worst, 255 * Math.abs(out[c] - level.get(x, y, c)));
            }
        }
        return worst;
    }

    @Test
    void textureIoUploadsPngsSoThatTZeroIsTheBottomRowAsTheSamplerAssumes(GlThread gl) {
        BufferedImage png = new BufferedImage(4, 2, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 2; y++) for (int x = 0; x < 4; x++) png.setRGB(x, y, 0x101010 * (1 + x + 4 * y) | (y == 0 ? 0xff0000 : 0));
        File file = Images.write(png, dir.resolve("rows.png"), "png");
        Image image = Image.read(file.toPath(), ColorSpace.LINEAR);
        Sampler sampler = new Sampler(MipPyramid.single(image), WrapMode.CLAMP_TO_EDGE, WrapMode.CLAMP_TO_EDGE, MinFilter.NEAREST,
                MagFilter.NEAREST);
        ProbeSet set = new ProbeSet();
        for (int j = 0; j < 2; j++) for (int i = 0; i < 4; i++) set.addBlock(new float[] {(i + 0.5f) / 4, (j + 0.5f) / 2}, 0, 0, 0, 0, 0);
        float[][] inputs = set.gridInputs();
        float[] result = gl.call((GL3 g) -> {
            Texture texture = TextureIO.newTexture(file, false);
            texture.bind(g);
            g.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST);
            g.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST);
            float[] r = GlProbe.run(g, program, texture.getTextureObject(g), GlProbe.Lookup.TEXTURE_LOD, inputs[0], inputs[1],
                    ProbeSet.GRID_WIDTH, set.gridHeight());
            texture.destroy(g);
            return r;
        });
        float[] cpu = new float[4];
        for (int p = 0; p < set.size(); p += set.perBlock()) {
            sampler.sample(set.s(p), set.t(p), 0, cpu);
            int i = set.pixelOf(p) * 4;
            for (int c = 0; c < 3; c++) {
                assertEquals(cpu[c], result[i + c], 0.5 / 255, "channel " + c + " at texel centre (s, t) = (" + set.s(p) + ", " + set.t(p)
                        + "): TextureIO's texture and the sampler must agree on which row t = 0 is");
            }
        }
        // And the contract itself: t near 0 is the file's bottom row.
        sampler.sample(0.125, 0.25, 0, cpu);
        assertEquals(image.get(0, 1, 0), cpu[0], 0, "(s, t) = (1/8, 1/4) is the bottom-left pixel of the file");
    }

    private static List<Image> generateAndReadBack(GL3 g, Image base) {
        int w = base.width(), h = base.height();
        ByteBuffer data = Buffers.newDirectByteBuffer(w * h * 4);
        for (int row = 0; row < h; row++) {
            for (int x = 0; x < w; x++) {
                for (int c = 0; c < 4; c++) data.put((byte) ColorSpace.LINEAR.encode(base.get(x, h - 1 - row, c)));
            }
        }
        data.flip();
        int[] name = new int[1];
        g.glGenTextures(1, name, 0);
        g.glBindTexture(GL.GL_TEXTURE_2D, name[0]);
        g.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
        g.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1);
        g.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, w, h, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, data);
        g.glGenerateMipmap(GL.GL_TEXTURE_2D);
        List<Image> levels = new ArrayList<>();
        int[] lw = new int[1], lh = new int[1];
        for (int level = 0;; level++) {
            g.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, level, GL2ES3.GL_TEXTURE_WIDTH, lw, 0);
            g.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, level, GL2ES3.GL_TEXTURE_HEIGHT, lh, 0);
            if (lw[0] == 0 || lh[0] == 0) break;
            ByteBuffer pixels = Buffers.newDirectByteBuffer(lw[0] * lh[0] * 4);
            g.glGetTexImage(GL.GL_TEXTURE_2D, level, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, pixels);
            Image image = new Image(lw[0], lh[0]);
            for (int row = 0; row < lh[0]; row++) {
                for (int x = 0; x < lw[0]; x++) {
                    for (int c = 0; c < 4; c++) image.set(x, lh[0] - 1 - row, c, ColorSpace.LINEAR.decode(pixels.get() & 0xff));
                }
            }
            levels.add(image);
        }
        g.glDeleteTextures(1, name, 0);
        return levels;
    }

    static Image randomImage(int w, int h, long seed) {
        Random random = new Random(seed);
        Image image = new Image(w, h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) image.setRgba(x, y, random.nextFloat(), random.nextFloat(), random.nextFloat(), random.nextFloat());
        return image;
    }

    private static double clamp01(double v) {
        return Math.max(0, Math.min(1, v));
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
