package viscomp.raytrace.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

@Tag("raytrace-plane")
class PlaneTest {
    @Test
    @Graded(lab = "raytrace-plane", points = 2, hint = "Step 1: substitute P0 + tV into P^T N + D = 0 and solve for t")
    void aRayHitsThePlaneAtTheAnalyticDistance() {
        // The plane x + 2y + 2z - 6 = 0 (N = (1, 2, 2), D = -6; not unit length on purpose).
        Vec3 n = new Vec3(1, 2, 2);
        Ray ray = new Ray(new Vec3(0, 0, 0), new Vec3(0, 0, 1));
        assertEquals(3, Plane.intersectPlane(ray, n, -6), 1e-12, "the ray from the origin along +z meets x + 2y + 2z = 6 at t = 3");
        Ray slanted = new Ray(new Vec3(1, 1, -1), new Vec3(1, 1, 1).normalized());
        double t = Plane.intersectPlane(slanted, n, -6);
        Vec3 p = slanted.at(t);
        assertEquals(0, p.dot(n) - 6, 1e-12, "the hit point " + p + " must lie on the plane");
        assertEquals(Math.sqrt(3), t, 1e-12,
                "t = -(P0.N + D) / (V.N) = -(1 - 6) / (5 / sqrt(3)) for the ray from (1,1,-1) along (1,1,1)/sqrt(3)");
    }

    @Test
    @Graded(lab = "raytrace-plane", points = 1, hint = "Step 1: a ray parallel to the plane (V^T N = 0) never meets it")
    void aRayParallelToThePlaneMisses() {
        double t = Plane.intersectPlane(new Ray(new Vec3(0, 1, 0), new Vec3(1, 0, 0)), Vec3.Y, 0);
        assertTrue(Double.isInfinite(t) && t > 0,
                "a ray along +x above the plane y = 0 is parallel to it: expected infinity (a miss), saw " + t);
        Plane plane = new Plane(Vec3.Y, 0);
        Hit hit = new Hit();
        assertFalse(plane.intersect(0, new Ray(new Vec3(0, 1, 0), new Vec3(1, 0, 0)), 0, hit), "parallel rays miss");
    }

    @Test
    void aPlaneBehindTheRayIsNotHit() {
        Plane plane = new Plane(Vec3.Y, 0);
        Hit hit = new Hit();
        assertFalse(plane.intersect(0, new Ray(new Vec3(0, 1, 0), new Vec3(0, 1, 0)), 0, hit),
                "the plane y = 0 lies behind a ray going up from y = 1");
        assertTrue(plane.intersect(0, new Ray(new Vec3(0, 1, 0), new Vec3(0, -1, 0)), 0, hit));
        assertEquals(1, hit.t, 1e-12);
    }
}
