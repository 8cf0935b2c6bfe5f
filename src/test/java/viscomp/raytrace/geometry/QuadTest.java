package viscomp.raytrace.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

@Tag("raytrace-quad")
class QuadTest {
    // A general (not parallelogram) convex quad in the plane z = 0: P1, P2, P3, P4 counter-clockwise.
    private static final Vec3 P1 = new Vec3(0, 0, 0), P2 = new Vec3(4, 0, 0), P3 = new Vec3(3, 2, 0), P4 = new Vec3(0.5, 3, 0);
    private static final Vec3 A = P2.minus(P1), B = P4.minus(P1), C = P3.minus(P2), N = Vec3.Z;

    /** p = s a + t b + s t (c - b), from P1. */
    private static Vec3 bilinear(double s, double t) {
        return A.times(s).plus(B.times(t)).plus(C.minus(B).times(s * t));
    }

    @Test
    @Graded(lab = "raytrace-quad", points = 2, hint = "Step 1: solve p = s a + t b + s t (c - b) for (s, t): a quadratic in s")
    void theBilinearCoordinatesOfPointsOnAGeneralQuadAreRecovered() {
        double[][] cases = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.25, 0.8}, {0.9, 0.1}, {0.3, 0.3}};
        for (double[] st : cases) {
            Vec3 q = bilinear(st[0], st[1]);
            double[] solved = Quad.solveForST(q, A, B, C, N);
            assertNotNull(solved, "no (s, t) found for the point " + q + ", which is p(" + st[0] + ", " + st[1] + ")");
            assertEquals(st[0], solved[0], 1e-9, "s of the point p(" + st[0] + ", " + st[1] + ") = " + q);
            assertEquals(st[1], solved[1], 1e-9, "t of the point p(" + st[0] + ", " + st[1] + ") = " + q);
        }
    }

    @Test
    @Graded(lab = "raytrace-quad", points = 1, hint = "Step 1: for a parallelogram c = b and the s^2 term vanishes: solve the linear equation")
    void theParallelogramCaseWhereTheQuadraticDegeneratesIsSolved() {
        Vec3 a = new Vec3(3, 0, 0), b = new Vec3(1, 2, 0); // c = b: P3 - P2 = P4 - P1
        for (double[] st : new double[][] {{0.5, 0.5}, {0.2, 0.7}, {1, 1}, {0, 0.4}}) {
            Vec3 q = a.times(st[0]).plus(b.times(st[1]));
            double[] solved = Quad.solveForST(q, a, b, b, N);
            assertNotNull(solved, "no (s, t) found on the parallelogram for p(" + st[0] + ", " + st[1] + ")");
            assertEquals(st[0], solved[0], 1e-12, "s on the parallelogram");
            assertEquals(st[1], solved[1], 1e-12, "t on the parallelogram");
        }
    }

    @Test
    void aRayHitsTheQuadInsideAndMissesOutsideAndGetsTheCornersTextureCoordinates() {
        Quad quad = new Quad(List.of(P1, P2, P3, P4));
        Hit hit = new Hit();
        Vec3 inside = bilinear(0.25, 0.8);
        Ray ray = new Ray(inside.plus(new Vec3(0, 0, 5)), new Vec3(0, 0, -1));
        assertTrue(quad.intersect(0, ray, 0, hit));
        assertEquals(5, hit.t, 1e-12);
        SurfacePoint sp = new SurfacePoint();
        quad.surface(ray, hit, sp);
        assertEquals(0.25, sp.u, 1e-9);
        assertEquals(0.8, sp.v, 1e-9);
        assertFalse(quad.intersect(0, new Ray(new Vec3(3.8, 1.9, 5), new Vec3(0, 0, -1)), 0, hit.reset(Double.POSITIVE_INFINITY)),
                "(3.8, 1.9) lies outside the edge P2 P3");
        assertThrows(IllegalArgumentException.class, () -> new Quad(List.of(P1, P2, new Vec3(3, 2, 1), P4)), "corners not in one plane");
        assertThrows(IllegalArgumentException.class, () -> new Quad(List.of(P1, P3, P2, P4)), "corners not in order around the quad");
    }
}
