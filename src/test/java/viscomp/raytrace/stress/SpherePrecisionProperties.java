package viscomp.raytrace.stress;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.Tag;

import viscomp.bench.ExactSphere;
import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

/**
 * The precision-improved sphere form against the 60-digit reference ({@link ExactSphere}), for radii from
 * 1e-4 to 1e4, centres anywhere within 1e4 of the origin, and ray origins up to 1e8 from the centre. The
 * stated bounds (u = 2^-53; t_hc the half chord; d the line's distance from the centre):
 * <ul>
 * <li>the first hit ahead, t, has relative error at most 8 u (1 + r |P0 - O| / (t t_hc)): a few ulps, except
 *     where the ray grazes the sphere (t_hc small), where the exact t itself depends that strongly on the input;</li>
 * <li>hit or miss is decided as the exact discriminant decides it whenever |d - r| > 4 u |P0 - O|: the line's
 *     distance from the centre cannot be known better than the origin's rounding, u |P0 - O|.</li>
 * </ul>
 * (Measured over 200,000 random cases: at most 2.9 u (1 + ...) and 1.0 u |P0 - O|. The slides' forms need
 * u |P0 - O|^2 / r in place of the second bound: 1e7 times worse for a sphere of radius 1e-4 seen from 1e8.)
 *
 * <p>Instructor-only ({@code hidden}): in the student skeleton these properties would run into the stubbed
 * formulas, and jqwik, unlike the Jupiter tests, cannot report that as "not done yet".
 */
@Tag("hidden")
@Tag("raytrace-sphere")
class SpherePrecisionProperties {
    private static final double U = Math.ulp(1.0) / 2;

    /** A sphere and a ray aimed at it from outside or inside. */
    record Case(Vec3 centre, double radius, Ray ray) {
        @Override
        public String toString() {
            return "sphere at " + centre + " radius " + radius + ", ray from " + ray.origin() + " along " + ray.direction();
        }
    }

    private static Arbitrary<Vec3> unitVectors() {
        return Combinators.combine(uniform(-1, 1), uniform(0, 2 * Math.PI))
                .as((z, phi) -> new Vec3(Math.sqrt(1 - z * z) * Math.cos(phi), Math.sqrt(1 - z * z) * Math.sin(phi), z));
    }

    /** Uniform in [lo, hi] (jqwik's decimal doubles, at 15 digits, mapped onto the interval). */
    static Arbitrary<Double> uniform(double lo, double hi) {
        return Arbitraries.doubles().between(0, 1).ofScale(15).map(x -> lo + (hi - lo) * x);
    }

    /** Log-uniform in [lo, hi]: every decade as likely. */
    static Arbitrary<Double> logUniform(double lo, double hi) {
        return uniform(Math.log10(lo), Math.log10(hi)).map(e -> Math.pow(10, e));
    }

    /**
     * Rays aimed at a point a share {@code impact} of the radius from the centre (in the plane through it), from
     * a distance between 1.001 r and 1e8 (or, for {@code inside}, from within the sphere).
     */
    private static Arbitrary<Case> cases(Arbitrary<Double> impact, boolean inside) {
        Arbitrary<Double> radius = logUniform(1e-4, 1e4);
        Arbitrary<Vec3> centre = Combinators.combine(unitVectors(), logUniform(1e-3, 1e4)).as(Vec3::times);
        Arbitrary<Double> distanceShare = inside ? uniform(0.001, 0.999) : logUniform(1.001, 1e12);
        return Combinators.combine(radius, centre, unitVectors(), unitVectors(), distanceShare, impact).as((r, c, back, side, share, b) -> {
            double distance = Math.min(share * r, 1e8);
            if (!inside) distance = Math.max(distance, 1.001 * r);
            Vec3 origin = c.plus(back.times(distance));
            Vec3 perpendicular = side.minus(back.times(side.dot(back)));
            perpendicular = perpendicular.lengthSquared() > 1e-12
                    ? perpendicular.normalized()
                    : back.cross(Vec3.Z.cross(back).lengthSquared() > 0.1 ? Vec3.Z : Vec3.X).normalized();
            Vec3 target = c.plus(perpendicular.times(b * r));
            return new Case(c, r, new Ray(origin, target.minus(origin).normalized()));
        });
    }

    @Provide
    Arbitrary<Case> raysThatHit() {
        return cases(uniform(0, 0.999), false);
    }

    @Provide
    Arbitrary<Case> raysFromInside() {
        return cases(uniform(0, 1), true);
    }

    @Provide
    Arbitrary<Case> raysNearTangency() {
        // Impact parameters r (1 -+ 10^-k), k from 1 to 15: hits and misses within a hair of the tangent.
        return cases(Combinators.combine(Arbitraries.of(-1.0, 1.0), uniform(-15, -1))
                .as((sign, e) -> 1 + sign * Math.pow(10, e)), false);
    }

    @Property(tries = 1500)
    void theFirstHitFromOutsideIsWithinTheStatedRelativeErrorOfTheExactRoot(@ForAll("raysThatHit") Case c) {
        checkFirstHit(c);
    }

    @Property(tries = 800)
    void theFirstHitFromInsideIsWithinTheStatedRelativeErrorOfTheExactRoot(@ForAll("raysFromInside") Case c) {
        checkFirstHit(c);
    }

    @Property(tries = 1500)
    void nearTangencyHitOrMissIsDecidedAsTheExactDiscriminantDecidesIt(@ForAll("raysNearTangency") Case c) {
        ExactSphere exact = ExactSphere.of(c.ray(), c.centre(), c.radius());
        double distance = c.ray().origin().minus(c.centre()).length();
        if (!(Math.abs(exact.lineDistance() - c.radius()) > 4 * U * distance)) return; // undecidable in doubles: no claim
        double t = SphereIntersector.PRECISION_IMPROVED.nearestHit(c.ray(), c.centre(), c.radius(), 0, Double.POSITIVE_INFINITY);
        boolean hit = t < Double.POSITIVE_INFINITY;
        if (hit != exact.hits()) {
            throw new AssertionError("expected " + (exact.hits() ? "a hit" : "a miss") + " but the precision-improved form says "
                    + (hit ? "hit at t = " + t : "miss") + ": the line passes " + exact.lineDistance() + " from the centre; " + c);
        }
        if (hit) checkFirstHit(c);
    }

    private static void checkFirstHit(Case c) {
        ExactSphere exact = ExactSphere.of(c.ray(), c.centre(), c.radius());
        double expected = exact.firstAhead();
        if (Double.isNaN(expected)) return;
        double t = SphereIntersector.PRECISION_IMPROVED.nearestHit(c.ray(), c.centre(), c.radius(), 0, Double.POSITIVE_INFINITY);
        double distance = c.ray().origin().minus(c.centre()).length();
        double bound = 8 * U * (1 + c.radius() * distance / (expected * exact.halfChord()));
        double relative = Math.abs(t - expected) / expected;
        if (!(relative <= bound)) {
            throw new AssertionError("expected t = " + expected + " (60 digits, rounded) within a relative " + bound + ", but was " + t
                    + " (relative error " + relative + ", " + relative / U + " u): " + c);
        }
    }
}
