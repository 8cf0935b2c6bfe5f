package viscomp.texture;

import static com.jogamp.opengl.GL.*;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static viscomp.testing.Images.assertPixel;
import static viscomp.testing.Images.assertSimilar;

import com.jogamp.opengl.GL3;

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

@ExtendWith(GlExtension.class)
@Tag("textured-quad")
class TexturedQuadLabTest {
    static final int SIZE = 160; // 5 x 5 cells of 32 texels; the snapshot has the texture's size, so texel = pixel
    static final BufferedImage GRID = TextureGenerator.uvGrid(SIZE, SIZE, 5, 5, true);

    @TempDir
    Path dir;

    private BufferedImage snapshot(GlThread gl, File texture, TexturedQuadLab.Mode mode) {
        TexturedQuadLab lab = new TexturedQuadLab();
        lab.setTextureFile(texture);
        return Snapshots.render(gl, lab, mode, SIZE, SIZE);
    }

    @Test
    @Graded(lab = "textured-quad", points = 2, hint = "Step 3: send the texture coordinates to vTexCoord: two floats a vertex,"
            + " at the offset where the buffer holds them")
    void snapshotOfAPngShowsEveryTexelWhereTheQuadPutsIt(GlThread gl) {
        File png = Images.write(GRID, dir.resolve("grid.png"), "png");
        BufferedImage image = snapshot(gl, png, TexturedQuadLab.Mode.TEXTURE);
        // Pixel centres fall on texel centres, so GL_LINEAR returns each texel exactly (1/255 for rounding).
        assertSimilar(GRID, image, 1, 0, "textured-quad-png");
    }

    @Test
    @Graded(lab = "textured-quad", points = 1, hint = "Step 1: create the texture object from the file with TextureIO")
    void texelAtTheQuadsCentreAppearsAtTheScreensCentre(GlThread gl) {
        File png = Images.write(GRID, dir.resolve("grid.png"), "png");
        BufferedImage image = snapshot(gl, png, TexturedQuadLab.Mode.TEXTURE);
        assertPixel(image, SIZE / 2, SIZE / 2, TextureGenerator.uvCellColour(2, 2, 5, 5), 1, "centre cell (2,2)");
    }

    @Test
    @Graded(lab = "textured-quad", points = 2, hint = "Step 3: each corner's (s, t) comes from texture.getImageTexCoords(),"
            + " which knows which row the loader stored first")
    void imageTopLeftAppearsTopLeftForPngJpegAndBmp(GlThread gl) {
        // JPEG and PNG load GL-oriented in TextureIO; BMP goes through ImageIO and comes flipped, which
        // getImageTexCoords() compensates for. All three must be upright on screen.
        BufferedImage plain = TextureGenerator.uvGrid(SIZE, SIZE, 5, 5, false);
        for (String format : new String[] {"png", "jpg", "bmp"}) {
            File file = Images.write(Images.toBgr(plain), dir.resolve("grid." + format), format.equals("jpg") ? "jpeg" : format);
            BufferedImage image = snapshot(gl, file, TexturedQuadLab.Mode.TEXTURE);
            int tolerance = format.equals("jpg") ? 12 : 1; // JPEG is lossy; cell centres stay close
            assertPixel(image, 16, 16, TextureGenerator.uvCellColour(0, 0, 5, 5), tolerance, format + " top-left cell");
            assertPixel(image, SIZE - 16, 16, TextureGenerator.uvCellColour(4, 0, 5, 5), tolerance, format + " top-right cell");
            assertPixel(image, 16, SIZE - 16, TextureGenerator.uvCellColour(0, 4, 5, 5), tolerance, format + " bottom-left cell");
        }
    }

    @Test
    @Graded(lab = "textured-quad", points = 1, hint = "Step 2: GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S"
            + " and GL_TEXTURE_WRAP_T, set with texture.setTexParameteri")
    void theTextureFiltersLinearlyAndIsClampedToItsEdges(GlThread gl) {
        TexturedQuadLab lab = new TexturedQuadLab();
        lab.setTextureFile(Images.write(GRID, dir.resolve("grid.png"), "png"));
        int[] seen = gl.call(g -> {
            lab.init(g);
            try {
                lab.texture().bind(g);
                // TextureIO itself leaves a texture without MIP maps at GL_LINEAR and GL_CLAMP_TO_EDGE, so the
                // parameters are set to other values first: only the step's own calls can bring them back.
                int[] others = {GL_NEAREST, GL_NEAREST, GL_REPEAT, GL_MIRRORED_REPEAT};
                for (int i = 0; i < PARAMETERS.length; i++) g.glTexParameteri(GL_TEXTURE_2D, PARAMETERS[i], others[i]);
                TexturedQuadLab.setTextureParameters(g, lab.texture());
                lab.texture().bind(g);
                int[] values = new int[PARAMETERS.length];
                for (int i = 0; i < PARAMETERS.length; i++) g.glGetTexParameteriv(GL_TEXTURE_2D, PARAMETERS[i], values, i);
                return values;
            } finally {
                lab.dispose(g);
            }
        });
        int[] expected = {GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE};
        for (int i = 0; i < PARAMETERS.length; i++) {
            assertEquals(glName(expected[i]), glName(seen[i]),
                    glName(PARAMETERS[i]) + " of the lab's texture after step 2 (setTextureParameters)");
        }
    }

    static final int[] PARAMETERS = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T};

    /** The GL name of a texture parameter or value, so a failure reads "GL_LINEAR" rather than 9729. */
    static String glName(int value) {
        return switch (value) {
            case GL_TEXTURE_MIN_FILTER -> "GL_TEXTURE_MIN_FILTER";
            case GL_TEXTURE_MAG_FILTER -> "GL_TEXTURE_MAG_FILTER";
            case GL_TEXTURE_WRAP_S -> "GL_TEXTURE_WRAP_S";
            case GL_TEXTURE_WRAP_T -> "GL_TEXTURE_WRAP_T";
            case GL_NEAREST -> "GL_NEAREST";
            case GL_LINEAR -> "GL_LINEAR";
            case GL_NEAREST_MIPMAP_NEAREST -> "GL_NEAREST_MIPMAP_NEAREST";
            case GL_LINEAR_MIPMAP_NEAREST -> "GL_LINEAR_MIPMAP_NEAREST";
            case GL_NEAREST_MIPMAP_LINEAR -> "GL_NEAREST_MIPMAP_LINEAR";
            case GL_LINEAR_MIPMAP_LINEAR -> "GL_LINEAR_MIPMAP_LINEAR";
            case GL_REPEAT -> "GL_REPEAT";
            case GL_MIRRORED_REPEAT -> "GL_MIRRORED_REPEAT";
            case GL_CLAMP_TO_EDGE -> "GL_CLAMP_TO_EDGE";
            case GL3.GL_CLAMP_TO_BORDER -> "GL_CLAMP_TO_BORDER";
            default -> "0x" + Integer.toHexString(value);
        };
    }

    @Test
    void vertexColourModulatesTheTextureAsTheShaderSays(GlThread gl) {
        // A uniform grey texture: fColor = color * texture, so each corner shows its vertex colour times grey.
        int grey = 0x808080;
        File file = Images.write(TextureGenerator.checkerboard(SIZE, SIZE, 1, grey, grey), dir.resolve("grey.png"), "png");
        BufferedImage image = snapshot(gl, file, TexturedQuadLab.Mode.VERTEX_COLOURS);
        // Corners: bottom-left red, bottom-right green, top-right blue, top-left white (1 pixel in, so nearly pure).
        assertPixel(image, 0, SIZE - 1, 0x800000, 3, "bottom-left: red * grey");
        assertPixel(image, SIZE - 1, SIZE - 1, 0x008000, 3, "bottom-right: green * grey");
        assertPixel(image, SIZE - 1, 0, 0x000080, 3, "top-right: blue * grey");
        assertPixel(image, 0, 0, 0x808080, 3, "top-left: white * grey");
        // The centre lies on the fan's diagonal from red to blue: half of each, times grey.
        assertPixel(image, SIZE / 2, SIZE / 2, 0x400040, 3, "centre: (red + blue) / 2 * grey");
    }

    @Test
    void modulateOfAWhiteTextureEqualsTheVertexColour(GlThread gl) {
        File white = Images.write(TextureGenerator.checkerboard(SIZE, SIZE, 1, 0xffffff, 0xffffff), dir.resolve("white.png"), "png");
        BufferedImage image = snapshot(gl, white, TexturedQuadLab.Mode.VERTEX_COLOURS);
        assertPixel(image, 0, SIZE - 1, 0xff0000, 4, "bottom-left vertex colour");
        assertPixel(image, SIZE - 1, 0, 0x0000ff, 4, "top-right vertex colour");
    }

    @Test
    void theTextureIsUploadedOnceHoweverManyFramesAreDrawn(GlThread gl) {
        TexturedQuadLab lab = new TexturedQuadLab();
        lab.setTextureFile(Images.write(GRID, dir.resolve("grid.png"), "png"));
        Snapshots.render(gl, lab, TexturedQuadLab.Mode.TEXTURE, 64, 64, 5, java.time.Duration.ofSeconds(30));
        assertEquals(1, lab.counters().get(Counters.TEXTURE_UPLOADS), "texture uploads for 5 frames");
        assertEquals(5, lab.counters().get(Counters.DRAW_CALLS), "draw calls for 5 frames");
    }

    @Test
    void spinningModeShowsTheQuadInPerspective(GlThread gl) {
        File png = Images.write(GRID, dir.resolve("grid.png"), "png");
        BufferedImage image = snapshot(gl, png, TexturedQuadLab.Mode.SPINNING);
        // Turned about y, the quad no longer fills the frame: the corners show the clear colour.
        int clear = 0x1a1a1f;
        assertPixel(image, 0, 0, clear, 2, "top-left corner is background");
        assertPixel(image, SIZE - 1, SIZE - 1, clear, 2, "bottom-right corner is background");
        assertEquals(TextureGenerator.uvCellColour(2, 2, 5, 5), image.getRGB(SIZE / 2, SIZE / 2) & 0xffffff,
                "the centre cell stays at the centre when turning about the centre");
    }
}
