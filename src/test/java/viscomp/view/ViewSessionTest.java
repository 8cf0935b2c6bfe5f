package viscomp.view;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.time.Duration;
import java.util.List;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.render.RenderOptions;
import viscomp.raytrace.render.RenderStats;
import viscomp.raytrace.render.Renderer;
import viscomp.raytrace.scene.Scene;

/**
 * {@code view}'s keys, without a window: each call is what a key does, and each is checked by the pixels it changes
 * (where the scene's geometry says they must change, and nowhere else) and by the rays counted.
 */
class ViewSessionTest {
    private static final Duration WAIT = Duration.ofSeconds(60);
    private final Scene scene = ViewScenes.mirrorAndGlass();
    private ViewSession session;

    @BeforeEach
    void open() {
        session = new ViewSession(scene, "mirror-and-glass.yaml", Accelerators.best(), 2);
    }

    @AfterEach
    void close() {
        session.close();
    }

    private BufferedImage complete() throws InterruptedException {
        assertTrue(session.awaitComplete(WAIT), "the picture is complete within " + WAIT + " (failure: " + session.failure() + ")");
        return session.picture();
    }

    private static int[] pixels(BufferedImage image) {
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    @Test
    void theRefinedPictureIsRendersImageAndItsCountsAreRenderStats() throws InterruptedException {
        BufferedImage shown = complete();
        var expected = Renderer.render(session.currentScene(), new RenderOptions(2, Accelerators.best()), null);
        assertArrayEquals(pixels(expected.image()), pixels(shown), "the last stage leaves render's image, byte for byte");
        RenderStats stats = session.lastFullFrame();
        assertEquals(expected.stats().counts().rays.shadow, stats.counts().rays.shadow, "shadow rays as render --stats");
        assertEquals(expected.stats().counts().rays.reflection, stats.counts().rays.reflection, "reflection rays as render --stats");
        assertEquals(expected.stats().counts().rays.refraction, stats.counts().rays.refraction, "refraction rays as render --stats");
        session.nextSampling(); // 1 spp -> 4 spp jittered
        assertEquals(4, session.sampling().samplesPerPixel(), "A: the next antialiasing");
        BufferedImage supersampled = complete();
        var expected4 = Renderer.render(session.currentScene(), new RenderOptions(2, Accelerators.best()), null);
        assertArrayEquals(pixels(expected4.image()), pixels(supersampled), "4 spp jittered: render's image too");
        assertEquals(64 * 48 * 4, session.lastFullFrame().counts().rays.primary, "4 primary rays a pixel");
    }

    @Test
    void depthZeroAgainstOneChangesTheMirrorsPixelsAndNoFloorPixel() throws InterruptedException {
        String[][] objects = ViewScenes.objects(scene);
        session.setMaxDepth(1);
        BufferedImage one = complete();
        session.setMaxDepth(0);
        BufferedImage zero = complete();
        int[] mirror = ViewScenes.changed(one, zero, (x, y) -> objects[y][x].equals("mirror"));
        assertTrue(mirror[1] > 50, "the mirror covers pixels: " + mirror[1]);
        assertTrue(mirror[0] >= mirror[1] * 9 / 10, "depth 0 (ray casting) changes the mirror's pixels: " + mirror[0] + " of " + mirror[1]);
        int[] floor = ViewScenes.changed(one, zero, (x, y) -> objects[y][x].equals("floor"));
        assertEquals(0, floor[0], "the diffuse floor is the same at depth 0 and 1 (" + floor[1] + " floor pixels)");
        assertEquals(0, session.lastFullFrame().counts().rays.reflection, "depth 0: no reflection rays");
        assertEquals(0, session.lastFullFrame().counts().rays.refraction, "depth 0: no refraction rays");
    }

    @Test
    void shadowsOffLightsEveryShadowedFloorPixelAndChangesNoLitOne() throws InterruptedException {
        String[][] objects = ViewScenes.objects(scene);
        boolean[][] shadowed = ViewScenes.shadowedFloor(scene, new Vec3(0, 6, 0.5));
        BufferedImage on = complete();
        session.toggleShadows();
        assertEquals(false, session.shadows());
        BufferedImage off = complete();
        int count = 0;
        for (int y = 0; y < on.getHeight(); y++) {
            for (int x = 0; x < on.getWidth(); x++) {
                if (!shadowed[y][x]) continue;
                count++;
                int before = on.getRGB(x, y) & 0xff, after = off.getRGB(x, y) & 0xff;
                assertTrue(after > before + 40,
                        "pixel (" + x + ", " + y + "), floor in a sphere's shadow: blue " + before + " with shadows, "
                                + after + " without");
            }
        }
        assertTrue(count > 20, "the spheres' shadows cover floor pixels: " + count);
        int[] lit = ViewScenes.changed(on, off, (x, y) -> objects[y][x].equals("floor") && !shadowed[y][x]);
        assertTrue(lit[0] <= lit[1] / 20, "lit floor pixels stay (but for the spheres' shadows seen through the glass): " + lit[0] + " of "
                + lit[1] + " changed");
        assertEquals(0, session.lastFullFrame().counts().rays.shadow, "S off: no shadow rays");
        session.toggleShadows();
        assertArrayEquals(pixels(on), pixels(complete()), "S again: the first picture again");
    }

    @Test
    void reflectionAndRefractionOffCastNoneOfTheirRaysAndChangeOnlyTheirSpheres() throws InterruptedException {
        String[][] objects = ViewScenes.objects(scene);
        BufferedImage all = complete();
        assertTrue(session.lastFullFrame().counts().rays.reflection > 0 && session.lastFullFrame().counts().rays.refraction > 0);
        session.toggleReflection();
        BufferedImage noReflection = complete();
        assertEquals(0, session.lastFullFrame().counts().rays.reflection, "R off: no reflection rays");
        assertTrue(session.lastFullFrame().counts().rays.refraction > 0, "R off: refraction rays still cast");
        int[] mirror = ViewScenes.changed(all, noReflection, (x, y) -> objects[y][x].equals("mirror"));
        assertTrue(mirror[0] >= mirror[1] * 9 / 10, "R off changes the mirror: " + mirror[0] + " of " + mirror[1]);
        session.toggleReflection();
        session.toggleRefraction();
        BufferedImage noRefraction = complete();
        assertEquals(0, session.lastFullFrame().counts().rays.refraction, "T off: no refraction rays");
        int[] glass = ViewScenes.changed(all, noRefraction, (x, y) -> objects[y][x].equals("glass"));
        assertTrue(glass[0] >= glass[1] * 9 / 10, "T off changes the glass: " + glass[0] + " of " + glass[1]);
        int[] floor = ViewScenes.changed(all, noRefraction, (x, y) -> objects[y][x].equals("floor"));
        assertEquals(0, floor[0], "T off leaves the floor");
    }

    @Test
    void aDragTurnsTheCameraAndHomeBringsBackTheScenesPicture() throws InterruptedException {
        BufferedImage home = complete();
        session.orbit(100, 0); // 40 degrees about the vertical
        BufferedImage turned = complete();
        int[] changed = ViewScenes.changed(home, turned, (x, y) -> true);
        assertTrue(changed[0] > changed[1] / 4, "a drag changes the view: " + changed[0] + " of " + changed[1] + " pixels");
        Vec3 eye = session.currentScene().camera().eye(), at = scene.camera().lookAt();
        assertEquals(scene.camera().eye().minus(at).length(), eye.minus(at).length(), 1e-9,
                "orbiting keeps the distance to the look-at point");
        session.zoom(3);
        assertEquals(Math.pow(Orbit.ZOOM_PER_NOTCH, 3) * scene.camera().eye().minus(at).length(),
                session.currentScene().camera().eye().minus(at).length(), 1e-9, "three notches of the wheel: 1.1^3 as far");
        session.resetCamera();
        assertArrayEquals(pixels(home), pixels(complete()), "Home: the scene's camera and picture again");
    }

    @Test
    void everyAcceleratorGivesTheSamePicture() throws InterruptedException {
        BufferedImage first = complete();
        AcceleratorKind start = session.accelerator();
        for (int i = 1; i < Accelerators.available().size(); i++) {
            session.nextAccelerator();
            assertNotEquals(start, session.accelerator(), "B: another accelerator");
            assertArrayEquals(pixels(first), pixels(complete()), session.accelerator().id() + ": the same picture");
            assertEquals(session.accelerator().id(), session.lastFullFrame().accelerator());
        }
        session.nextAccelerator();
        assertEquals(start, session.accelerator(), "B cycles back to the first");
    }

    @Test
    void theCaptionSaysWhatTheKeysDidAndCountsTheRays() throws InterruptedException {
        session.setMaxDepth(0);
        session.toggleShadows();
        complete();
        List<String> lines = ViewCaption.lines(session);
        String caption = String.join("\n", lines);
        assertTrue(lines.get(0).startsWith("mirror-and-glass.yaml"), "the scene first: " + caption);
        assertTrue(caption.contains("depth 0") && caption.contains("shadows OFF") && caption.contains("reflection on"), caption);
        assertTrue(caption.contains("complete in"), caption);
        assertTrue(caption.contains(String.format("%,d primary", 64 * 48)), caption);
        assertTrue(caption.contains("   0 shadow") && caption.contains("   0 reflection"), "zero counts shown as 0: " + caption);
        assertTrue(caption.contains("tests a ray") && caption.contains("last full frame"), caption);
        assertNotNull(session.lastFullFrame());
    }
}
