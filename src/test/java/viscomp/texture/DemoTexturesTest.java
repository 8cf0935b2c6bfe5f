package viscomp.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.util.HashSet;
import java.util.Set;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.testing.Images;

/**
 * The generated textures are what the labs need (seamless, a detailed edge, normals of the right handedness),
 * and the files checked in under textures/ are what {@link DemoTextures} makes. The kit's content, not a
 * lab's step: instructor-only.
 */
@Tag("instructor")
class DemoTexturesTest {

    private static BufferedImage read(String name) throws IOException {
        return ImageIO.read(new File("textures", name));
    }

    private static int grey(BufferedImage image, int x, int y) {
        return image.getRaster().getNumBands() == 1 ? image.getRaster().getSample(x, y, 0) : Images.g(image.getRGB(x, y));
    }

    /**
     * How much the image jumps where it wraps round, against how much it changes between neighbours inside:
     * the mean |difference| between the last and the first column (or row), over the mean |difference| between
     * neighbouring columns (rows). About 1 for an image that tiles; a seam makes it large.
     */
    static double seamRatio(BufferedImage image, boolean columns) {
        int w = image.getWidth(), h = image.getHeight(), n = columns ? w : h, m = columns ? h : w;
        double inside = 0, seam = 0;
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < m; j++) {
                int a = columns ? grey(image, i, j) : grey(image, j, i);
                int next = columns ? grey(image, (i + 1) % n, j) : grey(image, j, (i + 1) % n);
                if (i == n - 1) seam += Math.abs(a - next);
                else inside += Math.abs(a - next);
            }
        }
        return (seam / m) / (inside / ((n - 1.0) * m));
    }

    @Test
    void theMipFloorsBricksTileWithoutASeamWhereTheOldBrickImageHadOne() throws IOException {
        BufferedImage bricks = read(DemoTextures.BRICKS_GREY);
        assertTrue(seamRatio(bricks, true) < 1.5 && seamRatio(bricks, false) < 1.5, "bricks_gray.png across its s seam "
                + seamRatio(bricks, true) + ", its t seam " + seamRatio(bricks, false) + " times the change between neighbours");
        // The image the floor had before: photographed in perspective, it does not tile (a V where copies meet).
        BufferedImage old = read("brick_gray.png");
        assertTrue(seamRatio(old, true) > 3, "brick_gray.png's s seam, against its inside: " + seamRatio(old, true));
    }

    @Test
    void theCheckedInTexturesWithoutTextAreExactlyWhatTheGeneratorMakes() throws IOException {
        Images.assertSimilar(DemoTextures.bricks(512, DemoTextures.FLOOR_COURSES, false), read(DemoTextures.BRICKS_GREY), 0, 0,
                "demo-textures-bricks-gray");
        Images.assertSimilar(DemoTextures.bricks(512, DemoTextures.WALL_COURSES, true), read(DemoTextures.BRICKS_SANDSTONE), 0, 0,
                "demo-textures-bricks-sandstone");
        Images.assertSimilar(DemoTextures.studsNormalMap(512, 8), read(DemoTextures.STUDS_NORMAL), 0, 0, "demo-textures-studs-normal");
    }

    @Test
    void theWrapCardsEdgeChangesColourAlongEverySideAndHasNoBorderOrange() throws IOException {
        BufferedImage card = read(DemoTextures.WRAP_CARD);
        int n = card.getWidth() - 1;
        int[][] edges = {{0, 0, 1, 0}, {0, n, 1, 0}, {0, 0, 0, 1}, {n, 0, 0, 1}}; // top, bottom, left, right: start and step
        for (int[] e : edges) {
            Set<Integer> colours = new HashSet<>();
            int changes = 0;
            for (int i = 0; i <= n; i++) {
                int rgb = card.getRGB(e[0] + i * e[2], e[1] + i * e[3]) & 0xffffff;
                if (i > 0 && rgb != (card.getRGB(e[0] + (i - 1) * e[2], e[1] + (i - 1) * e[3]) & 0xffffff)) changes++;
                colours.add(rgb);
                assertTrue(Images.channelDistance(rgb, 0xff8000) > 60, "edge texel " + i + " from (" + e[0] + ", " + e[1] + ") is "
                        + Images.hex(rgb) + ", too close to the clamp-to-border orange");
            }
            // Clamped to the edge, every stripe becomes a streak: at least a stripe every 64 texels, in several colours.
            assertTrue(changes >= 8 && colours.size() >= 5, "the edge from (" + e[0] + ", " + e[1] + ") changes colour " + changes
                    + " times in " + colours.size() + " colours");
        }
    }

    @Test
    void theStudsNormalMapIsUnitLengthAndPointsUpTheImageOnEachStudsUpperSide() {
        BufferedImage map = DemoTextures.studsNormalMap(512, 8);
        for (int y = 0; y < 512; y += 7) {
            for (int x = 0; x < 512; x += 7) {
                int rgb = map.getRGB(x, y);
                double nx = Images.r(rgb) / 127.5 - 1, ny = Images.g(rgb) / 127.5 - 1, nz = Images.b(rgb) / 127.5 - 1;
                assertEquals(1, Math.sqrt(nx * nx + ny * ny + nz * nz), 0.02, "length of the normal at texel (" + x + ", " + y + ")");
            }
        }
        // The first stud's centre is (32, 32); 12 texels above it (smaller y in the image) its slope faces up the image: green > 128.
        assertTrue(Images.g(map.getRGB(32, 20)) > 160, "above the stud's centre, green (+t): " + Images.hex(map.getRGB(32, 20)));
        assertTrue(Images.g(map.getRGB(32, 44)) < 96, "below it: " + Images.hex(map.getRGB(32, 44)));
        assertTrue(Images.r(map.getRGB(44, 32)) > 160, "right of it, red (+s): " + Images.hex(map.getRGB(44, 32)));
        Images.assertPixel(map, 0, 0, 0x8080ff, 1, "the flat plate between studs: (0, 0, 1)");
    }
}
