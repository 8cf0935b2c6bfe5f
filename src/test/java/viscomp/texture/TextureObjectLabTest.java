package viscomp.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static com.jogamp.opengl.GL.*;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static viscomp.testing.Images.assertSimilar;

import com.jogamp.opengl.GL3;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.opentest4j.AssertionFailedError;

import viscomp.gl.GlExtension;
import viscomp.gl.GlThread;
import viscomp.gl.Snapshots;
import viscomp.grading.junit.Graded;
import viscomp.testing.Images;

@ExtendWith(GlExtension.class)
@Tag("texture-object")
class TextureObjectLabTest {
    @TempDir
    Path dir;

    private BufferedImage snapshot(GlThread gl, File file, TextureObjectLab.RowOrder order, TextureObjectLab.Mode mode, int w, int h) {
        TextureObjectLab lab = new TextureObjectLab();
        lab.setTextureFile(file);
        lab.setRowOrder(order);
        lab.setLoupeMagnification(0); // the whole picture texel for texel, no loupe over it
        return Snapshots.render(gl, lab, mode, w, h);
    }

    @Test
    @Graded(lab = "texture-object", points = 2, hint = "Step 1: glTexImage2D reads every row from a 4-byte boundary"
            + " unless GL_UNPACK_ALIGNMENT says otherwise")
    void rowsWhoseLengthIsNotAMultipleOfFourAreNotSheared(GlThread gl) {
        // 101 texels a row = 303 bytes: with GL's default GL_UNPACK_ALIGNMENT of 4 each row would start
        // one byte late, shearing the image and shifting the colours.
        BufferedImage grid = TextureGenerator.uvGrid(101, 50, 4, 2, true);
        File png = Images.write(grid, dir.resolve("odd.png"), "png");
        BufferedImage image = snapshot(gl, png, TextureObjectLab.RowOrder.TOP_ROW_FIRST, TextureObjectLab.Mode.LINEAR, 101, 50);
        assertSimilar(grid, whicheverWayUp(grid, image), 1, 0, "texture-object-odd-width");
    }

    /**
     * The picture the right way up if Step 4 drew it upside down: which way up is Step 4's test's to judge (it says
     * so), so the tests of Steps 1 and 2 check their own step either way.
     */
    private static BufferedImage whicheverWayUp(BufferedImage expected, BufferedImage image) {
        return Images.isUpsideDown(expected, image, 1, 0) ? Images.flippedVertically(image) : image;
    }

    @Test
    @Graded(lab = "texture-object", points = 2, hint = "Step 4: t = 0 is the first row glTexImage2D read: which corners"
            + " get it depends on the row order Step 0 delivered")
    void bothRowOrdersOfStepZeroAreDrawnUpright(GlThread gl) {
        BufferedImage grid = TextureGenerator.uvGrid(96, 64, 3, 2, true);
        File png = Images.write(grid, dir.resolve("grid.png"), "png");
        for (TextureObjectLab.RowOrder order : TextureObjectLab.RowOrder.values()) {
            BufferedImage image = snapshot(gl, png, order, TextureObjectLab.Mode.LINEAR, 96, 64);
            try {
                assertSimilar(grid, image, 1, 0, "texture-object-" + order);
            } catch (AssertionError e) {
                if (!Images.isUpsideDown(grid, image, 1, 0)) throw e;
                throw new AssertionFailedError("upside down with Step 0's " + order + " row order (the picture is the image"
                        + " flipped top to bottom): the top corners need the t of the image's top row, and t = 0 is the first"
                        + " row glTexImage2D read; " + e.getMessage(), e);
            }
        }
    }

    @Test
    void greyAndIndexedImagesUploadAsTheirColours(GlThread gl) {
        BufferedImage grey = new BufferedImage(30, 20, BufferedImage.TYPE_BYTE_GRAY);
        for (int y = 0; y < 20; y++) for (int x = 0; x < 30; x++) grey.getRaster().setSample(x, y, 0, x * 8);
        File png = Images.write(grey, dir.resolve("grey.png"), "png");
        BufferedImage image = snapshot(gl, png, TextureObjectLab.RowOrder.TOP_ROW_FIRST, TextureObjectLab.Mode.LINEAR, 30, 20);
        for (int x = 0; x < 30; x++) {
            Images.assertPixel(image, x, 10, (x * 8) * 0x010101, 1, "grey ramp column " + x);
        }
    }

    @Test
    @Graded(lab = "texture-object", points = 2, hint = "Step 2: the mode's filter (GL_NEAREST or GL_LINEAR) for both"
            + " GL_TEXTURE_MIN_FILTER and GL_TEXTURE_MAG_FILTER, and the wrap mode in both s and t")
    void nearestShowsWholeTexelsWhereLinearBlendsThem(GlThread gl) {
        // A checkerboard of 2x2-texel cells, 4 texels wide (rows of 12 bytes: Step 1's row alignment plays no part),
        // magnified 16 times: NEAREST gives two colours only, LINEAR a ramp between them.
        File png = Images.write(TextureGenerator.checkerboard(4, 4, 2, 0xffffff, 0x000000), dir.resolve("c.png"), "png");
        BufferedImage nearest = snapshot(gl, png, TextureObjectLab.RowOrder.TOP_ROW_FIRST, TextureObjectLab.Mode.NEAREST, 64, 64);
        BufferedImage linear = snapshot(gl, png, TextureObjectLab.RowOrder.TOP_ROW_FIRST, TextureObjectLab.Mode.LINEAR, 64, 64);
        // Upside down is Step 4's (its own test says so): the filters are checked whichever way up the quad is drawn.
        BufferedImage magnified = TextureGenerator.checkerboard(64, 64, 2, 0xffffff, 0x000000);
        if (Images.isUpsideDown(magnified, nearest, 1, 0)) {
            nearest = Images.flippedVertically(nearest);
            linear = Images.flippedVertically(linear);
        }
        for (int x = 0; x < 64; x++) {
            int v = nearest.getRGB(x, 10) & 0xff;
            assertEquals(x < 32 ? 255 : 0, v, "NEAREST at column " + x + " of the top row");
        }
        assertNotEquals(255, linear.getRGB(28, 10) & 0xff, "LINEAR blends near the texel edge");
        assertNotEquals(0, linear.getRGB(36, 10) & 0xff, "LINEAR blends near the texel edge");
        // GL_CLAMP_TO_EDGE in s and t: in the corners, within half a texel of two borders, LINEAR blends nothing from the opposite edges.
        for (int[] p : new int[][] {{1, 1}, {62, 1}, {1, 62}, {62, 62}}) {
            int expected = nearest.getRGB(p[0], p[1]) & 0xff, seen = linear.getRGB(p[0], p[1]) & 0xff;
            assertEquals(expected, seen, 2, "LINEAR at pixel (" + p[0] + ", " + p[1] + ") next to the border: expected the edge texel's "
                    + expected + " (clamped to the edge), saw " + seen + " (blended with the opposite edge?)");
        }
    }

    @Test
    void theLoupeShowsEachTexelAsABlockWithNearestAndBlendedWithLinear(GlThread gl) {
        // Single black and white texels: the whole picture minifies them (512 into 256 pixels), the loupe magnifies them 8 times.
        File png = Images.write(TextureGenerator.checkerboard(512, 512, 512, 0xffffff, 0x000000), dir.resolve("fine.png"), "png");
        BufferedImage[] pictures = new BufferedImage[2];
        for (TextureObjectLab.Mode mode : TextureObjectLab.Mode.values()) {
            TextureObjectLab lab = new TextureObjectLab();
            lab.setTextureFile(png);
            assertEquals(8, lab.loupeMagnification(), "the loupe's magnification before any Z");
            pictures[mode.ordinal()] = Snapshots.render(gl, lab, mode, 256, 256);
        }
        BufferedImage linear = pictures[TextureObjectLab.Mode.LINEAR.ordinal()],
                nearest = pictures[TextureObjectLab.Mode.NEAREST.ordinal()];
        // The loupe is the bottom-right square of 0.45 x 256 = 115 pixels: look well inside it.
        int greyNearest = 0, greyLinear = 0, runs = 0, samples = 0;
        for (int y = 150; y < 245; y++) {
            for (int x = 150; x < 245; x++) {
                int n = nearest.getRGB(x, y) & 0xff, l = linear.getRGB(x, y) & 0xff;
                if (n > 8 && n < 247) greyNearest++;
                if (l > 24 && l < 231) greyLinear++;
                if (x > 150 && (nearest.getRGB(x, y) != nearest.getRGB(x - 1, y))) runs++;
                samples++;
            }
        }
        assertEquals(0, greyNearest, "GL_NEAREST in the loupe: every pixel a whole black or white texel; grey pixels seen");
        assertTrue(greyLinear > samples / 3, "GL_LINEAR in the loupe: expected many pixels blended between texels, saw " + greyLinear
                + " of " + samples);
        // Blocks 8 pixels wide: along a row the colour changes about every 8 pixels (95 columns, 95 rows).
        assertEquals(95 * 95 / 8.0, runs, 95 * 3, "colour changes along the loupe's rows under GL_NEAREST");
    }

    @Test
    void aRowAlignmentMistakeIsExplainedAsGlUnpackAlignmentNotAsJoglsBufferSize(GlThread gl) {
        // What a student's Step 1 without glPixelStorei meets: JOGL refuses to read 303-byte rows 304 bytes apart.
        TextureImage image = TextureImage.fromImage(TextureGenerator.uvGrid(101, 50, 4, 2, true), true);
        IndexOutOfBoundsException jogl = gl.call(g -> {
            int[] id = new int[1];
            g.glGenTextures(1, id, 0);
            g.glBindTexture(GL_TEXTURE_2D, id[0]);
            g.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
            try {
                g.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 101, 50, 0, GL3.GL_BGR, GL_UNSIGNED_BYTE, image.bgr());
                return null;
            } catch (IndexOutOfBoundsException e) {
                return e;
            } finally {
                g.glDeleteTextures(1, id, 0);
            }
        });
        assertNotNull(jogl, "JOGL refuses a glTexImage2D that would read past the end of the buffer");
        String message = TextureObjectLab.rowAlignmentTrap(jogl, image).getMessage();
        for (String words : new String[] {"would read 15199 bytes from a buffer of 15150", "rows are 303 bytes", "304 apart",
                "glPixelStorei(GL_UNPACK_ALIGNMENT, 1)"}) {
            assertTrue(message.contains(words), "the message says \"" + words + "\": " + message);
        }
        IndexOutOfBoundsException other = new IndexOutOfBoundsException("Index 7 out of bounds for length 4");
        assertSame(other, TextureObjectLab.rowAlignmentTrap(other, image), "any other exception passes unchanged");
    }
}
