package viscomp.raytrace.geometry;

import viscomp.KebabCase;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

/**
 * The two ways the slides intersect a ray with a sphere, and a third that keeps its precision far away.
 * Each returns the nearest t with tMin < t < tMax, or {@link Double#POSITIVE_INFINITY} when there is none.
 * V need not be unit length (rays taken into an object's space are not), so all forms carry V.V where the
 * slides assume 1.
 *
 * <p>Why a third: both slide forms subtract two nearly equal squares when the ray starts far from the sphere
 * (b^2 - ac, or L^T L - t_ca^2, each about distance^2 while their difference is about r^2), so in double
 * precision they lose everything once distance^2 / r^2 passes 1 / 2^-53: a sphere of radius 0.1 seen from
 * 1e7 away is hit at the wrong place or missed. {@link #PRECISION_IMPROVED} takes the discriminant from a
 * vector of length about r and the roots from the stable quadratic, so nothing large is subtracted.
 */
public enum SphereIntersector {
    /** Substitute the ray into ||P - O||^2 - r^2 = 0 and solve the quadratic in t. */
    ALGEBRAIC {
        @Override
        public double nearestHit(Ray ray, Vec3 centre, double radius, double tMin, double tMax) {
            return algebraic(ray, centre, radius, tMin, tMax);
        }
    },
    /** Project the centre onto the ray (t_ca), then step back and forth by the half chord t_hc. */
    GEOMETRIC {
        @Override
        public double nearestHit(Ray ray, Vec3 centre, double radius, double tMin, double tMax) {
            return geometric(ray, centre, radius, tMin, tMax);
        }
    },
    /**
     * Ray Tracing Gems, ch. 7 (Haines, Guenther and Akenine-Moeller 2019, "Precision Improvements for
     * Ray/Sphere Intersection"): the discriminant from the vector difference f - (f.V / V.V) V, the roots from
     * the stable quadratic q = -(halfB + sign(halfB) sqrt(D)), t0 = c / q, t1 = q / a (for a t^2 + 2 halfB t + c = 0,
     * D = halfB^2 - a c; {@link #stableRoots}).
     */
    PRECISION_IMPROVED {
        @Override
        public double nearestHit(Ray ray, Vec3 centre, double radius, double tMin, double tMax) {
            return precisionImproved(ray, centre, radius, tMin, tMax);
        }
    };

    public abstract double nearestHit(Ray ray, Vec3 centre, double radius, double tMin, double tMax);

    /** The name on the command line and in scene files ({@code algebraic}, {@code geometric}, {@code precision-improved}). */
    public String id() {
        return KebabCase.of(this);
    }

    /** The form of a command-line or scene-file name, or null. */
    public static SphereIntersector byId(String id) {
        for (SphereIntersector s : values()) if (s.id().equals(id)) return s;
        return null;
    }

    /**
     * Algebraic: ||P0 + tV - O||^2 - r^2 = 0 gives (V.V) t^2 + 2 V.(P0 - O) t + (||P0 - O||^2 - r^2) = 0
     * (the slide's t^2 + 2V^T(P0 - O)t + ... with V.V = 1).
     */
    static double algebraic(Ray ray, Vec3 centre, double radius, double tMin, double tMax) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Ray tracer (raytrace-sphere) step 1: solve the slide's quadratic for t (algebraic form)");
        Vec3 v = ray.direction();
        Vec3 p0MinusO = ray.origin().minus(centre);
        double a = v.dot(v);
        double halfB = v.dot(p0MinusO); // the slide's V^T(P0 - O), half the linear coefficient
        double c = p0MinusO.dot(p0MinusO) - radius * radius; // ||P0 - O||^2 - r^2
        double discriminant = halfB * halfB - a * c;
        if (discriminant < 0) return Double.POSITIVE_INFINITY; // the line misses the sphere
        double root = Math.sqrt(discriminant);
        double tNear = (-halfB - root) / a;
        double tFar = (-halfB + root) / a;
        if (tNear > tMin && tNear < tMax) return tNear;
        if (tFar > tMin && tFar < tMax) return tFar; // P0 inside the sphere: the far root
        return Double.POSITIVE_INFINITY;
        // END SOLUTION
    }

    /**
     * Geometric: L = O - P0, t_ca = L^T V; d^2 = L^T L - t_ca^2; if d > r, no intersection;
     * t_hc = sqrt(r^2 - d^2), t = t_ca - t_hc and t_ca + t_hc.
     */
    static double geometric(Ray ray, Vec3 centre, double radius, double tMin, double tMax) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Ray tracer (raytrace-sphere) step 2: L, t_ca, d^2 and t_hc as on the slide (geometric form)");
        double vLength = ray.direction().length();
        Vec3 v = ray.direction().times(1 / vLength); // the slide's V is a unit vector
        Vec3 l = centre.minus(ray.origin()); // L = O - P0
        double tca = l.dot(v); // t_ca = L^T V
        double l2 = l.dot(l);
        double r2 = radius * radius;
        boolean originOutside = l2 > r2;
        // The slide's "if t_ca < 0, no intersection" holds only when P0 lies outside (from inside, the far root is ahead)
        // and only t > 0 is asked for: with tMin < 0 a sphere behind the origin is hit at negative t.
        if (tca < 0 && originOutside && tMin >= 0) return Double.POSITIVE_INFINITY;
        double d2 = l2 - tca * tca; // d^2 = L^T L - t_ca^2
        if (d2 > r2) return Double.POSITIVE_INFINITY; // d > r: no intersection
        double thc = Math.sqrt(r2 - d2); // t_hc = sqrt(r^2 - d^2)
        // t was measured along the unit V; divide by ||V|| to measure it along the ray's own V.
        double tNear = (tca - thc) / vLength;
        double tFar = (tca + thc) / vLength;
        if (tNear > tMin && tNear < tMax) return tNear;
        if (tFar > tMin && tFar < tMax) return tFar;
        return Double.POSITIVE_INFINITY;
        // END SOLUTION
    }

    /**
     * Precision-improved (RTG ch. 7). With f = P0 - O, the quadratic is (V.V) t^2 + 2 (f.V) t + (f.f - r^2) = 0.
     * Its discriminant (b/2)^2 - ac equals (V.V) (r^2 - |l|^2), where l = f - (f.V / V.V) V runs from the centre
     * to the point of the line nearest to it: |l| is at most about r for any ray that can hit, however far
     * away P0 is, so r^2 - l.l keeps its digits where (f.V)^2 - (V.V)(f.f - r^2) cancels them.
     */
    static double precisionImproved(Ray ray, Vec3 centre, double radius, double tMin, double tMax) {
        Vec3 v = ray.direction();
        Vec3 f = ray.origin().minus(centre); // f = P0 - O
        double a = v.dot(v);
        double halfB = f.dot(v); // b/2 = f.V
        double c = f.dot(f) - radius * radius; // |f|^2 - r^2: exact enough, it is divided, never subtracted from
        Vec3 l = f.minus(v.times(halfB / a)); // the centre's perpendicular to the line
        double discriminant = a * (radius * radius - l.dot(l)); // (b/2)^2 - ac, from a vector of length about r
        if (!(discriminant >= 0)) return Double.POSITIVE_INFINITY; // a miss (NaN too: a direction of length 0)
        return stableRoots(a, halfB, c, discriminant, tMin, tMax);
    }

    /**
     * The stable quadratic for a t^2 + 2 halfB t + c = 0 with discriminant D = halfB^2 - a c:
     * q = -(halfB + sign(halfB) sqrt(D)) adds two numbers of one sign (no cancellation), then t0 = c / q and
     * t1 = q / a (their product is c / a). Returns the nearer root in (tMin, tMax), else the farther, else infinity.
     */
    static double stableRoots(double a, double halfB, double c, double discriminant, double tMin, double tMax) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Ray tracer (raytrace-sphere) step 3: the two roots by the stable quadratic (precision-improved form)");
        double q = -(halfB + Math.copySign(Math.sqrt(discriminant), halfB));
        if (q == 0) return 0 > tMin && 0 < tMax ? 0 : Double.POSITIVE_INFINITY; // halfB = 0, D = 0, so c = 0: t = 0 twice
        double t0 = c / q, t1 = q / a;
        double tNear = Math.min(t0, t1), tFar = Math.max(t0, t1);
        if (tNear > tMin && tNear < tMax) return tNear;
        if (tFar > tMin && tFar < tMax) return tFar; // P0 inside the sphere: the far root
        return Double.POSITIVE_INFINITY;
        // END SOLUTION
    }

    /** The discriminant (b/2)^2 - ac as {@link #PRECISION_IMPROVED} computes it (for tests and the benchmark). */
    public static double improvedDiscriminant(Ray ray, Vec3 centre, double radius) {
        Vec3 v = ray.direction();
        Vec3 f = ray.origin().minus(centre);
        double a = v.dot(v);
        Vec3 l = f.minus(v.times(f.dot(v) / a));
        return a * (radius * radius - l.dot(l));
    }
}
