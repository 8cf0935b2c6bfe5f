package viscomp.raytrace.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.bench.ExactSphere;
import viscomp.grading.junit.Graded;
import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

/**
 * Where the slides' sphere forms break and the precision-improved form (Ray Tracing Gems ch. 7) does not: the
 * chapter's own example, a sphere of radius 0.1 at the origin and rays from (-x, 0.095, 0) along +x. The line
 * passes 0.095 from the centre, so it cuts a chord of half-length sqrt(0.01 - 0.009025) = 0.0312 and the first
 * hit is at t = x - 0.0312, whatever x is.
 */
@Tag("raytrace-sphere")
class SpherePrecisionTest {
    private static final double R = 0.1;
    private static final double OFFSET = 0.095;

    private static Ray chapterRay(double x) {
        return new Ray(new Vec3(-x, OFFSET, 0), Vec3.X);
    }

    /** The slides' discriminant (b/2)^2 - ac = (V.(P0 - O))^2 - (V.V)(|P0 - O|^2 - r^2), in doubles, as the algebraic form computes it. */
    private static double textbookDiscriminant(Ray ray, Vec3 centre, double radius) {
        Vec3 f = ray.origin().minus(centre);
        double halfB = ray.direction().dot(f);
        return halfB * halfB - ray.direction().dot(ray.direction()) * (f.dot(f) - radius * radius);
    }

    @Test
    void theTextbookDiscriminantCollapsesToZeroAtTenMillionWhileTheImprovedOneStays() {
        Ray ray = chapterRay(1e7);
        double exact = ExactSphere.of(ray, Vec3.ZERO, R).discriminant();
        assertEquals(9.75e-4, exact, 1e-15, "the exact discriminant r^2 - 0.095^2");
        // x^2 = 1e14 has an ulp of 1/64: the 0.009025 - 0.01 that matters is rounded away, and (b/2)^2 - ac is 0.
        assertEquals(0.0, textbookDiscriminant(ray, Vec3.ZERO, R), "the slides' discriminant at x = 1e7");
        double improved = SphereIntersector.improvedDiscriminant(ray, Vec3.ZERO, R);
        assertEquals(9.75e-4, improved, 1e-16, "the improved discriminant r^2 - |f - (f.V) V|^2 at x = 1e7");

        // What that does to the hits: the algebraic form sees a tangent (t = x, the point (0, 0.095, 0), 0.031 off,
        // 31% of the radius); the geometric form's d^2 rounds up past r^2 and it misses; the improved form is exact.
        double truth = ExactSphere.of(ray, Vec3.ZERO, R).near();
        assertEquals(1e7 - Math.sqrt(9.75e-4), truth, 1e-8);
        double algebraic = SphereIntersector.ALGEBRAIC.nearestHit(ray, Vec3.ZERO, R, 0, Double.POSITIVE_INFINITY);
        assertEquals(1e7, algebraic, "the algebraic form's hit at x = 1e7 (a collapsed discriminant: both roots at t = x)");
        assertEquals(Double.POSITIVE_INFINITY, SphereIntersector.GEOMETRIC.nearestHit(ray, Vec3.ZERO, R, 0, Double.POSITIVE_INFINITY),
                "the geometric form misses at x = 1e7 (d^2 = L.L - t_ca^2 rounds to 1/64 > r^2)");
        double precise = SphereIntersector.PRECISION_IMPROVED.nearestHit(ray, Vec3.ZERO, R, 0, Double.POSITIVE_INFINITY);
        assertEquals(truth, precise, 4 * Math.ulp(truth), "the precision-improved hit at x = 1e7");
    }

    @Test
    void theSlideFormsFailFromAboutAMillionAwayAndTheImprovedFormHoldsToABillion() {
        // The hit point's error along the ray in units of the radius, for x = 10^(k/2).
        StringBuilder table = new StringBuilder(
                String.format(Locale.ROOT, "%12s %14s %14s %14s%n", "x", "algebraic", "geometric", "improved"));
        double firstAlgebraicFailure = Double.NaN, firstGeometricFailure = Double.NaN;
        for (int k = 2; k <= 18; k++) {
            double x = Math.pow(10, k / 2.0);
            Ray ray = chapterRay(x);
            double truth = ExactSphere.of(ray, Vec3.ZERO, R).near();
            double[] error = new double[3];
            SphereIntersector[] forms = {SphereIntersector.ALGEBRAIC, SphereIntersector.GEOMETRIC, SphereIntersector.PRECISION_IMPROVED};
            for (int i = 0; i < 3; i++)
                error[i] = Math.abs(forms[i].nearestHit(ray, Vec3.ZERO, R, 0, Double.POSITIVE_INFINITY) - truth) / R;
            table.append(String.format(Locale.ROOT, "%12.3g %14.3g %14.3g %14.3g%n", x, error[0], error[1], error[2]));
            if (Double.isNaN(firstAlgebraicFailure) && !(error[0] < 0.01)) firstAlgebraicFailure = x;
            if (Double.isNaN(firstGeometricFailure) && !(error[1] < 0.01)) firstGeometricFailure = x;
            assertTrue(error[2] <= 8 * Math.ulp(x) / R, "the improved form at x = " + x + " is off by " + error[2] + " radii\n" + table);
        }
        // A 1% (of r) error in t appears once x^2 ulps are about r^2 / 100: x near 1e6 for r = 0.1.
        assertTrue(firstAlgebraicFailure >= 3e5 && firstAlgebraicFailure <= 1e7,
                "the algebraic form first fails at x = " + firstAlgebraicFailure + "\n" + table);
        assertTrue(firstGeometricFailure >= 3e5 && firstGeometricFailure <= 1e7,
                "the geometric form first fails at x = " + firstGeometricFailure + "\n" + table);
    }

    @Test
    void nearTangencyTheImprovedFormDecidesHitOrMissAsTheExactDiscriminantDoes() {
        // Lines that pass r (1 -+ 10^-k) from the centre, 1e4 away: the exact answer is a hit for -, a miss for +.
        // The improved form must agree while |d - r| > 4 u |P0 - O| (here 4.4e-12, i.e. k < 10 for r = 0.1).
        double x = 1e4, u = Math.ulp(1.0) / 2;
        for (int k = 2; k <= 9; k++) {
            for (int side : new int[] {-1, 1}) {
                double offset = R * (1 + side * Math.pow(10, -k));
                Ray ray = new Ray(new Vec3(-x, offset, 0), Vec3.X);
                ExactSphere exact = ExactSphere.of(ray, Vec3.ZERO, R);
                assertTrue(Math.abs(exact.lineDistance() - R) > 4 * u * x, "the case must be decidable: " + exact);
                boolean hit = SphereIntersector.PRECISION_IMPROVED.nearestHit(ray, Vec3.ZERO, R, 0,
                        Double.POSITIVE_INFINITY) < Double.POSITIVE_INFINITY;
                assertEquals(exact.hits(), hit, "a line " + offset + " from the centre of a sphere of radius " + R + ", from x = -" + x);
            }
        }
    }

    @Test
    @Graded(lab = "raytrace-sphere", points = 2, hint = "Step 3: the precision-improved form's roots come from the stable quadratic; a ray from far away must still hit where the exact root says")
    void thePrecisionImprovedFormFindsBothRootsToTheLastDigitsFarAwayAndCloseUp() {
        for (double x : new double[] {10, 1e4, 1e7}) {
            Ray ray = chapterRay(x);
            double expected = x - Math.sqrt(R * R - OFFSET * OFFSET);
            double t = SphereIntersector.PRECISION_IMPROVED.nearestHit(ray, Vec3.ZERO, R, 0, Double.POSITIVE_INFINITY);
            assertEquals(expected, t, 1e-9 * x,
                    "a sphere of radius 0.1 at the origin, the ray from (-" + x + ", 0.095, 0) along +x: the first hit");
        }
        // 1e-9 in front of a unit sphere, heading for its centre: the roots are 1e-9 and 2 + 1e-9, one tiny, one not.
        // q must add two numbers of one sign; with the wrong sign it is a difference of two nearly equal numbers.
        Ray close = new Ray(new Vec3(0, 0, 1 + 1e-9), new Vec3(0, 0, -1));
        assertEquals(1e-9, SphereIntersector.PRECISION_IMPROVED.nearestHit(close, Vec3.ZERO, 1, 0, Double.POSITIVE_INFINITY), 1e-15,
                "from (0, 0, 1 + 1e-9) towards the unit sphere's centre: the near hit");
        assertEquals(2 + 1e-9, SphereIntersector.PRECISION_IMPROVED.nearestHit(close, Vec3.ZERO, 1, 1e-3, Double.POSITIVE_INFINITY), 1e-12,
                "the same ray with tMin = 1e-3: the far hit, on the other side");
    }

    @Test
    @Graded(lab = "raytrace-sphere", points = 1, hint = "Step 3: of the two roots return the nearer one ahead of the ray (t > tMin), else the farther, else no hit")
    void thePrecisionImprovedFormReturnsTheFarRootFromInsideAndNothingBehind() {
        Vec3 centre = new Vec3(0, 0, -5);
        Ray inside = new Ray(new Vec3(0, 0, -5.5), new Vec3(0, 0, -2)); // direction of length 2: t is in units of it
        assertEquals(0.25, SphereIntersector.PRECISION_IMPROVED.nearestHit(inside, centre, 1, 0, Double.POSITIVE_INFINITY), 1e-12,
                "from inside a unit sphere, 0.5 from the wall ahead (the other root, 1.5 behind, is t = -0.75), with |V| = 2: t = 0.25");
        Ray away = new Ray(new Vec3(0, 0, 0), new Vec3(0, 0, 1));
        assertEquals(Double.POSITIVE_INFINITY,
                SphereIntersector.PRECISION_IMPROVED.nearestHit(away, centre, 1, 0, Double.POSITIVE_INFINITY),
                "the sphere behind the ray is not hit");
        Ray towards = new Ray(new Vec3(0, 0, 0), new Vec3(0, 0, -1));
        assertEquals(4, SphereIntersector.PRECISION_IMPROVED.nearestHit(towards, centre, 1, 0, Double.POSITIVE_INFINITY), 1e-12,
                "straight at it: t = 4");
        assertEquals(6, SphereIntersector.PRECISION_IMPROVED.nearestHit(towards, centre, 1, 4.5, Double.POSITIVE_INFINITY), 1e-12,
                "with tMin = 4.5 the far side, t = 6");
        assertEquals(Double.POSITIVE_INFINITY, SphereIntersector.PRECISION_IMPROVED.nearestHit(towards, centre, 1, 0, 3.9),
                "nothing before tMax = 3.9");
    }
}
