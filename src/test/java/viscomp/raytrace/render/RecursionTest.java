package viscomp.raytrace.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.TestScenes;
import viscomp.raytrace.TestScenes.AxisPlane;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.CameraSpec;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;

@Tag("raytrace-recursion")
class RecursionTest {
    private static final Color SKY = new Color(0.2, 0.4, 0.8);

    /** A 1x1 image looking 45 degrees down at the floor y = 0 from (0, 1, 0). */
    private static Scene downAtFloor(Material floor, List<Object> more, int maxDepth) {
        CameraSpec cam = new CameraSpec(new Vec3(0, 1, 0), new Vec3(0, 0, -1), Vec3.Y, 1, FovAxis.HORIZONTAL);
        RenderSettings s = RenderSettings.builder().size(1, 1).set(RenderKey.MAX_DEPTH, maxDepth).set(RenderKey.MIN_WEIGHT, 0.0)
                .set(RenderKey.BACKGROUND, SKY).build();
        Object[] pairs = new Object[2 + more.size()];
        pairs[0] = new AxisPlane(1, 0);
        pairs[1] = floor;
        for (int i = 0; i < more.size(); i++) pairs[2 + i] = more.get(i);
        return TestScenes.scene(cam, s, TestScenes.objects(pairs), List.of());
    }

    /** raytrace(v, d) for the ray from (0, 1, 0) 45 degrees down towards -z (without the camera, so only the recursion is tested). */
    private static Color traceDownAtFloor(Scene scene) {
        RayTracer tracer = new RayTracer(scene, new viscomp.raytrace.accel.BruteForce(scene.shapes()));
        return tracer.raytrace(new viscomp.raytrace.math.Ray(new Vec3(0, 1, 0), new Vec3(0, -1, -1).normalized()), 0, 1, -1,
                new TraceContext(scene.settings().maxDepth()));
    }

    @Test
    @Graded(lab = "raytrace-recursion", points = 2, hint = "Step 1: a reflective surface adds k_r times the colour raytrace(t, r) returns for the reflected ray")
    void aMirrorFloorShowsWhatItReflectsWeightedByItsReflectivity() {
        // The floor mirrors the ray up into a red wall y = 3 that glows (emission), at depth 1.
        Material mirror = Material.builder("mirror").reflective(new Color(0.5, 0.25, 1)).build();
        Scene scene = downAtFloor(mirror, List.of(new AxisPlane(1, 3), TestScenes.emissive(new Color(1, 0.8, 0.6))), 5);
        Color c = traceDownAtFloor(scene);
        assertEquals(0.5, c.r(), 1e-9, "k_r (0.5, 0.25, 1) times the glowing ceiling (1, 0.8, 0.6): red");
        assertEquals(0.2, c.g(), 1e-9, "green");
        assertEquals(0.6, c.b(), 1e-9, "blue");
        Color rayCast = traceDownAtFloor(downAtFloor(mirror, List.of(new AxisPlane(1, 3), TestScenes.emissive(new Color(1, 0.8, 0.6))), 0));
        assertEquals(Color.BLACK, rayCast, "at maximum depth 0 (ray casting) no reflection ray is cast: the black mirror shows nothing");
    }

    @Test
    void aGlassFloorShowsWhatLiesBelowItWeightedByItsTransparency() {
        // A thin glass sheet: the ray refracts into y < 0 and sees the glowing plane y = -2.
        Material glass = Material.builder("glass").transparent(new Color(0.9, 0.9, 0.9))
                .ior(viscomp.raytrace.material.RefractiveIndex.constant(1.5)).build();
        Scene scene = downAtFloor(glass, List.of(new AxisPlane(1, -2), TestScenes.emissive(new Color(0, 1, 0))), 5);
        Color c = traceDownAtFloor(scene);
        assertEquals(0.9, c.g(), 1e-9, "k_t 0.9 times the green glow seen through the glass");
    }

    @Test
    void twoFacingMirrorsCastExactlyAsManyReflectionRaysAsTheDepthAllows() {
        // Looking straight down between the mirror floor y = 0 and a mirror ceiling y = 3: each bounce hits the other.
        Material perfect = TestScenes.mirror(Color.WHITE);
        CameraSpec cam = new CameraSpec(new Vec3(0, 1, 0), new Vec3(0, 0, 0), Vec3.Z, 1, FovAxis.HORIZONTAL);
        for (int depth : new int[] {0, 1, 7, 50}) {
            RenderSettings s = RenderSettings.builder().size(1, 1).set(RenderKey.MAX_DEPTH, depth).set(RenderKey.MIN_WEIGHT, 0.0).build();
            Scene scene = TestScenes.scene(cam, s, TestScenes.objects(new AxisPlane(1, 0), perfect, new AxisPlane(1, 3), perfect),
                    List.of());
            var stats = TestScenes.render(scene).stats();
            assertEquals(depth, stats.counts().rays.reflection, "max depth " + depth + ": one reflection ray per bounce");
            assertEquals(1, stats.counts().rays.primary);
        }
    }
}
