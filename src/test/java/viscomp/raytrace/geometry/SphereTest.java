package viscomp.raytrace.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

@Tag("raytrace-sphere")
class SphereTest {
    private static final Vec3 CENTRE = new Vec3(1, 2, -5);
    private static final double R = 2;
    private static final double INF = Double.POSITIVE_INFINITY;

    /** Hits from outside, from inside, tangent, and a sphere behind the origin, for one form. */
    private static void checkTheFourCases(SphereIntersector form) {
        String f = form.id() + " form";
        // From outside, straight at the centre: near root at distance |P0 - O| - r = 5 - 2.
        Ray outside = new Ray(new Vec3(1, 2, 0), new Vec3(0, 0, -1));
        assertEquals(3, form.nearestHit(outside, CENTRE, R, 0, INF), 1e-12,
                f + ": ray from (1,2,0) along -z hits the sphere (centre (1,2,-5), r 2) at t = 3");
        // Off-centre by 1.2: t = 5 - sqrt(r^2 - 1.2^2) = 5 - 1.6.
        Ray offCentre = new Ray(new Vec3(2.2, 2, 0), new Vec3(0, 0, -1));
        assertEquals(3.4, form.nearestHit(offCentre, CENTRE, R, 0, INF), 1e-12,
                f + ": ray 1.2 off the centre hits at t = 5 - sqrt(4 - 1.44) = 3.4");
        // The same ray with a direction 4 long (as a transformed ray may have): t is measured in units of |V|.
        Ray offCentreLong = new Ray(new Vec3(2.2, 2, 0), new Vec3(0, 0, -4));
        assertEquals(3.4 / 4, form.nearestHit(offCentreLong, CENTRE, R, 0, INF), 1e-12,
                f + ": the same ray with direction (0, 0, -4), not unit length, hits at t = 3.4 / 4 (t counts multiples of V)");
        // From inside (the centre): the far root, r away, in any direction.
        Ray inside = new Ray(CENTRE, new Vec3(0.6, 0, 0.8));
        assertEquals(R, form.nearestHit(inside, CENTRE, R, 0, INF), 1e-12, f + ": a ray from the centre leaves the sphere at t = r = 2");
        Ray insideBackwards = new Ray(CENTRE.plus(new Vec3(0, 0, 1.5)), new Vec3(0, 0, 1));
        assertEquals(0.5, form.nearestHit(insideBackwards, CENTRE, R, 0, INF), 1e-12,
                f + ": from inside, 1.5 towards +z from the centre, moving away from the centre (t_ca < 0): leaves at t = 0.5");
        // Tangent: the ray grazes the sphere at distance 5, exactly r from the centre.
        Ray tangent = new Ray(new Vec3(3, 2, 0), new Vec3(0, 0, -1));
        assertEquals(5, form.nearestHit(tangent, CENTRE, R, 0, INF), 1e-6,
                f + ": a tangent ray (passing exactly r from the centre) touches at t = 5");
        // A miss by a little more than r.
        Ray miss = new Ray(new Vec3(3.001, 2, 0), new Vec3(0, 0, -1));
        assertEquals(INF, form.nearestHit(miss, CENTRE, R, 0, INF),
                f + ": a ray passing 2.001 from the centre misses a sphere of radius 2");
        // Behind the origin: the whole sphere lies at negative t.
        Ray away = new Ray(new Vec3(1, 2, 0), new Vec3(0, 0, 1));
        assertEquals(INF, form.nearestHit(away, CENTRE, R, 0, INF), f + ": a sphere behind the ray's origin is not hit");
    }

    @Test
    @Graded(lab = "raytrace-sphere", points = 2, hint = "Step 1: the algebraic form, t^2 + 2V^T(P0 - O)t + (|P0 - O|^2 - r^2) = 0")
    void theAlgebraicFormHitsFromOutsideFromInsideTangentAndNotBehind() {
        checkTheFourCases(SphereIntersector.ALGEBRAIC);
    }

    @Test
    @Graded(lab = "raytrace-sphere", points = 2, hint = "Step 2: the geometric form, L = O - P0, t_ca, d^2, t_hc")
    void theGeometricFormHitsFromOutsideFromInsideTangentAndNotBehind() {
        checkTheFourCases(SphereIntersector.GEOMETRIC);
    }

    @ParameterizedTest
    @EnumSource(SphereIntersector.class)
    void aDirectionThatIsNotUnitLengthGivesTheSameHitPoint(SphereIntersector form) {
        Ray unit = new Ray(new Vec3(2.2, 2, 0), new Vec3(0, 0, -1));
        Ray scaled = new Ray(new Vec3(2.2, 2, 0), new Vec3(0, 0, -4));
        assertEquals(3.4 / 4, form.nearestHit(scaled, CENTRE, R, 0, INF), 1e-12, form.id() + ": t is measured in units of |V|");
        assertEquals(0, unit.at(3.4).minus(scaled.at(form.nearestHit(scaled, CENTRE, R, 0, INF))).length(), 1e-12,
                "the same point on the sphere");
    }

    @Test
    void theTwoFormsAgreeOnRandomRays() {
        SplittableRandom random = new SplittableRandom(167);
        int hits = 0;
        for (int i = 0; i < 20000; i++) {
            Vec3 o = new Vec3(random.nextDouble(-6, 6), random.nextDouble(-6, 6), random.nextDouble(-6, 6));
            Vec3 d = new Vec3(random.nextGaussian(), random.nextGaussian(), random.nextGaussian()).normalized();
            Ray ray = new Ray(o, d);
            double a = SphereIntersector.ALGEBRAIC.nearestHit(ray, CENTRE, R, 0, INF);
            double g = SphereIntersector.GEOMETRIC.nearestHit(ray, CENTRE, R, 0, INF);
            if (a == INF || g == INF) {
                // Only rays within rounding of tangency may disagree about hit or miss.
                double closest = CENTRE.minus(o).cross(d).length();
                if (a != g) assertEquals(R, closest, 1e-9, "the forms disagree on a hit for ray " + ray + " that is not tangent");
                continue;
            }
            hits++;
            assertEquals(a, g, 1e-9 * Math.max(1, a), "the forms disagree on t for ray " + ray);
        }
        assertTrue(hits > 500, "enough of the random rays hit the sphere to compare (" + hits + ")");
    }

    @Test
    void theSphereGivesItsOutwardNormalTextureCoordinatesAndBox() {
        Sphere s = new Sphere(CENTRE, R, SphereIntersector.GEOMETRIC);
        Ray ray = new Ray(new Vec3(1, 2, 0), new Vec3(0, 0, -1));
        Hit hit = new Hit();
        assertTrue(s.intersect(0, ray, 0, hit));
        SurfacePoint sp = new SurfacePoint();
        s.surface(ray, hit, sp);
        assertEquals(new Vec3(0, 0, 1), sp.normal, "the outward normal where the ray enters, facing +z");
        assertEquals(0.5, sp.u, 1e-12, "the point facing +z has s = 0.5");
        assertEquals(0.5, sp.v, 1e-12, "a point on the equator has t = 0.5");
        assertTrue(s.bounds().contains(new Vec3(1, 2, -7)) && s.bounds().contains(new Vec3(3, 4, -3)));
    }
}
