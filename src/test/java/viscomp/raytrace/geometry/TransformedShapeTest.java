package viscomp.raytrace.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Transform;
import viscomp.raytrace.math.Vec3;

@Tag("raytrace-transform")
class TransformedShapeTest {
    /** The unit sphere scaled to the ellipsoid x^2/9 + y^2 + z^2/4 = 1 and moved to (1, 0, -10). */
    private static final Transform M = Transform.translate(1, 0, -10).times(Transform.scale(3, 1, 2));
    private static final TransformedShape ELLIPSOID = new TransformedShape(new Sphere(Vec3.ZERO, 1, SphereIntersector.GEOMETRIC), M);

    /** A spy in object space: it records the ray it is given, "hits" at t = 4 and reports the object-space normal (0, 1, 0). */
    private static final class Spy implements Shape {
        Ray seen;

        @Override
        public viscomp.raytrace.math.Bounds bounds() { return new viscomp.raytrace.math.Bounds(new Vec3(-1, -1, -1), new Vec3(1, 1, 1)); }

        @Override
        public boolean intersect(int primitive, Ray ray, double tMin, Hit hit) {
            seen = ray;
            if (!(4 < hit.t)) return false;
            hit.t = 4;
            return true;
        }

        @Override
        public void surface(Ray ray, Hit hit, SurfacePoint out) {
            out.set(ray.at(hit.t), new Vec3(1, 1, 0).normalized(), 0, 0, Vec3.X, Vec3.Z);
        }
    }

    @Test
    @Graded(lab = "raytrace-transform", points = 2, hint = "Step 1: origin by M^-1 as a point, direction by M^-1 as a vector (no translation)")
    void aRayIsTakenIntoObjectSpaceByTheInverseTransform() {
        Ray world = new Ray(new Vec3(1, 0, 0), new Vec3(0, 0, -1));
        Ray object = ELLIPSOID.toObjectSpace(world);
        assertEquals(0, object.origin().minus(new Vec3(0, 0, 5)).length(), 1e-12,
                "the world point (1,0,0) in object space is M^-1 (1,0,0) = (0, 0, 5), but was " + object.origin());
        assertEquals(0, object.direction().minus(new Vec3(0, 0, -0.5)).length(), 1e-12,
                "the direction (0,0,-1) in object space is (0, 0, -1/2): scaled, not translated; but was " + object.direction());
        Spy spy = new Spy();
        TransformedShape placed = new TransformedShape(spy, M);
        Hit hit = new Hit();
        assertTrue(placed.intersect(0, world, 0, hit));
        assertEquals(0, spy.seen.origin().minus(new Vec3(0, 0, 5)).length(), 1e-12, "the shape is given the object-space ray");
        assertEquals(4, hit.t, "t is the same in both spaces (the direction is not renormalised)");
    }

    @Test
    @Graded(lab = "raytrace-transform", points = 2, hint = "Step 2: normals go back by the inverse transpose (M^-1)^T, then normalise")
    void aNormalComesBackByTheInverseTranspose() {
        // The unit sphere's normal at 40 degrees round its equator, on the ellipsoid x^2/9 + y^2 + z^2/4 = 1:
        // the gradient there is (2 cos a / 3, 2 sin a, 0). Transforming the normal like a vector (by M) would give (3 cos a, sin a, 0): wrong.
        double a = Math.toRadians(40);
        Vec3 n = ELLIPSOID.normalToWorld(new Vec3(Math.cos(a), Math.sin(a), 0));
        Vec3 expected = new Vec3(Math.cos(a) / 3, Math.sin(a), 0).normalized();
        assertEquals(0, n.minus(expected).length(), 1e-12,
                "the world normal at 40 degrees round the ellipse should be " + expected + " but was " + n);
        assertEquals(1, n.length(), 1e-12, "normals come back unit length");
        // A shear x' = x + 2y, whose M^-1 is not symmetric: it slides the plane y = 0 along itself, so its normal stays +y.
        Transform shear = Transform.ofMatrix(new double[] {1, 2, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0});
        Vec3 sheared = new TransformedShape(new Spy(), shear).normalToWorld(Vec3.Y);
        assertEquals(0, sheared.minus(Vec3.Y).length(), 1e-12,
                "the normal (0, 1, 0) of the plane y = 0 under the shear x' = x + 2y should stay (0, 1, 0) but was " + sheared);
        TransformedShape placed = new TransformedShape(new Spy(), M);
        Hit hit = new Hit();
        Ray world = new Ray(new Vec3(1, 0, 0), new Vec3(0, 0, -1));
        assertTrue(placed.intersect(0, world, 0, hit));
        SurfacePoint sp = new SurfacePoint();
        placed.surface(world, hit, sp);
        Vec3 spyNormal = new Vec3(1.0 / 3, 1, 0).normalized(); // (M^-1)^T (1, 1, 0)/sqrt 2, normalised
        assertEquals(0, sp.normal.minus(spyNormal).length(), 1e-12, "the surface normal (1,1,0)/sqrt(2) in object space, in world space");
        assertEquals(0, sp.point.minus(world.at(4)).length(), 1e-12, "the hit point comes back to world space by M");
    }

    @Test
    void theEllipsoidIsHitAtTheAnalyticDistancesWithTheGradientAsItsNormal() {
        Ray world = new Ray(new Vec3(1, 0, 0), new Vec3(0, 0, -1));
        Hit hit = new Hit();
        assertTrue(ELLIPSOID.intersect(0, world, 0, hit), "the ray along -z from (1,0,0) hits the ellipsoid");
        assertEquals(8, hit.t, 1e-12, "the ellipsoid's front (z semi-axis 2, centre z = -10) is 8 away");
        Ray side = new Ray(new Vec3(-5, 0, -10), new Vec3(1, 0, 0));
        assertTrue(ELLIPSOID.intersect(0, side, 0, hit.reset(Double.POSITIVE_INFINITY)));
        assertEquals(3, hit.t, 1e-12, "along x the semi-axis is 3: from x = -5 the surface at x = -2 is 3 away");
        assertFalse(ELLIPSOID.intersect(0, new Ray(new Vec3(1, 1.01, 0), new Vec3(0, 0, -1)), 0, hit.reset(Double.POSITIVE_INFINITY)),
                "y semi-axis is 1: a ray at y = 1.01 misses");
        double a = Math.toRadians(40);
        Ray ray = new Ray(new Vec3(1 + 3 * Math.cos(a) + 5, Math.sin(a), -10), new Vec3(-1, 0, 0));
        assertTrue(ELLIPSOID.intersect(0, ray, 0, hit.reset(Double.POSITIVE_INFINITY)));
        SurfacePoint sp = new SurfacePoint();
        ELLIPSOID.surface(ray, hit, sp);
        assertEquals(0, sp.normal.minus(new Vec3(Math.cos(a) / 3, Math.sin(a), 0).normalized()).length(), 1e-9,
                "the surface normal at the hit");
    }

    @Test
    void nestedTransformsApplyTheInnerOneFirst() {
        // Scale by 2, then rotate 90 degrees about z, then translate: (1, 0, 0) -> (2, 0, 0) -> (0, 2, 0) -> (5, 2, 0).
        Transform m = Transform.translate(5, 0, 0).times(Transform.rotate(Vec3.Z, 90)).times(Transform.scale(2, 2, 2));
        Vec3 p = m.point(new Vec3(1, 0, 0));
        assertEquals(0, p.minus(new Vec3(5, 2, 0)).length(), 1e-12, "the point " + p);
        assertEquals(0, m.inversePoint(p).minus(new Vec3(1, 0, 0)).length(), 1e-12, "the inverse undoes it");
        assertEquals(0, m.vector(Vec3.X).minus(new Vec3(0, 2, 0)).length(), 1e-12, "directions ignore the translation");
    }
}
