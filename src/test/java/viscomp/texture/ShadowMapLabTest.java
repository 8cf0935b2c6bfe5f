package viscomp.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.time.Duration;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

import viscomp.gl.Counters;
import viscomp.gl.Frame;
import viscomp.gl.GlExtension;
import viscomp.gl.GlThread;
import viscomp.gl.RenderTarget;
import viscomp.gl.Snapshots;
import viscomp.grading.junit.Graded;
import viscomp.raytrace.math.Vec3;
import viscomp.testing.Images;
import viscomp.texture.ExactShadows.Seen;

@ExtendWith(GlExtension.class)
@Tag("shadow-map")
class ShadowMapLabTest {
    static final int SIZE = 256;
    /** The exact shadows of the lab's scene, computed by casting rays (once for the class). */
    static ExactShadows.Picture exact;

    @TempDir
    Path dir;

    @BeforeAll
    static void castTheExactShadows() {
        exact = ExactShadows.picture(ShadowMapScene.standard(), SIZE, SIZE);
    }

    /** The shadow mask (white lit, black shadowed) with the given settings; two frames, so the cached shadow pass is used too. */
    private static BufferedImage mask(GlThread gl, int resolution, float bias, boolean pcf) {
        ShadowMapLab lab = new ShadowMapLab();
        lab.setResolution(resolution);
        lab.setBias(bias);
        lab.setPcf(pcf);
        return Snapshots.render(gl, lab, ShadowMapLab.Mode.SHADOW_MASK, SIZE, SIZE, 2, Duration.ofMinutes(1));
    }

    private static int grey(BufferedImage image, int x, int y) {
        return Images.g(image.getRGB(x, y));
    }

    /** Floor pixels at least {@code margin} pixels from any edge (of a shadow or of an object) whose expected state is {@code state}. */
    private interface FloorPixel {
        void accept(int x, int y);
    }

    private static void forFloor(Seen state, int margin, FloorPixel body) {
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                if (exact.seen()[y][x] == state && exact.interior(x, y, margin)) body.accept(x, y);
            }
        }
    }

    @Test
    @Graded(lab = "shadow-map", points = 3, hint = "Step 2: in shadow when the point is farther from the light than the shadow buffer's value (plus the bias)")
    void theShadowsOnTheFloorLieWhereTheGeometrySaysTheyMust(GlThread gl) {
        ShadowMapLab.Settings s = ShadowMapLab.DEFAULT_SETTINGS;
        BufferedImage image = mask(gl, s.resolution(), s.bias(), s.pcf());
        int[] counts = new int[4]; // lit compared, lit wrong, shadowed compared, shadowed wrong
        StringBuilder firstWrong = new StringBuilder();
        for (Seen state : new Seen[] {Seen.FLOOR_LIT, Seen.FLOOR_SHADOWED}) {
            int expected = state == Seen.FLOOR_LIT ? 0xffffff : 0x000000;
            int k = state == Seen.FLOOR_LIT ? 0 : 2;
            forFloor(state, 1, (x, y) -> {
                counts[k]++;
                int seen = image.getRGB(x, y) & 0xffffff;
                if (Images.channelDistance(seen, expected) > 8) {
                    counts[k + 1]++;
                    if (firstWrong.length() == 0)
                        firstWrong.append("(").append(x).append(", ").append(y).append(") should be ")
                                .append(state).append(" but is ").append(Images.hex(seen));
                }
            });
        }
        if (counts[1] + counts[3] > 0) Images.writeFailure("shadow-map-exact", null, image, null);
        assertTrue(counts[2] > 3000, "the scene's shadows cover " + counts[2] + " floor pixels away from edges (the test needs many)");
        int allowed = (counts[0] + counts[2]) / 1000;
        assertTrue(counts[1] + counts[3] <= allowed,
                "floor pixels (more than a pixel from any edge) whose shadow test disagrees with the exact shadow: "
                        + counts[1] + " of " + counts[0] + " lit ones, " + counts[3] + " of " + counts[2] + " shadowed ones (allowed "
                        + allowed
                        + "); first " + firstWrong);
        // Every occluder casts its own shadow: the box, the thin wall and the sphere.
        for (int bit = 0; bit < 3; bit++) {
            int only = 1 << bit, n = 0;
            for (int y = 0; y < SIZE; y++) for (int x = 0; x < SIZE; x++) if (exact.blockers()[y][x] == only && grey(image, x, y) < 20) n++;
            assertTrue(n > 100, "occluder " + bit + " shadows " + n + " floor pixels on its own");
        }
        Images.assertPixel(image, SIZE / 2, 2, ShadowMapLab.MASK_BACKGROUND, 0, "no surface at the top of the picture");
    }

    @Test
    @Graded(lab = "shadow-map", points = 2, hint = "Step 2: the bias: a point counts as shadowed only when it lies more than bias behind the shadow buffer")
    void withoutBiasTheLitFloorShadowsItselfAndTheDefaultBiasStopsThat(GlThread gl) {
        int[] acne = new int[3]; // lit floor pixels, shadowed at bias 0, shadowed at the default bias
        BufferedImage zero = mask(gl, 1024, 0, false);
        BufferedImage usual = mask(gl, 1024, ShadowMapLab.DEFAULT_SETTINGS.bias(), false);
        forFloor(Seen.FLOOR_LIT, 1, (x, y) -> {
            acne[0]++;
            if (grey(zero, x, y) < 128) acne[1]++;
            if (grey(usual, x, y) < 128) acne[2]++;
        });
        assertTrue(acne[1] > acne[0] / 10,
                "shadow acne at bias 0: only " + acne[1] + " of " + acne[0] + " lit floor pixels shadow themselves");
        assertTrue(acne[2] <= acne[0] / 1000, "at bias " + ShadowMapLab.DEFAULT_SETTINGS.bias() + " still " + acne[2] + " of " + acne[0]
                + " lit floor pixels are shadowed");
    }

    @Test
    @Graded(lab = "shadow-map", points = 1, hint = "Step 2: the bias is a distance along L, in world units: compare lengthOfL - bias with the shadow buffer")
    void aLargeBiasLetsTheThinWallsShadowComeLooseFromItsFoot(GlThread gl) {
        int wall = 1 << 1; // the second box: 0.1 thick
        int[] counts = new int[3]; // wall-only shadow pixels, lit at bias 0.5, lit at the default bias
        BufferedImage large = mask(gl, 1024, 0.5f, false);
        BufferedImage usual = mask(gl, 1024, ShadowMapLab.DEFAULT_SETTINGS.bias(), false);
        forFloor(Seen.FLOOR_SHADOWED, 1, (x, y) -> {
            if (exact.blockers()[y][x] != wall) return;
            counts[0]++;
            if (grey(large, x, y) > 128) counts[1]++;
            if (grey(usual, x, y) > 128) counts[2]++;
        });
        assertTrue(counts[0] > 100, "the wall shadows " + counts[0] + " floor pixels");
        // Near its foot the floor is less than 0.5 behind the wall: peter panning lights it.
        assertTrue(counts[1] > counts[0] / 10,
                "peter panning at bias 0.5: only " + counts[1] + " of the wall's " + counts[0] + " shadow pixels are lit");
        assertTrue(counts[2] <= counts[0] / 100,
                "at the default bias " + counts[2] + " of the wall's " + counts[0] + " shadow pixels are lit");
    }

    @Test
    @Graded(lab = "shadow-map", points = 2, hint = "Step 3: average the 0-or-1 results of the test at the 3 x 3 texels around the point")
    void percentageCloserFilteringGivesPartShadowsOnlyAlongShadowEdges(GlThread gl) {
        ShadowMapLab.Settings pcf = ShadowMapLab.Mode.PCF.settings();
        BufferedImage filtered = mask(gl, pcf.resolution(), pcf.bias(), true);
        BufferedImage hard = mask(gl, pcf.resolution(), pcf.bias(), false);
        int[] counts = new int[4]; // part-shadowed floor pixels with PCF, of which far from an edge, part-shadowed without PCF,
                                   // and PCF pixels that are not one of the averages k/9 of nine tests
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                Seen s = exact.seen()[y][x];
                if (s != Seen.FLOOR_LIT && s != Seen.FLOOR_SHADOWED) continue;
                int g = grey(filtered, x, y);
                if (g > 20 && g < 235) {
                    counts[0]++;
                    if (exact.interior(x, y, 3)) counts[1]++;
                    if (Math.abs(g - Math.round(g * 9 / 255.0) * 255 / 9.0) > 2) counts[3]++;
                }
                int h = grey(hard, x, y);
                if (h > 20 && h < 235) counts[2]++;
            }
        }
        assertTrue(counts[0] > 100, "PCF gives part shadows along the shadow edges: only " + counts[0]
                + " floor pixels between black and white");
        assertTrue(counts[1] <= counts[0] / 50,
                counts[1] + " of the " + counts[0] + " part-shadowed pixels lie more than 3 pixels from any shadow edge");
        assertEquals(0, counts[2], "without PCF the test gives only 0 or 1: floor pixels between black and white");
        assertTrue(counts[3] <= counts[0] / 100,
                counts[3] + " of the " + counts[0] + " part-shadowed pixels are not one of 1/9, 2/9, ..., 8/9"
                        + " of white (within 2/255): the average of the 3 x 3 tests is their sum over 9");
    }

    @Test
    void theShadowPassIsDrawnAgainOnlyWhenTheLightOrTheGeometryMoved(GlThread gl) {
        long[][] seen = gl.call(g -> {
            RenderTarget target = RenderTarget.create(g, 64, 64);
            ShadowMapLab lab = new ShadowMapLab();
            long[][] at = new long[7][];
            int[] frame = {0};
            Runnable draw = () -> lab.display(g, new Frame(64, 64, target.framebuffer(), 0, frame[0]++));
            lab.init(g);
            try {
                for (int i = 0; i < 3; i++) draw.run();
                at[0] = snapshot(lab);
                lab.setBias(0.1f); // the shading pass reads the bias: no new shadow pass
                lab.setPcf(true);
                draw.run();
                draw.run();
                at[1] = snapshot(lab);
                lab.setScene(lab.scene().withLightTurned(15));
                draw.run();
                draw.run();
                at[2] = snapshot(lab);
                ShadowMapScene.Ball ball = lab.scene().spheres().get(0);
                lab.setScene(lab.scene().withSphere(0, new ShadowMapScene.Ball(ball.centre().plus(new Vec3(0, 0.3, 0)), ball.radius())));
                draw.run();
                at[3] = snapshot(lab);
                lab.setScene(lab.scene().withSphere(0, lab.scene().spheres().get(0))); // an equal scene: nothing moved
                draw.run();
                at[4] = snapshot(lab);
                lab.setResolution(512);
                draw.run();
                at[5] = snapshot(lab);
                lab.selectMode(ShadowMapLab.Mode.LIGHT_DEPTH); // same scene; back to the mode's 2048
                draw.run();
                draw.run();
                at[6] = snapshot(lab);
            } finally {
                lab.dispose(g);
                target.delete(g);
            }
            return at;
        }, Duration.ofMinutes(1));
        String[] after = {"3 frames", "bias and PCF changed", "the light moved", "the sphere moved", "an equal scene set",
                "the resolution changed", "a mode with another resolution"};
        long[] passes = {1, 1, 2, 3, 3, 4, 5}, allocations = {1, 1, 1, 1, 1, 2, 3}, drawn = {4, 6, 9, 11, 12, 14, 17};
        for (int i = 0; i < after.length; i++) {
            assertEquals(passes[i], seen[i][0], "shadow passes after " + after[i]);
            assertEquals(allocations[i], seen[i][1], "shadow maps allocated after " + after[i]);
            assertEquals(drawn[i], seen[i][2], "passes drawn (shadow and camera) after " + after[i]);
        }
    }

    private static long[] snapshot(ShadowMapLab lab) {
        Counters c = lab.counters();
        return new long[] {c.get(ShadowMapLab.SHADOW_PASSES), c.get(ShadowMapLab.SHADOW_MAP_ALLOCATIONS), c.get(Counters.PASSES_DRAWN)};
    }

    @Test
    void aFrameFromTheCachedShadowMapEqualsTheFirstFrame(GlThread gl) {
        // The first frame draws the shadow pass into its own framebuffer and must come back to the snapshot's target.
        BufferedImage first = Snapshots.render(gl, new ShadowMapLab(), ShadowMapLab.Mode.SHADOWED, 128, 128, 1, Duration.ofMinutes(1));
        BufferedImage third = Snapshots.render(gl, new ShadowMapLab(), ShadowMapLab.Mode.SHADOWED, 128, 128, 3, Duration.ofMinutes(1));
        Images.assertSimilar(first, third, 0, 0, "shadow-map-cached");
        assertTrue(Images.channelDistance(first.getRGB(64, 100), 0) > 40, "the first frame shows the scene, not black");
    }

    @Test
    void theLightDepthModeShowsTheLengthOfLToTheSurfaceTheLightLooksAt(GlThread gl) {
        ShadowMapScene scene = ShadowMapScene.standard();
        BufferedImage image = Snapshots.render(gl, new ShadowMapLab(), ShadowMapLab.Mode.LIGHT_DEPTH, 128, 128);
        // The centre of the light's view is its target, on the floor: the length of L there is |target - light|,
        // shown between white (that length - 3) and black (that length + 4): 4/7 of full grey.
        Images.assertPixel(image, 64, 64, 0x929292, 2, "the shadow buffer at the light's target, "
                + scene.light().target().minus(scene.light().position()).length() + " from the light");
    }

    @Test
    void modesSetResolutionBiasAndFilteringAndKeysChangeThemUntilTheModeChanges() {
        ShadowMapLab lab = new ShadowMapLab();
        assertEquals(ShadowMapLab.DEFAULT_SETTINGS, lab.settings());
        lab.selectMode(ShadowMapLab.Mode.NO_BIAS.id());
        assertEquals(0f, lab.settings().bias(), "no-bias mode");
        lab.selectMode(ShadowMapLab.Mode.LARGE_BIAS.id());
        assertTrue(lab.settings().bias() >= 0.5f, "large-bias mode: " + lab.settings().bias());
        lab.selectMode(ShadowMapLab.Mode.LOW_RESOLUTION.id());
        assertEquals(256, lab.settings().resolution());
        lab.keys().stream().filter(k -> k.key() == 'r').findFirst().orElseThrow().action().run();
        assertEquals(512, lab.settings().resolution(), "after R");
        lab.keys().stream().filter(k -> k.key() == 'b').findFirst().orElseThrow().action().run();
        assertEquals(0.16f, lab.settings().bias(), 1e-6, "after B (bias x 2)");
        lab.keys().stream().filter(k -> k.key() == 'f').findFirst().orElseThrow().action().run();
        assertTrue(lab.settings().pcf(), "after F");
        assertThrows(IllegalArgumentException.class, () -> lab.setBias(-1));
        assertThrows(IllegalArgumentException.class, () -> lab.setResolution(3));
        assertTrue(lab.keys().size() >= 5, "bias up/down, resolution, PCF, light, geometry keys");
    }

    @Test
    void eachStubbedStepStillCompilesAndShowsThePlaceholder(GlThread gl) {
        assertEquals(2, ShaderStubs.regions("shadow-map", "shade.frag"), "solution regions in shade.frag");
        ShadowMapLab.Mode[] affected = {ShadowMapLab.Mode.SHADOWED, ShadowMapLab.Mode.PCF};
        for (int r = 0; r < 2; r++) {
            ShadowMapLab.Mode mode = affected[r];
            BufferedImage image = ShaderStubs.withStub(dir.resolve("stub" + r), "shadow-map", "shade.frag", r,
                    () -> Snapshots.render(gl, new ShadowMapLab(), mode, 64, 64));
            Images.assertPixel(image, 32, 50, ShaderStubs.MAGENTA, 0, "step " + (r + 2) + " stubbed, mode " + mode.id() + ": the floor");
        }
    }
}
