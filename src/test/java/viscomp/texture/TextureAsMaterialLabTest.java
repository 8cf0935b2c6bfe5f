package viscomp.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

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
import viscomp.texture.TextureAsMaterialLab.Mode;

/**
 * The texture as label and as material, taken apart with textures of one colour. Phong's sum
 * {@code I = ka Ia + kd Id (N.L) + ks Is (R.V)^n} is linear in each coefficient, so when the texture colour
 * c is some of the coefficients, every pixel of the globe satisfies P(c) = P(black) + c (P(white) - P(black))
 * per channel, and P(black) is what the texture does not touch: the material's ambient and highlight when
 * the texture is only kd, the highlight alone when it is ka and kd, nothing when it is every coefficient.
 */
@ExtendWith(GlExtension.class)
@Tag("texture-as-material")
class TextureAsMaterialLabTest {
    static final int SIZE = 128;
    static final int COLOUR = 0xff4080; // c = (1, 0.25, 0.5): each channel scaled differently
    static final int TOLERANCE = 3; // three rounded 8-bit images combined

    @TempDir
    Path dir;

    /** Snapshots by texture colour and mode: the tests ask for the same few again and again. */
    private static final Map<String, BufferedImage> SNAPSHOTS = new HashMap<>();

    private BufferedImage snapshot(GlThread gl, int textureColour, Mode mode) {
        return SNAPSHOTS.computeIfAbsent(Images.hex(textureColour) + mode, key -> render(gl, textureColour, mode));
    }

    private BufferedImage render(GlThread gl, int textureColour, Mode mode) {
        File file = Images.write(TextureGenerator.checkerboard(16, 16, 1, textureColour, textureColour),
                dir.resolve(Images.hex(textureColour).substring(1) + ".png"), "png");
        TextureAsMaterialLab lab = new TextureAsMaterialLab();
        lab.setTextureFile(file);
        return Snapshots.render(gl, lab, mode, SIZE, SIZE);
    }

    static final int BACKGROUND = 0x1a1a1f; // the clear colour

    /** The globe's pixels: where the untextured material is lit (at least ka Ia, far from the background). */
    private List<int[]> panel(GlThread gl) {
        BufferedImage material = snapshot(gl, COLOUR, Mode.MATERIAL);
        List<int[]> pixels = new ArrayList<>();
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                if (Images.channelDistance(material.getRGB(x, y), BACKGROUND) > 8) pixels.add(new int[] {x, y});
            }
        }
        assertTrue(pixels.size() > SIZE * SIZE / 5, "the lit globe covers a fifth of the view; " + pixels.size() + " pixels");
        return pixels;
    }

    private static float channel(int rgb, int c) {
        return rgb >> (16 - 8 * c) & 0xff;
    }

    /** Asserts P(c) = P(black) + c (P(white) - P(black)) on every panel pixel that white does not saturate. */
    private void assertLinearInTheTexture(GlThread gl, Mode mode, List<int[]> panel) {
        BufferedImage white = snapshot(gl, 0xffffff, mode), black = snapshot(gl, 0x000000, mode), coloured = snapshot(gl, COLOUR, mode);
        int checked = 0, changedByTheTexture = 0;
        for (int[] p : panel) {
            int w = white.getRGB(p[0], p[1]), b = black.getRGB(p[0], p[1]), seen = coloured.getRGB(p[0], p[1]);
            if (Images.channelDistance(w, b) > 20) changedByTheTexture++;
            if (channel(w, 0) >= 250 || channel(w, 1) >= 250 || channel(w, 2) >= 250) continue; // clamped at 1
            for (int c = 0; c < 3; c++) {
                float expected = channel(b, c) + channel(COLOUR, c) / 255f * (channel(w, c) - channel(b, c));
                if (Math.abs(channel(seen, c) - expected) > TOLERANCE) {
                    fail(mode.id() + ": at pixel (" + p[0] + ", " + p[1] + ") channel " + "RGB".charAt(c) + " expected "
                            + Math.round(expected) + " = black's + c (white's - black's) for texture colour " + Images.hex(COLOUR)
                            + ", saw " + (int) channel(seen, c) + " (white gave " + Images.hex(w) + ", black " + Images.hex(b) + ")");
                }
            }
            checked++;
        }
        assertTrue(checked > panel.size() / 2, mode.id() + ": most of the globe is unsaturated (" + checked + " of " + panel.size() + ")");
        // Linearity alone also holds for a shader that ignores the texture: the texture must change the lit side.
        assertTrue(changedByTheTexture > panel.size() / 4, mode.id() + ": a white and a black texture differ by more than 20/255 on only "
                + changedByTheTexture + " of " + panel.size() + " pixels of the globe");

    }

    /** The panel pixel where the material's highlight is brightest, and the one where the material is darkest. */
    private int[][] brightestAndDarkest(GlThread gl, List<int[]> panel) {
        BufferedImage material = snapshot(gl, 0x000000, Mode.MATERIAL);
        int[] bright = panel.get(0), dark = panel.get(0);
        for (int[] p : panel) {
            if (Images.g(material.getRGB(p[0], p[1])) > Images.g(material.getRGB(bright[0], bright[1]))) bright = p;
            if (Images.g(material.getRGB(p[0], p[1])) < Images.g(material.getRGB(dark[0], dark[1]))) dark = p;
        }
        return new int[][] {bright, dark};
    }

    private static void assertGrey(BufferedImage image, int[] p, int expected, int tolerance, String what) {
        Images.assertPixel(image, p[0], p[1], expected * 0x010101, tolerance, what);
    }

    @Test
    @Graded(lab = "texture-as-material", points = 1, hint = "Step 2: the texture as label")
    void textureAsLabelShowsTheTextureColourWhateverTheLight(GlThread gl) {
        BufferedImage label = snapshot(gl, COLOUR, Mode.TEXTURE_AS_LABEL);
        for (int[] p : panel(gl)) {
            Images.assertPixel(label, p[0], p[1], COLOUR, 1, "texture as label: the globe shows the texture colour, unlit");
        }
    }

    @Test
    @Graded(lab = "texture-as-material", points = 2, hint = "Step 2: the texture as the diffuse coefficient kd")
    void textureAsDiffuseScalesTheDiffuseTermAndLeavesAmbientAndHighlight(GlThread gl) {
        List<int[]> panel = panel(gl);
        assertLinearInTheTexture(gl, Mode.TEXTURE_AS_DIFFUSE, panel);
        int[][] bd = brightestAndDarkest(gl, panel);
        BufferedImage black = snapshot(gl, 0x000000, Mode.TEXTURE_AS_DIFFUSE);
        // kd = 0 leaves ka Ia = 0.6 * 0.25 = 0.15 where there is no highlight.
        assertGrey(black, bd[1], 38, 2, "texture as diffuse, black texture, far from the highlight: the material's ambient ka Ia");
        assertTrue(Images.g(black.getRGB(bd[0][0], bd[0][1])) > 38 + 40,
                "texture as diffuse, black texture: the material's highlight stays");
    }

    @Test
    @Graded(lab = "texture-as-material", points = 1, hint = "Step 2: the texture as the ambient and diffuse coefficients")
    void textureAsAmbientAndDiffuseLeavesOnlyTheHighlightOnABlackTexture(GlThread gl) {
        List<int[]> panel = panel(gl);
        assertLinearInTheTexture(gl, Mode.TEXTURE_AS_AMBIENT_AND_DIFFUSE, panel);
        int[][] bd = brightestAndDarkest(gl, panel);
        BufferedImage black = snapshot(gl, 0x000000, Mode.TEXTURE_AS_AMBIENT_AND_DIFFUSE);
        assertGrey(black, bd[1], 0, 1, "ka = kd = black, far from the highlight: nothing is reflected");
        assertTrue(Images.g(black.getRGB(bd[0][0], bd[0][1])) > 40, "ka = kd = black: the white highlight (ks the material's) stays");
    }

    @Test
    @Graded(lab = "texture-as-material", points = 1, hint = "Step 2: the texture as every coefficient: ambient, diffuse and specular")
    void textureInEveryTermScalesTheWholeLitColour(GlThread gl) {
        List<int[]> panel = panel(gl);
        assertLinearInTheTexture(gl, Mode.TEXTURE_IN_EVERY_TERM, panel);
        BufferedImage black = snapshot(gl, 0x000000, Mode.TEXTURE_IN_EVERY_TERM);
        for (int[] p : panel) assertGrey(black, p, 0, 1, "every coefficient black: the panel is black");
    }

    @Test
    void theMaterialModeIgnoresTheTexture(GlThread gl) {
        Images.assertSimilar(snapshot(gl, 0x000000, Mode.MATERIAL), snapshot(gl, 0xffffff, Mode.MATERIAL), 0, 0,
                "texture-as-material-material-ignores-texture");
    }

    @Test
    void theTextureIsUploadedOnceForEveryModeAndFrame(GlThread gl) {
        TextureAsMaterialLab lab = new TextureAsMaterialLab();
        lab.setTextureFile(Images.write(TextureGenerator.uvGrid(32, 32, 2, 2, false), dir.resolve("grid.png"), "png"));
        try (var run = OffscreenLab.open(gl, lab, Mode.MATERIAL, 32, 32)) {
            for (Mode mode : Mode.values()) {
                run.selectMode(mode);
                run.draw(2);
            }
        }
        assertEquals(1, lab.counters().get(Counters.TEXTURE_UPLOADS), "texture uploads over 10 frames in 5 modes");
    }
}
