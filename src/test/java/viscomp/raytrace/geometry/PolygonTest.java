package viscomp.raytrace.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

@Tag("raytrace-polygon")
class PolygonTest {
    /** An L shape (concave) in the plane z = 0: the unit square's notch (0.5..1, 0.5..1) is cut out. */
    private static final double[] LX = {0, 1, 1, 0.5, 0.5, 0};
    private static final double[] LY = {0, 0, 0.5, 0.5, 1, 1};

    private static double[] reversed(double[] a) {
        double[] r = new double[a.length];
        for (int i = 0; i < a.length; i++) r[i] = a[a.length - 1 - i];
        return r;
    }

    @Test
    @Graded(lab = "raytrace-polygon", points = 2, hint = "Step 1: the even-odd rule; count crossings of a ray from the point")
    void pointsInAConcavePolygonAreInsideAndPointsInItsNotchAreNot() {
        for (boolean flip : new boolean[] {false, true}) {
            double[] xs = flip ? reversed(LX) : LX, ys = flip ? reversed(LY) : LY;
            String winding = flip ? "clockwise" : "counter-clockwise";
            assertTrue(Polygon.containsPoint(xs, ys, 0.25, 0.25), "(0.25, 0.25) is inside the L shape (" + winding + ")");
            assertTrue(Polygon.containsPoint(xs, ys, 0.25, 0.75), "(0.25, 0.75) is inside the L's upright (" + winding + ")");
            assertTrue(Polygon.containsPoint(xs, ys, 0.75, 0.25), "(0.75, 0.25) is inside the L's foot (" + winding + ")");
            assertFalse(Polygon.containsPoint(xs, ys, 0.75, 0.75), "(0.75, 0.75) is in the L's notch, outside (" + winding + ")");
            assertFalse(Polygon.containsPoint(xs, ys, 1.5, 0.25), "(1.5, 0.25) is right of the polygon (" + winding + ")");
            assertFalse(Polygon.containsPoint(xs, ys, -0.1, 0.5), "(-0.1, 0.5) is left of the polygon (" + winding + ")");
        }
    }

    @Test
    @Graded(lab = "raytrace-polygon", points = 1, hint = "Step 1: after the plane test (raytrace-plane), is the hit point inside the polygon?")
    void aRayHitsAConcavePolygonOnlyWhereItIs() {
        List<Vec3> corners = new ArrayList<>();
        for (int i = 0; i < LX.length; i++) corners.add(new Vec3(LX[i], LY[i], -2));
        for (boolean flip : new boolean[] {false, true}) {
            List<Vec3> c = new ArrayList<>(corners);
            if (flip) Collections.reverse(c);
            Polygon polygon = new Polygon(c);
            Hit hit = new Hit();
            assertTrue(polygon.intersect(0, new Ray(new Vec3(0.25, 0.75, 0), new Vec3(0, 0, -1)), 0, hit),
                    "a ray through (0.25, 0.75) hits the L");
            assertEquals(2, hit.t, 1e-12, "at distance 2");
            assertFalse(polygon.intersect(0, new Ray(new Vec3(0.75, 0.75, 0), new Vec3(0, 0, -1)), 0, hit.reset(Double.POSITIVE_INFINITY)),
                    "a ray through the notch (0.75, 0.75) misses the L");
        }
    }

    @Test
    void aPolygonGivesTextureCoordinatesOverItsExtentAndItsBox() {
        Polygon square = new Polygon(List.of(new Vec3(0, 0, 0), new Vec3(2, 0, 0), new Vec3(2, 2, 0), new Vec3(0, 2, 0)));
        Hit hit = new Hit();
        Ray ray = new Ray(new Vec3(0.5, 1.5, 1), new Vec3(0, 0, -1));
        assertTrue(square.intersect(0, ray, 0, hit));
        SurfacePoint sp = new SurfacePoint();
        square.surface(ray, hit, sp);
        assertEquals(0.25, sp.u, 1e-12);
        assertEquals(0.75, sp.v, 1e-12);
        assertEquals(1, Math.abs(sp.normal.z()), 1e-12);
        assertTrue(square.bounds().contains(new Vec3(2, 2, 0)));
    }
}
