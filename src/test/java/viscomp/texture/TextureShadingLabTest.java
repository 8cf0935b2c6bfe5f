package viscomp.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static viscomp.testing.Images.assertPixel;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

import viscomp.gl.Counters;
import viscomp.gl.GlExtension;
import viscomp.gl.GlThread;
import viscomp.gl.Snapshots;
import viscomp.grading.junit.Graded;
import viscomp.testing.Images;
import viscomp.texture.TextureShadingLab.Mode;

/**
 * The three formulas of "Shading and Texture Interaction" on textures of one colour, at the quad's
 * corners (where Cf is the corner's vertex colour) and its centre (on the fan's diagonal from the red
 * corner to the blue one, so Cf = (red + blue) / 2).
 */
@ExtendWith(GlExtension.class)
@Tag("texture-shading")
class TextureShadingLabTest {
    static final int SIZE = 64;
    /** Pixels one in from each corner, with the corner's vertex colour Cf: bottom-left, bottom-right, top-right, top-left. */
    static final int[][] CORNERS = {{0, SIZE - 1}, {SIZE - 1, SIZE - 1}, {SIZE - 1, 0}, {0, 0}};
    static final String[] CORNER_NAMES = {"bottom-left (red)", "bottom-right (green)", "top-right (blue)", "top-left (white)"};
    static final int TOLERANCE = 4; // the corner pixel's centre lies half a pixel into the quad: Cf is 1-2/255 off the vertex's

    @TempDir
    Path dir;

    private BufferedImage snapshot(GlThread gl, int textureColour, Mode mode) {
        File file = Images.write(TextureGenerator.checkerboard(SIZE, SIZE, 1, textureColour, textureColour),
                dir.resolve(Images.hex(textureColour).substring(1) + ".png"), "png");
        TextureShadingLab lab = new TextureShadingLab();
        lab.setTextureFile(file);
        return Snapshots.render(gl, lab, mode, SIZE, SIZE);
    }

    /** Cf at corner i as 0..1 per channel. */
    private static float[] cf(int corner) {
        float[] c = TextureShadingLab.CORNER_COLOURS;
        return new float[] {c[3 * corner], c[3 * corner + 1], c[3 * corner + 2]};
    }

    private static int rgb(float r, float g, float b) {
        return Math.round(r * 255) << 16 | Math.round(g * 255) << 8 | Math.round(b * 255);
    }

    private static float channel(int rgb, int c) {
        return (rgb >> (16 - 8 * c) & 0xff) / 255f;
    }

    @Test
    @Graded(lab = "texture-shading", points = 1, hint = "Step 2: GL_MODULATE in the fragment shader")
    void modulateOfAWhiteTextureEqualsTheVertexColour(GlThread gl) {
        BufferedImage image = snapshot(gl, 0xffffff, Mode.MODULATE);
        for (int i = 0; i < 4; i++) {
            float[] f = cf(i);
            assertPixel(image, CORNERS[i][0], CORNERS[i][1], rgb(f[0], f[1], f[2]), TOLERANCE,
                    "GL_MODULATE of white at the " + CORNER_NAMES[i] + " corner: C = Cf");
        }
        assertPixel(image, SIZE / 2, SIZE / 2, 0x800080, TOLERANCE, "GL_MODULATE of white at the centre: C = Cf = (red + blue) / 2");
    }

    @Test
    @Graded(lab = "texture-shading", points = 1, hint = "Step 2: GL_MODULATE in the fragment shader")
    void modulateMultipliesThePixelColourByTheTextureColourPerChannel(GlThread gl) {
        int ct = 0x80ff40;
        BufferedImage image = snapshot(gl, ct, Mode.MODULATE);
        for (int i = 0; i < 4; i++) {
            float[] f = cf(i);
            int expected = rgb(f[0] * channel(ct, 0), f[1] * channel(ct, 1), f[2] * channel(ct, 2));
            assertPixel(image, CORNERS[i][0], CORNERS[i][1], expected, TOLERANCE,
                    "GL_MODULATE at the " + CORNER_NAMES[i] + " corner: C = Cf Ct with Ct = #80ff40");
        }
    }

    @Test
    @Graded(lab = "texture-shading", points = 1, hint = "Step 2: GL_REPLACE in the fragment shader")
    void replaceShowsTheTextureWhateverThePixelColour(GlThread gl) {
        int ct = 0x604020;
        BufferedImage image = snapshot(gl, ct, Mode.REPLACE);
        for (int y = 0; y < SIZE; y += 9) {
            for (int x = 0; x < SIZE; x += 9) assertPixel(image, x, y, ct, 1, "GL_REPLACE: C = Ct");
        }
    }

    @Test
    @Graded(lab = "texture-shading", points = 2, hint = "Step 2: GL_BLEND, C = Cf (1 - Ct) + Cc Ct")
    void blendGivesThePixelColourForBlackTexelsTheConstantColourForWhiteAndTheirMeanForGrey(GlThread gl) {
        float[] cc = new TextureShadingLab().constantColour();
        BufferedImage black = snapshot(gl, 0x000000, Mode.BLEND);
        BufferedImage white = snapshot(gl, 0xffffff, Mode.BLEND);
        BufferedImage grey = snapshot(gl, 0x808080, Mode.BLEND);
        float t = 0x80 / 255f;
        for (int i = 0; i < 4; i++) {
            float[] f = cf(i);
            int x = CORNERS[i][0], y = CORNERS[i][1];
            assertPixel(black, x, y, rgb(f[0], f[1], f[2]), TOLERANCE, "GL_BLEND, Ct = 0, " + CORNER_NAMES[i] + ": C = Cf");
            assertPixel(white, x, y, rgb(cc[0], cc[1], cc[2]), TOLERANCE, "GL_BLEND, Ct = 1, " + CORNER_NAMES[i] + ": C = Cc");
            int mix = rgb(f[0] * (1 - t) + cc[0] * t, f[1] * (1 - t) + cc[1] * t, f[2] * (1 - t) + cc[2] * t);
            assertPixel(grey, x, y, mix, TOLERANCE, "GL_BLEND, Ct = 0.5, " + CORNER_NAMES[i] + ": C = Cf (1 - Ct) + Cc Ct");
        }
    }

    @Test
    void theConstantColourKeyChangesWhatBlendShowsForWhiteTexels(GlThread gl) {
        File white = Images.write(TextureGenerator.checkerboard(SIZE, SIZE, 1, 0xffffff, 0xffffff), dir.resolve("white.png"), "png");
        TextureShadingLab lab = new TextureShadingLab();
        lab.setTextureFile(white);
        try (var run = OffscreenLab.open(gl, lab, Mode.BLEND, SIZE, SIZE)) {
            run.call(g -> {
                lab.keys().get(0).action().run(); // the C key
                return null;
            });
            float[] cc = TextureShadingLab.CONSTANT_COLOURS[1];
            assertPixel(run.draw(1), SIZE / 2, SIZE / 2, rgb(cc[0], cc[1], cc[2]), 2,
                    "GL_BLEND of white after one press of C: the second constant colour");
        }
    }

    @Test
    void vertexColourModeShowsThePixelColourWithoutTheTexture(GlThread gl) {
        BufferedImage image = snapshot(gl, 0x000000, Mode.VERTEX_COLOUR);
        assertPixel(image, SIZE / 2, SIZE / 2, 0x800080, TOLERANCE, "Cf alone at the centre, though the texture is black");
    }

    @Test
    void theTextureIsUploadedOnceAndAModeChangeSetsOnlyAUniform(GlThread gl) {
        File file = Images.write(TextureGenerator.uvGrid(SIZE, SIZE, 4, 4, false), dir.resolve("grid.png"), "png");
        TextureShadingLab lab = new TextureShadingLab();
        lab.setTextureFile(file);
        try (var run = OffscreenLab.open(gl, lab, Mode.VERTEX_COLOUR, SIZE, SIZE)) {
            for (Mode mode : Mode.values()) {
                run.selectMode(mode);
                run.draw(2);
            }
            assertEquals(1, lab.counters().get(Counters.TEXTURE_UPLOADS), "texture uploads across all four modes");
            assertEquals(8, lab.counters().get(Counters.DRAW_CALLS), "draw calls: one a frame");
        }
    }
}
