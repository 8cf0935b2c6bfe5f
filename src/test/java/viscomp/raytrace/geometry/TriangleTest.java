package viscomp.raytrace.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Transform;
import viscomp.raytrace.math.Vec3;

@Tag("raytrace-triangle")
class TriangleTest {
    /** P0' = (0,0,-2), P1' = (2,0,-2), P2' = (0,2,-2). */
    private static final double[] TRI = {0, 0, -2, 2, 0, -2, 0, 2, -2};

    @Test
    @Graded(lab = "raytrace-triangle", points = 2, hint = "Step 1: Moller-Trumbore; t and the barycentrics b1, b2")
    void aRayHitsTheTriangleAtTheAnalyticDistanceWithItsBarycentrics() {
        Ray ray = new Ray(new Vec3(0.5, 0.3, 0), new Vec3(0, 0, -1));
        Hit hit = new Hit();
        assertTrue(MollerTrumbore.intersect(TRI, 0, ray, 0, hit),
                "the ray through (0.5, 0.3) hits the triangle (0,0) (2,0) (0,2) in z = -2");
        assertEquals(2, hit.t, 1e-12, "t is the distance to z = -2");
        assertEquals(0.25, hit.u, 1e-12, "b1, the weight of P1' = (2, 0): x / 2 = 0.25");
        assertEquals(0.15, hit.v, 1e-12, "b2, the weight of P2' = (0, 2): y / 2 = 0.15");
        // Slanted ray, and the hit point rebuilt from the barycentrics.
        Ray slanted = new Ray(new Vec3(-1, -1, 1), new Vec3(1.5, 1.2, -3).normalized());
        assertTrue(MollerTrumbore.intersect(TRI, 0, slanted, 0, hit.reset(Double.POSITIVE_INFINITY)));
        Vec3 p = slanted.at(hit.t);
        Vec3 fromBary = new Vec3(2 * hit.u, 2 * hit.v, -2);
        assertEquals(0, p.minus(fromBary).length(), 1e-12, "P0 + tV " + p + " must equal (1-b1-b2) P0' + b1 P1' + b2 P2' " + fromBary);
    }

    @Test
    @Graded(lab = "raytrace-triangle", points = 1, hint = "Step 1: the hit is inside only when b1 >= 0, b2 >= 0, b1 + b2 <= 1, and t lies ahead")
    void raysOutsideTheEdgesParallelOrBehindMiss() {
        Hit hit = new Hit();
        assertFalse(MollerTrumbore.intersect(TRI, 0, new Ray(new Vec3(1.2, 1.2, 0), new Vec3(0, 0, -1)), 0, hit),
                "(1.2, 1.2) is beyond the edge b1 + b2 = 1");
        assertFalse(MollerTrumbore.intersect(TRI, 0, new Ray(new Vec3(-0.1, 0.5, 0), new Vec3(0, 0, -1)), 0, hit),
                "(-0.1, 0.5) has b1 < 0");
        assertFalse(MollerTrumbore.intersect(TRI, 0, new Ray(new Vec3(0.5, -0.1, 0), new Vec3(0, 0, -1)), 0, hit),
                "(0.5, -0.1) has b2 < 0");
        assertFalse(MollerTrumbore.intersect(TRI, 0, new Ray(new Vec3(0.5, 0.5, -1), new Vec3(1, 0, 0)), 0, hit),
                "a ray parallel to the triangle misses");
        assertFalse(MollerTrumbore.intersect(TRI, 0, new Ray(new Vec3(0.5, 0.5, 0), new Vec3(0, 0, 1)), 0, hit),
                "the triangle is behind this ray");
        hit.t = 1.5;
        assertFalse(MollerTrumbore.intersect(TRI, 0, new Ray(new Vec3(0.5, 0.5, 0), new Vec3(0, 0, -1)), 0, hit),
                "a hit at t = 2 is not closer than the current closest hit at t = 1.5");
        assertEquals(1.5, hit.t, "a miss leaves the hit record alone");
    }

    @Test
    void bothWindingsAreHitFromBothSides() {
        double[] flipped = {0, 0, -2, 0, 2, -2, 2, 0, -2};
        for (double[] tri : new double[][] {TRI, flipped}) {
            Hit hit = new Hit();
            assertTrue(MollerTrumbore.intersect(tri, 0, new Ray(new Vec3(0.5, 0.3, 0), new Vec3(0, 0, -1)), 0, hit));
            assertTrue(MollerTrumbore.intersect(tri, 0, new Ray(new Vec3(0.5, 0.3, -4), new Vec3(0, 0, 1)), 0,
                    hit.reset(Double.POSITIVE_INFINITY)));
            assertEquals(2, hit.t, 1e-12);
        }
    }

    @Test
    void aMeshDropsDegenerateTrianglesAndInterpolatesItsTextureCoordinates() {
        double[] pos = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 2, 0};
        int[] tris = {0, 1, 2, 0, 3, 3, 0, 1, 1}; // one good triangle and two with no area
        double[] uv = {0, 0, 1, 0, 0, 1, 1, 1};
        TriangleMesh mesh = new TriangleMesh(pos, tris, null, uv, Transform.translate(0, 0, -1));
        assertEquals(1, mesh.triangleCount());
        assertEquals(2, mesh.droppedTriangles());
        Ray ray = new Ray(new Vec3(0.25, 0.5, 1), new Vec3(0, 0, -1));
        Hit hit = new Hit();
        assertTrue(mesh.intersectAll(ray, 0, hit, new RayCounters()));
        SurfacePoint sp = new SurfacePoint();
        mesh.surface(ray, hit, sp);
        assertEquals(0.25, sp.u, 1e-12);
        assertEquals(0.5, sp.v, 1e-12);
        assertEquals(new Vec3(0.25, 0.5, -1), sp.point);
        assertEquals(1, sp.normal.z(), 1e-12, "counter-clockwise winding seen from +z gives the normal +z");
    }
}
