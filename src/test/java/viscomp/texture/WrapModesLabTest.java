package viscomp.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static viscomp.testing.Images.assertPixel;
import static viscomp.testing.Images.assertSimilar;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;
import java.util.function.IntUnaryOperator;

import org.junit.jupiter.api.BeforeEach;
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
import viscomp.texture.WrapModesLab.Mode;

/**
 * The wrap modes texel by texel. The texture is a 64 x 64 UV grid (4 x 4 cells, each its own colour) and
 * the snapshot is 192 x 192, so each of the 3 x 3 tiles (s and t from -1 to 2) is 64 pixels: one pixel a
 * texel, pixel centres on texel centres, and GL_LINEAR returns every texel exactly.
 */
@ExtendWith(GlExtension.class)
@Tag("wrap-modes")
class WrapModesLabTest {
    static final int TILE = 64;
    static final int SIZE = 3 * TILE;
    static final BufferedImage GRID = TextureGenerator.uvGrid(TILE, TILE, 4, 4, true);
    static final int BORDER = 0xff8000; // WrapModesLab.BORDER_COLOUR in 8 bits

    @TempDir
    Path dir;
    File grid;

    @BeforeEach
    void writeGrid() {
        grid = Images.write(GRID, dir.resolve("grid.png"), "png");
    }

    private BufferedImage snapshot(GlThread gl, Mode mode) {
        WrapModesLab lab = new WrapModesLab();
        lab.setTextureFile(grid);
        lab.setShowUnitSquare(false);
        return Snapshots.render(gl, lab, mode, SIZE, SIZE);
    }

    /**
     * What the screen must show: pixel (x, y) takes texel (sx(x), ty(y)) of the grid, where x and y count
     * from the screen's top-left and the functions get the position inside the tile (0..63) and the tile
     * (0 = s in -1..0 or t in 1..2, 1 = the unit square, 2 = s in 1..2 or t in -1..0); -1 is the border.
     */
    private static BufferedImage expected(IntUnaryOperator columnOf, IntUnaryOperator rowOf) {
        BufferedImage image = new BufferedImage(SIZE, SIZE, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                int u = columnOf.applyAsInt(x), v = rowOf.applyAsInt(y);
                image.setRGB(x, y, u < 0 || v < 0 ? BORDER : GRID.getRGB(u, v));
            }
        }
        return image;
    }

    private static int tile(int p) { return p / TILE; }

    private static int inTile(int p) { return p % TILE; }

    @Test
    @Graded(lab = "wrap-modes", points = 2, hint = "Step 2: glTexParameteri with GL_TEXTURE_WRAP_S and GL_TEXTURE_WRAP_T")
    void repeatShowsTheSameTexelAtSAndSPlusOne(GlThread gl) {
        BufferedImage image = snapshot(gl, Mode.REPEAT);
        // s modulo 1 and t modulo 1: every tile is the grid.
        assertSimilar(expected(WrapModesLabTest::inTile, WrapModesLabTest::inTile), image, 1, 0, "wrap-modes-repeat");
        for (int x = 0; x < TILE; x += 7) {
            assertEquals(image.getRGB(x + TILE, 100), image.getRGB(x + 2 * TILE, 100),
                    "REPEAT: pixel " + x + " of the unit square and the same pixel one tile right (s + 1)");
        }
    }

    @Test
    @Graded(lab = "wrap-modes", points = 1, hint = "Step 2: the wrap parameters of both axes")
    void mirroredRepeatMirrorsEveryOtherTile(GlThread gl) {
        BufferedImage image = snapshot(gl, Mode.MIRRORED_REPEAT);
        IntUnaryOperator mirrored = p -> tile(p) == 1 ? inTile(p) : TILE - 1 - inTile(p);
        assertSimilar(expected(mirrored, mirrored), image, 1, 0, "wrap-modes-mirrored-repeat");
    }

    @Test
    @Graded(lab = "wrap-modes", points = 2, hint = "Step 2: glTexParameteri with GL_TEXTURE_WRAP_S and GL_TEXTURE_WRAP_T")
    void clampToEdgeShowsTheEdgeTexelForSGreaterThanOne(GlThread gl) {
        BufferedImage image = snapshot(gl, Mode.CLAMP_TO_EDGE);
        // s > 1 uses 1 (the last column), s < 0 uses 0 (the first); the same for t.
        IntUnaryOperator clamped = p -> tile(p) == 0 ? 0 : tile(p) == 2 ? TILE - 1 : inTile(p);
        assertSimilar(expected(clamped, clamped), image, 1, 0, "wrap-modes-clamp-to-edge");
        int rightColumn = TextureGenerator.uvCellColour(3, 1, 4, 4);
        assertPixel(image, SIZE - 1, TILE + 20, rightColumn, 1, "CLAMP_TO_EDGE at s = 2: the right edge texel of row 20");
    }

    @Test
    @Graded(lab = "wrap-modes", points = 2, hint = "Step 2: GL_CLAMP_TO_BORDER and GL_TEXTURE_BORDER_COLOR")
    void clampToBorderShowsTheBorderColourOutsideTheUnitSquare(GlThread gl) {
        BufferedImage image = snapshot(gl, Mode.CLAMP_TO_BORDER);
        IntUnaryOperator inside = p -> tile(p) == 1 ? inTile(p) : -1;
        assertSimilar(expected(inside, inside), image, 1, 0, "wrap-modes-clamp-to-border");
        assertPixel(image, 5, 5, BORDER, 1, "CLAMP_TO_BORDER at s = -1, t = 2");
        assertPixel(image, SIZE - 1, TILE + 32, BORDER, 1, "CLAMP_TO_BORDER at s = 2, t = 0.5");
    }

    @Test
    @Graded(lab = "wrap-modes", points = 1, hint = "Step 2: S and T are set apart, each from its own axis")
    void theSlidesCodeRepeatsInSAndClampsToTheEdgeInT(GlThread gl) {
        BufferedImage image = snapshot(gl, Mode.REPEAT_S_CLAMP_TO_EDGE_T);
        // Screen rows run from t = 2 at the top to t = -1 at the bottom: the top tile row repeats the grid's top row.
        IntUnaryOperator clampedRows = p -> tile(p) == 0 ? 0 : tile(p) == 2 ? TILE - 1 : inTile(p);
        assertSimilar(expected(WrapModesLabTest::inTile, clampedRows), image, 1, 0, "wrap-modes-repeat-s-clamp-t");
    }

    @Test
    void theUnitSquareShowsTheImageUprightInEveryMode(GlThread gl) {
        for (Mode mode : Mode.values()) {
            BufferedImage centre = snapshot(gl, mode).getSubimage(TILE, TILE, TILE, TILE);
            assertSimilar(GRID, centre, 1, 0, "wrap-modes-unit-square-" + mode.id());
        }
    }

    @Test
    void theUnitSquareLinesAreDrawnOnlyWhereSOrTIsZeroOrOne(GlThread gl) {
        WrapModesLab lab = new WrapModesLab();
        lab.setTextureFile(grid);
        BufferedImage image = Snapshots.render(gl, lab, Mode.REPEAT, SIZE, SIZE);
        BufferedImage plain = snapshot(gl, Mode.REPEAT);
        // s = 0 is the left edge of the middle tile (pixel column 64 or 63); a pixel inside a tile is untouched.
        assertNotEquals(plain.getRGB(TILE, 100), image.getRGB(TILE, 100), "line s = 0 at column " + TILE);
        assertEquals(plain.getRGB(TILE + 20, 100), image.getRGB(TILE + 20, 100), "no line inside the unit square");
        assertEquals(plain.getRGB(20, 20), image.getRGB(20, 20), "no line inside a wrapped tile");
    }

    @Test
    void theTextureIsUploadedOnceAndTheWrapIsSetOnlyWhenTheModeChanges(GlThread gl) {
        WrapModesLab lab = new WrapModesLab();
        lab.setTextureFile(grid);
        try (var run = OffscreenLab.open(gl, lab, Mode.REPEAT, 32, 32)) {
            run.draw(5);
            assertEquals(1, lab.counters().get(WrapModesLab.WRAP_PARAMETER_SETS), "wrap parameter sets after 5 frames of one mode");
            run.selectMode(Mode.CLAMP_TO_EDGE);
            run.draw(3);
            run.selectMode(Mode.REPEAT);
            run.draw(3);
            assertEquals(3, lab.counters().get(WrapModesLab.WRAP_PARAMETER_SETS), "wrap parameter sets after two mode changes");
            assertEquals(1, lab.counters().get(Counters.TEXTURE_UPLOADS), "texture uploads for 11 frames and two mode changes");
            assertEquals(11, lab.counters().get(Counters.DRAW_CALLS), "draw calls for 11 frames");
        }
    }
}
