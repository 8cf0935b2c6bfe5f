package viscomp.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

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
@Tag("bump-mapping")
class BumpMappingLabTest {
    static final int SIZE = 192;
    /** Column c and column MIRROR - c are mirror images across the meridian facing the viewer (x = 0). */
    static final int MIRROR = SIZE - 1;
    static final float[] FROM_ABOVE = {0, 0.6f, 0.8f};
    static final float[] FROM_BELOW = {0, -0.6f, 0.8f};

    @TempDir
    Path dir;

    private BufferedImage render(GlThread gl, BumpMappingLab lab, BumpMappingLab.Mode mode) {
        return Snapshots.render(gl, lab, mode, SIZE, SIZE);
    }

    /** A lab with a mid-grey colour map (brightness is lighting alone, and nothing saturates), the given height map and light. */
    private BumpMappingLab greyLab(File height, float[] light) {
        BumpMappingLab lab = new BumpMappingLab();
        lab.setColourMapFile(Masks.colour(dir, "grey.png", 64, 64, 0x808080));
        if (height != null) lab.setTextureFile(height);
        lab.setLightDirection(light[0], light[1], light[2]);
        return lab;
    }

    private static int grey(BufferedImage image, int x, int y) {
        return Images.g(image.getRGB(x, y));
    }

    @Test
    @Graded(lab = "bump-mapping", points = 2, hint = "Steps 1 and 2: a flat height map has zero partial derivatives, so the normal must stay the sphere's own")
    void aFlatHeightMapLeavesTheBumpySphereLitExactlyAsThePlainOne(GlThread gl) {
        File flat = Masks.grey(dir, "flat.png", 64, 64, 128);
        BumpMappingLab plain = new BumpMappingLab();
        plain.setTextureFile(flat);
        BumpMappingLab bumpy = new BumpMappingLab();
        bumpy.setTextureFile(flat);
        BufferedImage expected = render(gl, plain, BumpMappingLab.Mode.TEXTURED);
        BufferedImage actual = render(gl, bumpy, BumpMappingLab.Mode.BUMPY_SPHERE);
        Images.assertSimilar(expected, actual, 2, 0, "bump-mapping-flat-height");

        // And the real gravel heights do change the lighting (else the check above proves nothing).
        BufferedImage gravel = render(gl, new BumpMappingLab(), BumpMappingLab.Mode.BUMPY_SPHERE);
        int changed = 0;
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) if (Images.channelDistance(expected.getRGB(x, y), gravel.getRGB(x, y)) > 12) changed++;
        }
        assertTrue(changed > SIZE * SIZE / 8,
                "the gravel height map changes the lighting of the bumpy sphere: only " + changed + " pixels changed by more than 12/255");
    }

    @Test
    @Graded(lab = "bump-mapping", points = 2, hint = "Step 2: the normal tilts away from the way the height grows (downhill), on both halves of the sphere")
    void heightsRisingNorthwardTiltTheNormalSouthSoALightFromAboveDimsAndOneFromBelowBrightens(GlThread gl) {
        File ramp = Masks.verticalRamp(dir, "ramp.png", 64, 64);
        int[] columns = {50, 80, MIRROR - 80, MIRROR - 50}; // both mirrored halves, away from the mirror line
        int row = SIZE / 2; // the equator
        for (float[] light : new float[][] {FROM_ABOVE, FROM_BELOW}) {
            BufferedImage flat = render(gl, greyLab(null, light), BumpMappingLab.Mode.TEXTURED);
            BufferedImage bumpy = render(gl, greyLab(ramp, light), BumpMappingLab.Mode.BUMPY_SPHERE);
            for (int x : columns) {
                int f = grey(flat, x, row), b = grey(bumpy, x, row);
                String where = "pixel (" + x + ", " + row + ") lit from " + (light == FROM_ABOVE ? "above" : "below")
                        + ": the plain sphere is " + f + ", the bumpy one " + b + " (" + Images.hex(bumpy.getRGB(x, row)) + ")";
                if (light == FROM_ABOVE) assertTrue(b < f - 8, "a southward-tilted normal turns away from a light above: " + where);
                else assertTrue(b > f + 8, "a southward-tilted normal turns towards a light below: " + where);
            }
        }
    }

    @Test
    @Graded(lab = "bump-mapping", points = 1, hint = "Step 3: a texel's colour (0..1 a channel) is not yet a direction: the untilted normal (0, 0, 1) is stored as the"
            + " colour (128, 128, 255)")
    void aFlatNormalMapLeavesTheSphereLitAsThePlainOne(GlThread gl) {
        // Every texel holds the untilted normal (0, 0, 1), stored as the colour (128, 128, 255).
        File flatNormals = Masks.colour(dir, "flat-normals.png", 64, 64, 128 << 16 | 128 << 8 | 255);
        BufferedImage expected = render(gl, greyLab(null, FROM_ABOVE), BumpMappingLab.Mode.TEXTURED);
        BumpMappingLab lab = greyLab(null, FROM_ABOVE);
        lab.setNormalMapFile(flatNormals);
        // 128/255 is not exactly half, so the decoded normal leans 0.2 degrees: allow 3/255.
        Images.assertSimilar(expected, render(gl, lab, BumpMappingLab.Mode.NORMAL_MAP), 3, 0, "bump-mapping-flat-normal-map");
    }

    @Test
    @Graded(lab = "bump-mapping", points = 2, hint = "Steps 1 and 3: B = w * cross(N, T); the normal map's colour is a direction in (T, B, N)")
    void aNormalMapTiltedNorthLightsBothMirroredHalvesAlikeOnlyWithTheHandedness(GlThread gl) {
        // Every texel says: tilted 30 degrees towards +t (north). (0, 0.5, 0.866) as a colour is (128, 191, 238).
        File north = Masks.colour(dir, "north.png", 64, 64, 128 << 16 | 191 << 8 | 238);
        BufferedImage flat = render(gl, greyLab(null, FROM_ABOVE), BumpMappingLab.Mode.TEXTURED);
        BumpMappingLab withW = greyLab(null, FROM_ABOVE);
        withW.setNormalMapFile(north);
        BufferedImage used = render(gl, withW, BumpMappingLab.Mode.NORMAL_MAP);
        BumpMappingLab withoutW = greyLab(null, FROM_ABOVE);
        withoutW.setNormalMapFile(north);
        withoutW.setHandedness(BumpMappingLab.Handedness.IGNORED);
        BufferedImage ignored = render(gl, withoutW, BumpMappingLab.Mode.NORMAL_MAP);
        for (int y : new int[] {SIZE / 2, 120, 140}) { // at and below the equator, where north turns towards the light
            for (int x : new int[] {40, 60, 80}) {
                int left = grey(used, x, y), right = grey(used, MIRROR - x, y), plain = grey(flat, x, y);
                String where = " at (" + x + ", " + y + ") and its mirror image (" + (MIRROR - x) + ", " + y + ")";
                assertTrue(Math.abs(left - right) <= 3, "with w the mirrored halves are lit alike: " + left + " and " + right + where);
                assertTrue(left > plain + 8, "a normal tilted north faces a light from above more than the sphere's own: "
                        + left + " against " + plain + where);
                int ignoredLeft = grey(ignored, x, y), ignoredRight = grey(ignored, MIRROR - x, y);
                assertTrue(ignoredRight < ignoredLeft - 8, "ignoring w tilts the mirrored right half south, away from the light: left "
                        + ignoredLeft + ", right " + ignoredRight + where);
            }
        }
    }

    @Test
    void theBumpySpheresSilhouetteIsThePlainSpheres(GlThread gl) {
        boolean[][] plain = null;
        for (BumpMappingLab.Mode mode : new BumpMappingLab.Mode[] {BumpMappingLab.Mode.TEXTURED, BumpMappingLab.Mode.BUMPY_SPHERE,
                BumpMappingLab.Mode.NORMAL_MAP}) {
            BumpMappingLab lab = new BumpMappingLab();
            lab.setMaskOnly(true);
            lab.setBumpScale(40); // steep bumps: still no change of shape
            boolean[][] mask = Masks.of(render(gl, lab, mode));
            if (plain == null) {
                plain = mask;
                // The unit sphere at distance D subtends asin(1 / D); on screen that is tan(asin(1 / D)) / tan(fov / 2) of half the height.
                double fov = BumpMappingLab.sphereFovY(1);
                double radius = Math.tan(Math.asin(1 / BumpMappingLab.VIEW_DISTANCE)) / Math.tan(fov / 2) * SIZE / 2;
                assertEquals(2 * radius, Masks.rowCount(mask, SIZE / 2), 2, "the plain sphere's width across the middle row, in pixels");
                assertEquals(2 * radius, Masks.columnCount(mask, SIZE / 2), 2, "the plain sphere's height down the middle column");
            } else {
                int differ = Masks.differences(plain, mask);
                if (differ != 0)
                    Images.writeFailure("bump-mapping-silhouette-" + mode.id(), Masks.toImage(plain), Masks.toImage(mask),
                            null);
                assertEquals(0, differ, mode.id() + ": pixels whose coverage differs from the plain sphere's");
            }
        }
        BumpMappingLab sideBySide = new BumpMappingLab();
        sideBySide.setMaskOnly(true);
        boolean[][] both = Masks.of(render(gl, sideBySide, BumpMappingLab.Mode.SILHOUETTE));
        assertEquals(0, Masks.differences(Masks.columns(both, 0, SIZE / 2), Masks.columns(both, SIZE / 2, SIZE / 2)),
                "silhouette mode: pixels covered on one side and not on the other");
        assertTrue(Masks.count(both) > SIZE * SIZE / 4, "silhouette mode covers both spheres");
    }

    @Test
    void theBumpMapModeShowsTheHeightMapAsGrey(GlThread gl) {
        BumpMappingLab lab = new BumpMappingLab();
        lab.setTextureFile(Masks.grey(dir, "grey200.png", 64, 64, 200));
        BufferedImage image = render(gl, lab, BumpMappingLab.Mode.BUMP_MAP);
        // One red channel swizzled to (r, r, r, 1): grey, not red.
        Images.assertPixel(image, SIZE / 3, SIZE / 2, 0xc8c8c8, 1, "the height map (200) shown on the sphere");
    }

    @Test
    void theMapsAndTheSphereAreUploadedOnceHoweverManyFramesAreDrawn(GlThread gl) {
        BumpMappingLab lab = new BumpMappingLab();
        Snapshots.render(gl, lab, BumpMappingLab.Mode.SILHOUETTE, 64, 64, 5, Duration.ofSeconds(30));
        assertEquals(3, lab.counters().get(Counters.TEXTURE_UPLOADS), "colour, height and normal map uploads for 5 frames");
        assertEquals(3, lab.counters().get(Counters.MIP_GENERATIONS), "MIP generations for 5 frames");
        assertEquals(1, lab.counters().get(Mesh.MESH_UPLOADS), "sphere uploads");
        assertEquals(10, lab.counters().get(Counters.DRAW_CALLS), "draw calls: two spheres a frame");
    }

    @Test
    void aModeSetsItsHandednessAndTheKeyOverridesItUntilTheModeChanges(GlThread gl) {
        BumpMappingLab lab = new BumpMappingLab();
        lab.selectMode(BumpMappingLab.Mode.IGNORED_HANDEDNESS);
        assertEquals(BumpMappingLab.Handedness.IGNORED, lab.handedness());
        lab.keys().stream().filter(k -> k.key() == 'w').findFirst().orElseThrow().action().run();
        assertEquals(BumpMappingLab.Handedness.FROM_TANGENT_W, lab.handedness(), "after W");
        Snapshots.render(gl, lab, BumpMappingLab.Mode.IGNORED_HANDEDNESS, 32, 32);
        assertEquals(BumpMappingLab.Handedness.FROM_TANGENT_W, lab.handedness(), "the override survives the first frame");
    }

    /** The student's version of sphere.frag: each step stubbed on its own still compiles and shows magenta. */
    @Test
    void eachStubbedStepStillCompilesAndShowsThePlaceholder(GlThread gl) {
        int regions = ShaderStubs.regions("bump-mapping", "sphere.frag");
        assertEquals(3, regions, "solution regions in sphere.frag");
        BumpMappingLab.Mode[][] affected = {
                {BumpMappingLab.Mode.BUMPY_SPHERE, BumpMappingLab.Mode.NORMAL_MAP}, // step 1: the tangent frame
                {BumpMappingLab.Mode.BUMPY_SPHERE}, // step 2: the bump normal
                {BumpMappingLab.Mode.NORMAL_MAP}}; // step 3: the normal map
        for (int r = 0; r < regions; r++) {
            for (BumpMappingLab.Mode mode : affected[r]) {
                int step = r + 1;
                BufferedImage image = ShaderStubs.withStub(dir.resolve("stub" + r), "bump-mapping", "sphere.frag", r,
                        () -> render(gl, new BumpMappingLab(), mode));
                int centre = image.getRGB(SIZE / 3, SIZE / 2) & 0xffffff;
                if (centre != ShaderStubs.MAGENTA)
                    fail("step " + step + " stubbed, mode " + mode.id() + ": expected magenta but saw "
                            + Images.hex(centre));
            }
        }
    }
}
