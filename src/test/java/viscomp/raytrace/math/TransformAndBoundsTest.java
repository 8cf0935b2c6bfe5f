package viscomp.raytrace.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class TransformAndBoundsTest {
    @Test
    void rotationIsCounterClockwiseAboutItsAxisLikeGlRotate() {
        Vec3 p = Transform.rotate(Vec3.Z, 90).point(Vec3.X);
        assertEquals(0, p.minus(Vec3.Y).length(), 1e-15, "x rotated 90 degrees about z is y");
        Vec3 q = Transform.rotate(new Vec3(1, 1, 1), 120).point(Vec3.X);
        assertEquals(0, q.minus(Vec3.Y).length(), 1e-15, "120 degrees about (1,1,1) cycles x to y");
    }

    @Test
    void aTransformTimesItsInverseIsTheIdentityAndNormalsStayPerpendicular() {
        Transform m = Transform.translate(1, -2, 3).times(Transform.rotate(new Vec3(0.3, 1, -0.2), 37)).times(Transform.scale(2, 0.5, 3));
        SplittableRandom r = new SplittableRandom(5);
        for (int i = 0; i < 100; i++) {
            Vec3 p = new Vec3(r.nextDouble(-5, 5), r.nextDouble(-5, 5), r.nextDouble(-5, 5));
            assertEquals(0, m.inversePoint(m.point(p)).minus(p).length(), 1e-12);
            // A tangent t and normal n with t.n = 0 stay perpendicular: M t . (M^-1)^T n = 0.
            Vec3 n = new Vec3(r.nextGaussian(), r.nextGaussian(), r.nextGaussian());
            Vec3 t = n.cross(new Vec3(r.nextGaussian(), r.nextGaussian(), r.nextGaussian()));
            assertEquals(0, m.vector(t).dot(m.normal(n)), 1e-9);
        }
        assertThrows(IllegalArgumentException.class, () -> Transform.scale(1, 0, 1));
        assertTrue(Transform.translate(1, 2, 3).times(Transform.scale(2, 2, 2)).isTranslationAndUniformScale());
        assertFalse(Transform.rotate(Vec3.Y, 10).isTranslationAndUniformScale());
    }

    @Test
    void theSlabTestFindsEveryRayThatHitsTheBoxAndNoneThatMisses() {
        Bounds box = new Bounds(new Vec3(-1, -2, -3), new Vec3(1, 2, 3));
        assertTrue(box.intersects(new Ray(new Vec3(0, 0, 10), new Vec3(0, 0, -1)), 0, Double.POSITIVE_INFINITY));
        assertFalse(box.intersects(new Ray(new Vec3(0, 0, 10), new Vec3(0, 0, 1)), 0, Double.POSITIVE_INFINITY), "the box is behind");
        assertFalse(box.intersects(new Ray(new Vec3(0, 0, 10), new Vec3(0, 0, -1)), 0, 6.9), "the box starts at t = 7");
        assertTrue(box.intersects(new Ray(new Vec3(0, 0, 0), new Vec3(1, 0, 0)), 0, 0.5), "from inside");
        assertTrue(box.intersects(new Ray(new Vec3(0, 5, 0), new Vec3(0, -1, 0)), 0, 10), "axis-parallel (zero components)");
        assertFalse(box.intersects(new Ray(new Vec3(5, 5, 0), new Vec3(0, -1, 0)), 0, 10), "axis-parallel, beside the box");
        // Random rays: the slab test agrees with a direct search along the ray.
        SplittableRandom r = new SplittableRandom(9);
        for (int i = 0; i < 2000; i++) {
            Ray ray = new Ray(new Vec3(r.nextDouble(-6, 6), r.nextDouble(-6, 6), r.nextDouble(-6, 6)),
                    new Vec3(r.nextGaussian(), r.nextGaussian(), r.nextGaussian()).normalized());
            boolean inside = false;
            for (double t = 0; t < 30 && !inside; t += 0.001) inside = box.contains(ray.at(t));
            if (inside) assertTrue(box.intersects(ray, 0, 30), "a ray that passes through the box must hit it: " + ray);
        }
    }
}
