package viscomp.texture;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;
import java.util.List;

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
import viscomp.texture.LightMapLab.Mode;
import viscomp.texture.LightMapLab.PointLight;

/**
 * The light map's values, the product of the two maps, and the cache. The texture map is a 64 x 64 UV
 * grid repeated twice across the wall, so the surface cache is 128 x 64 and a 128 x 64 snapshot shows
 * one cache texel a pixel. The post and the shelf in front of the wall are taken away (they cover the
 * wall's pixels in every mode), except where a test looks at their shadows.
 */
@ExtendWith(GlExtension.class)
@Tag("light-map")
class LightMapLabTest {
    static final int TEXELS = 64;
    static final int WIDTH = TEXELS * LightMapLab.TILES_S, HEIGHT = TEXELS * LightMapLab.TILES_T;
    static final float[] DARK = {0, 0, 0};

    @TempDir
    Path dir;
    File grid;

    @BeforeEach
    void writeGrid() {
        grid = Images.write(TextureGenerator.uvGrid(TEXELS, TEXELS, 4, 4, false), dir.resolve("grid.png"), "png");
    }

    private LightMapLab lab() {
        LightMapLab lab = new LightMapLab();
        lab.setTextureFile(grid);
        lab.setOccluders(List.of());
        return lab;
    }

    private BufferedImage snapshot(GlThread gl, Mode mode) {
        return Snapshots.render(gl, lab(), mode, WIDTH, HEIGHT, 2, java.time.Duration.ofSeconds(30));
    }

    @Test
    @Graded(lab = "light-map", points = 1, hint = "Step 1: the irradiance of a luxel, I cos(theta) / r^2")
    void eachLuxelHoldsTheIrradianceICosThetaOverRSquared() {
        // Three luxels across a wall three times as wide as high; the light half a wall-height in front of the middle one.
        PointLight light = new PointLight(0.5f, 0.5f, 0.5f, 0.1f, 0.05f, 0.02f);
        float[] map = LightMapLab.computeLightMap(3, 1, 3, DARK, List.of(light));
        // The middle luxel is the light's foot: theta = 0, r = 0.5, E = I / 0.25.
        assertArrayEquals(new float[] {0.4f, 0.2f, 0.08f}, new float[] {map[3], map[4], map[5]}, 1e-5f,
                "the luxel under the light: E = I / d^2");
        // The left luxel is 1 to the side: r^2 = 1.25, cos(theta) = 0.5 / sqrt(1.25).
        float factor = (float) (0.5 / Math.sqrt(1.25) / 1.25);
        assertArrayEquals(new float[] {0.1f * factor, 0.05f * factor, 0.02f * factor}, new float[] {map[0], map[1], map[2]}, 1e-5f,
                "the luxel one wall-height to the side: E = I cos(theta) / r^2");
        assertEquals(map[0], map[6], 1e-6f, "the luxels left and right of the light are lit alike");
    }

    @Test
    void aLuxelWhoseShadowRayMeetsAnOccluderGetsOnlyTheAmbientFromThatLight() {
        // The light half a wall-height in front of the middle of three luxels; a square a quarter in front hides it from that luxel.
        PointLight light = new PointLight(0.5f, 0.5f, 0.5f, 0.1f, 0.05f, 0.02f);
        float[] ambient = {0.1f, 0.1f, 0.1f};
        LightMapLab.Occluder square = new LightMapLab.Occluder(0.4f, 0.4f, 0.6f, 0.6f, 0.25f);
        float[] open = LightMapLab.computeLightMap(3, 1, 3, ambient, List.of(light));
        float[] shaded = LightMapLab.computeLightMap(3, 1, 3, ambient, List.of(light), List.of(square));
        assertArrayEquals(ambient, new float[] {shaded[3], shaded[4], shaded[5]}, 1e-6f, "the middle luxel, behind the square");
        // The left luxel's ray crosses the square's plane at x = 1.0, left of the square (x 1.2 to 1.8): lit as without it.
        assertArrayEquals(new float[] {open[0], open[1], open[2]}, new float[] {shaded[0], shaded[1], shaded[2]}, 0f,
                "the left luxel, whose shadow ray passes beside the square");
        // An occluder behind the light (further from the wall) casts nothing.
        float[] behind = LightMapLab.computeLightMap(3, 1, 3, ambient, List.of(light),
                List.of(new LightMapLab.Occluder(0.4f, 0.4f, 0.6f, 0.6f, 0.7f)));
        assertArrayEquals(open, behind, 0f, "an occluder further from the wall than the light");
    }

    @Test
    void thePostsShadowsAreBakedIntoTheLightMapAndThePostIsDrawn(GlThread gl) {
        LightMapLab withPost = new LightMapLab();
        withPost.setTextureFile(grid);
        withPost.setOccluders(List.of(LightMapLab.POST));
        BufferedImage shaded = Snapshots.render(gl, withPost, Mode.LIGHT_MAP_ONLY, WIDTH, HEIGHT, 2, java.time.Duration.ofSeconds(30));
        BufferedImage open = snapshot(gl, Mode.LIGHT_MAP_ONLY);
        int y = HEIGHT / 2;
        // Where the torch's shadow ray from a luxel meets the post, the light map holds less of the torch's red.
        int darker = 0, postPixels = 0, changedFarAway = 0;
        for (int x = 0; x < WIDTH; x++) {
            float u = (x + 0.5f) / WIDTH;
            boolean onPost = u > LightMapLab.POST.u0() && u < LightMapLab.POST.u1();
            if (onPost) {
                postPixels++;
                continue;
            }
            boolean inTorchShadow = LightMapLab.shadowed(u * 2, (y + 0.5f) / HEIGHT, 2, LightMapLab.TORCH, List.of(LightMapLab.POST));
            if (inTorchShadow && Images.r(shaded.getRGB(x, HEIGHT - 1 - y)) < Images.r(open.getRGB(x, HEIGHT - 1 - y)) - 20) darker++;
            if (u < 0.05f && shaded.getRGB(x, y) != open.getRGB(x, y)) changedFarAway++;
        }
        assertTrue(darker >= 4, "pixels of the middle row in the torch's shadow of the post that are darker in red by 20/255: " + darker);
        assertEquals(0, changedFarAway, "pixels at the left end of the wall, far from the post's shadows, that changed");
        assertTrue(postPixels > 0 && Images.channelDistance(shaded.getRGB(WIDTH * 39 / 100, y), open.getRGB(WIDTH * 39 / 100, y)) > 40,
                "the post is drawn in front of the wall: " + Images.hex(shaded.getRGB(WIDTH * 39 / 100, y)));
    }

    @Test
    void lightsAddUpOnTheAmbientAndTheSumIsClampedToOne() {
        PointLight a = new PointLight(0.5f, 0.5f, 0.5f, 0.1f, 0.1f, 0.1f);
        PointLight bright = new PointLight(0.5f, 0.5f, 0.5f, 1f, 1f, 1f);
        float[] ambient = {0.1f, 0.2f, 0.3f};
        float[] one = LightMapLab.computeLightMap(1, 1, 1, ambient, List.of(a));
        float[] two = LightMapLab.computeLightMap(1, 1, 1, ambient, List.of(a, a));
        assertArrayEquals(new float[] {0.5f, 0.6f, 0.7f}, one, 1e-5f, "ambient + I / d^2");
        assertArrayEquals(new float[] {0.9f, 1.0f, 1.0f}, two, 1e-5f, "ambient + two lights, clamped to 1");
        assertArrayEquals(new float[] {1, 1, 1}, LightMapLab.computeLightMap(1, 1, 1, ambient, List.of(bright)), 0f, "clamped to 1");
    }

    @Test
    @Graded(lab = "light-map", points = 2, hint = "Step 2: the product of texture map and light map")
    void bothShowsTheTextureMapTimesTheLightMap(GlThread gl) {
        BufferedImage texture = snapshot(gl, Mode.TEXTURE_ONLY);
        BufferedImage light = snapshot(gl, Mode.LIGHT_MAP_ONLY);
        BufferedImage both = snapshot(gl, Mode.BOTH);
        for (int y = 0; y < HEIGHT; y++) {
            for (int x = 0; x < WIDTH; x++) {
                int t = texture.getRGB(x, y), l = light.getRGB(x, y), seen = both.getRGB(x, y);
                int expected = 0;
                for (int shift = 16; shift >= 0; shift -= 8) {
                    expected |= Math.round((t >> shift & 0xff) * (l >> shift & 0xff) / 255f) << shift;
                }
                if (Images.channelDistance(expected, seen) > 2) {
                    fail("both at pixel (" + x + ", " + y + "): expected texture " + Images.hex(t) + " x light map "
                            + Images.hex(l) + " = " + Images.hex(expected) + ", saw " + Images.hex(seen));
                }
            }
        }
    }

    @Test
    @Graded(lab = "light-map", points = 1, hint = "Step 3: draw the product into the cache only when an input changed")
    void theProductIsCachedAndRedrawnOnlyWhenALightChanges(GlThread gl) {
        LightMapLab lab = lab();
        try (var run = OffscreenLab.open(gl, lab, Mode.BOTH, WIDTH, HEIGHT)) {
            BufferedImage lit = run.draw(5);
            assertEquals(1, lab.counters().get(LightMapLab.PRODUCT_RENDERS), "products drawn into the cache for 5 frames");

            run.call(g -> {
                lab.setLampOn(false);
                return null;
            });
            BufferedImage unlit = run.draw(3);
            assertEquals(2, lab.counters().get(LightMapLab.LIGHT_MAP_UPLOADS), "light maps uploaded: at init, after the lamp went off");
            assertEquals(2, lab.counters().get(LightMapLab.PRODUCT_RENDERS), "products: the first, and one after the light map changed");
            assertTrue(Images.b(unlit.getRGB(WIDTH * 3 / 4, HEIGHT / 2)) < Images.b(lit.getRGB(WIDTH * 3 / 4, HEIGHT / 2)),
                    "with the blue lamp off the cached product is darker under it (so the cache was redrawn)");

            run.call(g -> {
                lab.setLampOn(false); // no change
                return null;
            });
            run.draw(3);
            assertEquals(2, lab.counters().get(LightMapLab.PRODUCT_RENDERS), "products after switching off a lamp that was off");
            assertEquals(1, lab.counters().get(Counters.TEXTURE_UPLOADS), "the texture map is uploaded once");
        }
    }

    @Test
    void noProductIsDrawnInTheModesThatDoNotShowIt(GlThread gl) {
        LightMapLab lab = lab();
        try (var run = OffscreenLab.open(gl, lab, Mode.TEXTURE_ONLY, WIDTH, HEIGHT)) {
            run.draw(2);
            run.selectMode(Mode.LIGHT_MAP_ONLY);
            run.draw(2);
            run.selectMode(Mode.LIGHT_MAP_LUXELS);
            run.draw(2);
            assertEquals(0, lab.counters().get(LightMapLab.PRODUCT_RENDERS), "products drawn while only one map is shown");
            run.selectMode(Mode.BOTH);
            run.draw(2);
            assertEquals(1, lab.counters().get(LightMapLab.PRODUCT_RENDERS), "products once both are shown");
        }
    }

    @Test
    void theLuxelModeShowsTheLightMapsLowResolution(GlThread gl) {
        LightMapLab probe = lab();
        int luxels;
        try (var run = OffscreenLab.open(gl, probe, Mode.TEXTURE_ONLY, 8, 8)) {
            luxels = probe.lightMapWidth();
        }
        assertEquals(2 * LightMapLab.LIGHT_MAP_HEIGHT, luxels, "luxels across a wall twice as wide as high");
        BufferedImage image = snapshot(gl, Mode.LIGHT_MAP_LUXELS);
        // Along a row the colour changes only where one luxel ends and the next begins: at most luxels - 1 times.
        int row = HEIGHT / 2 + 1, changes = 0;
        for (int x = 1; x < WIDTH; x++) if (image.getRGB(x, row) != image.getRGB(x - 1, row)) changes++;
        assertTrue(changes > 0 && changes <= luxels - 1, "colour changes along row " + row + ": expected 1 to " + (luxels - 1)
                + " (one per luxel edge), saw " + changes);
        BufferedImage blended = snapshot(gl, Mode.LIGHT_MAP_ONLY);
        int smoothChanges = 0;
        for (int x = 1; x < WIDTH; x++) if (blended.getRGB(x, row) != blended.getRGB(x - 1, row)) smoothChanges++;
        assertTrue(smoothChanges > changes, "GL_LINEAR blends between luxels: more changes along the row (" + smoothChanges
                + ") than luxel edges (" + changes + ")");
    }
}
