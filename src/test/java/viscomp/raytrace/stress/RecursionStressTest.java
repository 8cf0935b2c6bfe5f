package viscomp.raytrace.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import java.util.concurrent.atomic.AtomicReference;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.raytrace.TestScenes;
import viscomp.raytrace.accel.BruteForce;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.geometry.Plane;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.render.RayTracer;
import viscomp.raytrace.render.RenderStats;
import viscomp.raytrace.render.TraceContext;
import viscomp.raytrace.scene.CameraSpec;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;

/**
 * Recursion at its bounds: two facing mirrors send a ray back and forth forever, so only the depth and weight
 * limits end it, and the ray counts must be exactly what they predict: one reflection ray per bounce up to
 * the maximum depth, or up to the bounce whose path weight falls below the minimum.
 */
@Tag("raytrace-recursion")
class RecursionStressTest {
    /** Mirrors y = 0 and y = 1, facing each other, with reflectivity kr; a 3x3 image looking down at a slant. */
    private static Scene facingMirrors(Color kr, int maxDepth, double minWeight) {
        Material mirror = TestScenes.mirror(kr);
        RenderSettings s = RenderSettings.builder().size(3, 3).set(RenderKey.MAX_DEPTH, maxDepth).set(RenderKey.MIN_WEIGHT, minWeight)
                .set(RenderKey.BACKGROUND, Color.WHITE).build();
        CameraSpec camera = new CameraSpec(new Vec3(0, 0.5, 0), new Vec3(1, 0.2, 0.3), Vec3.Y, 10, FovAxis.HORIZONTAL);
        return TestScenes.scene(camera, s, TestScenes.objects(new Plane(Vec3.Y, 0), mirror, new Plane(Vec3.Y.negated(), 1), mirror),
                List.of());
    }

    @Test
    void twoFacingMirrorsCastExactlyOneReflectionRayPerBounceUpToMaxDepthFifty() {
        for (int depth : new int[] {1, 2, 25, 50}) {
            RenderStats stats = TestScenes.render(facingMirrors(Color.WHITE, depth, 0), 2).stats();
            assertEquals(9, stats.counts().rays.primary);
            assertEquals(9L * depth, stats.counts().rays.reflection,
                    "9 pixels, max depth " + depth + ": one reflection ray per bounce each");
            assertEquals(9, stats.counts().skipped.raysAtMaxDepth, "each pixel's last ray stops at the maximum depth " + depth);
            assertEquals(0, stats.counts().nonFiniteSamples);
        }
    }

    @Test
    void theMinimumWeightEndsThePathAtTheBounceItPredicts() {
        // k_r = 0.5: after k bounces the path weight is 0.5^k, and a ray is cast while 0.5^k >= 1/256, i.e. for k <= 8.
        RenderStats stats = TestScenes.render(facingMirrors(Color.gray(0.5), 50, RenderSettings.DEFAULT_MIN_WEIGHT), 1).stats();
        assertEquals(9L * 8, stats.counts().rays.reflection, "8 bounces a pixel before 0.5^9 < 1/256");
        assertEquals(9, stats.counts().skipped.raysBelowMinWeight, "the ninth bounce of each pixel is skipped for its weight");
        assertEquals(0, stats.counts().skipped.raysAtMaxDepth, "the depth limit is never reached");
    }

    @Test
    void theLargestAllowedDepthRunsOnASmallThreadStackAndOneMoreIsRefused() throws InterruptedException {
        int largest = RenderSettings.MAX_DEPTH_LIMIT;
        Scene scene = facingMirrors(Color.WHITE, largest, 0);
        RayTracer tracer = new RayTracer(scene, new BruteForce(scene.shapes()));
        AtomicReference<Throwable> failure = new AtomicReference<>();
        long[] reflections = new long[1];
        // 256 KiB, a quarter of the JVM's usual thread stack: the recursion (two frames a bounce) must fit with room to spare.
        Thread small = new Thread(null, () -> {
            try {
                TraceContext ctx = new TraceContext(largest);
                Color c = tracer.raytrace(new Ray(new Vec3(0, 0.5, 0), new Vec3(1, 0.3, 0).normalized()), 0, 1, -1, ctx);
                reflections[0] = ctx.counters.rays.reflection;
                if (!c.isFinite()) throw new AssertionError("not a finite colour: " + c);
            } catch (Throwable t) {
                failure.set(t);
            }
        }, "small-stack", 256 * 1024);
        small.start();
        small.join();
        assertNull(failure.get(), "tracing at the largest allowed depth " + largest + " on a 256 KiB stack");
        assertEquals(largest, reflections[0], "one reflection ray per bounce at depth " + largest);
        assertThrows(IllegalArgumentException.class, () -> RenderSettings.builder().set(RenderKey.MAX_DEPTH, largest + 1).build(),
                "a depth beyond " + largest + " is refused");
    }
}
