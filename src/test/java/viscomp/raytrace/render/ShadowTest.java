package viscomp.raytrace.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.TestScenes;
import viscomp.raytrace.TestScenes.AxisSquare;
import viscomp.raytrace.accel.BruteForce;
import viscomp.raytrace.light.LightSample;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.Scene;

@Tag("raytrace-shadows")
class ShadowTest {
    /** An occluding square at height y = 2 over the origin (the test double, not the students' shapes). */
    private static final AxisSquare ROOF = new AxisSquare(1, 2, 0, 0, 1);

    private static RayTracer tracerWith(AxisSquare occluder) {
        Scene scene = TestScenes.scene(TestScenes.camera(new Vec3(0, 5, 5), Vec3.ZERO), TestScenes.settings(8, 8),
                TestScenes.objects(occluder, TestScenes.diffuse(Color.WHITE)), List.of());
        return new RayTracer(scene, new BruteForce(scene.shapes()));
    }

    /** What a point light at {@code light} gives a point {@code from}: the unit direction and the distance. */
    private static LightSample towards(Vec3 from, Vec3 light) {
        LightSample s = new LightSample();
        s.direction = light.minus(from).normalized();
        s.distance = light.minus(from).length();
        s.color = Color.WHITE;
        return s;
    }

    @Test
    @Graded(lab = "raytrace-shadows", points = 2, hint = "Step 1: cast a ray from the point towards the light; if it hits something before the light, the light is hidden")
    void aLightBehindAnOccluderIsHiddenAndOneInFrontIsNot() {
        RayTracer tracer = tracerWith(ROOF);
        TraceContext ctx = new TraceContext(2);
        Vec3 p = Vec3.ZERO;
        assertFalse(tracer.isVisible(p, 0, Vec3.Y, towards(p, new Vec3(0, 5, 0)), ctx),
                "a point light at (0,5,0) above the square at y = 2 cannot be seen from the origin below it");
        assertTrue(tracer.isVisible(p, 0, Vec3.Y, towards(p, new Vec3(0, 1.5, 0)), ctx),
                "a point light at (0,1.5,0), between the origin and the square, is visible: only occluders before the light count");
        assertTrue(tracer.isVisible(p, 0, Vec3.Y, towards(p, new Vec3(4, 5, 0)), ctx),
                "a point light at (4,5,0) is seen past the square's edge");
        assertEquals(3, ctx.counters.rays.shadow, "one shadow ray per test");
    }

    @Test
    @Graded(lab = "raytrace-shadows", points = 1, hint = "Step 1: a directional light is infinitely far away: anything along the ray hides it")
    void aDirectionalLightIsHiddenByAnythingAlongItsDirection() {
        RayTracer tracer = tracerWith(new AxisSquare(1, 200, 0, 0, 150));
        TraceContext ctx = new TraceContext(2);
        LightSample sun = new LightSample();
        sun.direction = Vec3.Y;
        sun.distance = Double.POSITIVE_INFINITY;
        assertFalse(tracer.isVisible(Vec3.ZERO, 0, Vec3.Y, sun, ctx), "a square 200 units overhead hides a light straight up");
        LightSample slanted = new LightSample();
        slanted.direction = new Vec3(1, 0.5, 0).normalized();
        slanted.distance = Double.POSITIVE_INFINITY;
        assertTrue(tracer.isVisible(Vec3.ZERO, 0, Vec3.Y, slanted, ctx),
                "towards (1, 0.5, 0) the square is missed (it reaches x = 150 at y = 200)");
    }

    @Test
    @Graded(lab = "raytrace-shadows", points = 1, hint = "Step 1: a computed hit point lies a rounding error off its surface, maybe just under it: the shadow ray must not hit that surface again")
    void aPointOnTheSurfaceDoesNotShadowItself() {
        // The square itself as the surface: a point on it, lit from above, must not be hidden by the square.
        RayTracer tracer = tracerWith(ROOF);
        TraceContext ctx = new TraceContext(2);
        Vec3 onRoof = new Vec3(0.3, 2, -0.2);
        assertTrue(tracer.isVisible(onRoof, 0, Vec3.Y, towards(onRoof, new Vec3(0, 6, 0)), ctx), "the shadow ray starts off the surface");
        // As an intersection computes it: 1e-10 under the roof, with that error bound. From there the roof is 1e-10 ahead.
        Vec3 justUnder = new Vec3(0.3, 2 - 1e-10, -0.2);
        assertTrue(tracer.isVisible(justUnder, 1e-10, Vec3.Y, towards(justUnder, new Vec3(0, 6, 0)), ctx),
                "a point 1e-10 under the square at y = 2 (its error bound 1e-10), lit from (0, 6, 0) above, should see the light,"
                        + " not be hidden by its own surface (shadow acne)");
    }
}
