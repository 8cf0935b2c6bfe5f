package viscomp.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;
import java.time.Duration;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

import viscomp.gl.Counters;
import viscomp.gl.GlExtension;
import viscomp.gl.GlThread;
import viscomp.gl.Mesh;
import viscomp.gl.Snapshots;
import viscomp.grading.junit.Graded;
import viscomp.testing.Images;

@ExtendWith(GlExtension.class)
@Tag("displacement-mapping")
class DisplacementMappingLabTest {
    static final int SIZE = 192;

    @TempDir
    Path dir;

    private boolean[][] mask(GlThread gl, File height, float scale, DisplacementMappingLab.Mode mode) {
        DisplacementMappingLab lab = new DisplacementMappingLab();
        if (height != null) lab.setTextureFile(height);
        lab.setHeightScale(scale);
        lab.setMaskOnly(true);
        return Masks.of(Snapshots.render(gl, lab, mode, SIZE, SIZE));
    }

    /** Screen pixels (from the centre) of a point at height y and depth z (towards the camera) of the sphere's view. */
    private static double screenY(double y, double z) {
        double fov = BumpMappingLab.sphereFovY(1);
        return y / (BumpMappingLab.VIEW_DISTANCE - z) / Math.tan(fov / 2) * SIZE / 2;
    }

    /** The on-screen radius, in pixels, of a sphere of radius r centred in the bump and displacement labs' view. */
    private static double screenRadius(double r) {
        double fov = BumpMappingLab.sphereFovY(1);
        return Math.tan(Math.asin(r / BumpMappingLab.VIEW_DISTANCE)) / Math.tan(fov / 2) * SIZE / 2;
    }

    @Test
    @Graded(lab = "displacement-mapping", points = 2, hint = "Step 1: white moves the vertex out along its normal by half the height scale, black in by half")
    void aConstantHeightMovesTheWholeSilhouetteByHalfTheHeightScale(GlThread gl) {
        // position + normal * heightScale * (h - 0.5): white (h = 1) makes a sphere of radius 1 + scale / 2, black 1 - scale / 2.
        Object[][] cases = {{255, 0.08f, 1.04}, {0, 0.6f, 0.7}, {128, 0.6f, 1.0}};
        for (Object[] c : cases) {
            int grey = (Integer) c[0];
            float scale = (Float) c[1];
            double radius = (Double) c[2];
            boolean[][] m = mask(gl, Masks.grey(dir, "h" + grey + ".png", 64, 64, grey), scale, DisplacementMappingLab.Mode.DISPLACED);
            String what = "height " + grey + "/255, height scale " + scale + " (a sphere of radius " + radius + ")";
            assertEquals(2 * screenRadius(radius), Masks.rowCount(m, SIZE / 2), 2,
                    what + ": width of the outline across the middle row, in pixels");
            assertEquals(2 * screenRadius(radius), Masks.columnCount(m, SIZE / 2), 2,
                    what + ": height of the outline down the middle column");
        }
    }

    @Test
    @Graded(lab = "displacement-mapping", points = 2, hint = "Step 1: the vertex moves along its own normal by the height at its texture coordinates")
    void heightsRisingNorthwardRaiseTheTopOfTheOutlineAndPullInItsBottom(GlThread gl) {
        int texels = 64;
        float scale = 0.12f;
        File ramp = Masks.verticalRamp(dir, "ramp.png", texels, texels);
        boolean[][] m = mask(gl, ramp, scale, DisplacementMappingLab.Mode.DISPLACED);
        // The outline's top and bottom: the highest and lowest a point of the front or back meridian appears,
        // r(theta) = 1 + scale * (h(t) - 0.5) with t = theta / pi + 1/2 and h the ramp as GL_LINEAR reads it.
        double top = -1e9, bottom = 1e9;
        for (int i = 0; i <= 20000; i++) {
            double theta = -Math.PI / 2 + Math.PI * i / 20000;
            double r = 1 + scale * (rampHeight(theta / Math.PI + 0.5, texels) - 0.5);
            for (int side : new int[] {1, -1}) {
                double y = screenY(r * Math.sin(theta), side * r * Math.cos(theta));
                top = Math.max(top, y);
                bottom = Math.min(bottom, y);
            }
        }
        double expectedTopRow = SIZE / 2.0 - top, expectedBottomRow = SIZE / 2.0 - bottom;
        assertEquals(expectedTopRow, Masks.topRow(m), 1.5,
                "the outline's top row (the plain sphere's is " + (SIZE / 2.0 - screenRadius(1)) + ")");
        assertEquals(expectedBottomRow, Masks.bottomRow(m) + 1, 1.5, "the row below the outline's bottom (the plain sphere's is "
                + (SIZE / 2.0 + screenRadius(1)) + ")");
    }

    /** The vertical ramp's height at t as a GL_LINEAR lookup reads it: texel j (from the bottom) is j / (n - 1), t repeating. */
    private static double rampHeight(double t, int n) {
        double u = t * n - 0.5;
        int j0 = (int) Math.floor(u);
        double f = u - j0;
        double h0 = Math.round(255.0 * Math.floorMod(j0, n) / (n - 1)) / 255.0;
        double h1 = Math.round(255.0 * Math.floorMod(j0 + 1, n) / (n - 1)) / 255.0;
        return h0 + f * (h1 - h0);
    }

    @Test
    @Graded(lab = "displacement-mapping", points = 2, hint = "Step 1: displacement moves the surface, so the outline beside the bump-mapped sphere must change")
    void besideTheBumpMappedSphereOnlyTheDisplacedOutlineChanges(GlThread gl) {
        boolean[][] both = mask(gl, null, DisplacementMappingLab.DEFAULT_HEIGHT_SCALE, DisplacementMappingLab.Mode.SIDE_BY_SIDE);
        int half = SIZE / 2;
        boolean[][] bump = Masks.columns(both, 0, half), displaced = Masks.columns(both, half, half);
        // The bump-mapped sphere keeps the unit sphere's outline: a disc of the analytic radius.
        double radius = Math.tan(Math.asin(1 / BumpMappingLab.VIEW_DISTANCE)) / Math.tan(BumpMappingLab.sphereFovY(0.5f) / 2) * SIZE / 2;
        assertEquals(2 * radius, Masks.rowCount(bump, SIZE / 2), 2, "the bump-mapped sphere's width across the middle row");
        // A ray grazing the displaced sphere meets the highest stone near the rim, so the outline is pushed out
        // wherever the stones stand higher than mid grey, and is no longer a circle.
        int outside = 0;
        for (int y = 0; y < SIZE; y++) for (int x = 0; x < half; x++) if (displaced[y][x] && !bump[y][x]) outside++;
        int area = Masks.count(bump);
        if (outside < area / 100) Images.writeFailure("displacement-side-by-side", Masks.toImage(bump), Masks.toImage(displaced), null);
        assertTrue(outside > area / 100, "the gravel's stones push the displaced outline out: only " + outside
                + " pixels lie outside the bump-mapped sphere's disc of " + area);
        int widest = 0, narrowest = SIZE;
        for (int y = SIZE / 2 - 20; y <= SIZE / 2 + 20; y++) {
            widest = Math.max(widest, Masks.rowCount(displaced, y) - Masks.rowCount(bump, y));
            narrowest = Math.min(narrowest, Masks.rowCount(displaced, y) - Masks.rowCount(bump, y));
        }
        assertTrue(widest - narrowest >= 3, "the displaced outline is bumpy, not a bigger circle: near the equator it is "
                + narrowest + " to " + widest + " pixels wider than the bump-mapped one");
    }

    @Test
    void theHeightMapAndTheMeshesAreUploadedOnceHoweverManyFramesAreDrawn(GlThread gl) {
        DisplacementMappingLab lab = new DisplacementMappingLab();
        Snapshots.render(gl, lab, DisplacementMappingLab.Mode.SIDE_BY_SIDE, 64, 64, 5, Duration.ofSeconds(30));
        assertEquals(1, lab.counters().get(Counters.TEXTURE_UPLOADS), "height map uploads for 5 frames");
        assertEquals(1, lab.counters().get(Counters.MIP_GENERATIONS), "MIP generations for 5 frames");
        assertEquals(3, lab.counters().get(Mesh.MESH_UPLOADS), "fine sphere, coarse sphere and grid, each once");
        assertEquals(10, lab.counters().get(Counters.DRAW_CALLS), "draw calls: two spheres a frame");
    }

    @Test
    void theCoarseSphereFacetsWithTheFineSpheresHeightsAndLooksUndisplacedWithItsOwnAveragedLevel(GlThread gl) {
        // Against the same 48 x 24 sphere under a mid-grey map (no displacement): how many pixels the heights change.
        DisplacementMappingLab flat = new DisplacementMappingLab();
        flat.setTextureFile(Masks.grey(dir, "flat.png", 64, 64, 128));
        BufferedImage undisplaced = Snapshots.render(gl, flat, DisplacementMappingLab.Mode.COARSE, SIZE, SIZE);
        BufferedImage faceted = Snapshots.render(gl, new DisplacementMappingLab(), DisplacementMappingLab.Mode.COARSE, SIZE, SIZE);
        DisplacementMappingLab averagedLab = new DisplacementMappingLab();
        averagedLab.setCoarseAveraged(true);
        BufferedImage averaged = Snapshots.render(gl, averagedLab, DisplacementMappingLab.Mode.COARSE, SIZE, SIZE);
        int facetedChanged = changed(undisplaced, faceted, 8), averagedChanged = changed(undisplaced, averaged, 8);
        int sphere = (int) (Math.PI * screenRadius(1) * screenRadius(1));
        // Measured on llvmpipe: 11989 and 2050 of about 23650 pixels.
        if (facetedChanged < sphere / 3) Images.writeFailure("displacement-coarse", undisplaced, faceted, null);
        assertTrue(facetedChanged > sphere / 3, "the fine sphere's heights on the coarse sphere change " + facetedChanged
                + " of its about " + sphere + " pixels by more than 8/255: it should facet visibly");
        assertTrue(averagedChanged * 4 < facetedChanged, "heights averaged to the coarse spacing change " + averagedChanged
                + " pixels, the fine heights " + facetedChanged + ": averaging should flatten the stones out");
    }

    private static int changed(BufferedImage a, BufferedImage b, int threshold) {
        int n = 0;
        for (int y = 0; y < a.getHeight(); y++)
            for (int x = 0; x < a.getWidth(); x++) if (Images.channelDistance(a.getRGB(x, y), b.getRGB(x, y)) > threshold) n++;
        return n;
    }

    @Test
    void theBumpScaleBesideTheDisplacementMatchesItsSlopes() {

        // A height step of heightScale over one texel's arc (pi / width of the unit sphere) is a slope of
        // heightScale * width / pi texel widths.
        assertEquals(0.16 * 512 / Math.PI, DisplacementMappingLab.matchingBumpScale(0.16f, 512), 1e-3);
    }

    @Test
    void theStubbedStepStillCompilesAndShowsThePlaceholder(GlThread gl) {
        assertEquals(1, ShaderStubs.regions("displacement-mapping", "displaced.vert"), "solution regions in displaced.vert");
        BufferedImage image = ShaderStubs.withStub(dir, "displacement-mapping", "displaced.vert", 0,
                () -> Snapshots.render(gl, new DisplacementMappingLab(), DisplacementMappingLab.Mode.DISPLACED, SIZE, SIZE));
        Images.assertPixel(image, SIZE / 2, SIZE / 2, ShaderStubs.MAGENTA, 0, "step 1 stubbed: the sphere's centre");
    }
}
