package viscomp.raytrace.geometry;

import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

/**
 * The two ways the slides intersect a ray with a sphere. Both return the nearest t with tMin < t < tMax, or
 * {@link Double#POSITIVE_INFINITY} when there is none. V need not be unit length (rays taken into an
 * object's space are not), so both forms carry V.V where the slides assume 1.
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
    };

    public abstract double nearestHit(Ray ray, Vec3 centre, double radius, double tMin, double tMax);

    /** The name on the command line and in scene files ({@code algebraic}, {@code geometric}). */
    public String id() { return name().toLowerCase(java.util.Locale.ROOT); }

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
        double halfB = v.dot(p0MinusO);                          // the slide's V^T(P0 - O), half the linear coefficient
        double c = p0MinusO.dot(p0MinusO) - radius * radius;     // ||P0 - O||^2 - r^2
        double discriminant = halfB * halfB - a * c;
        if (discriminant < 0) return Double.POSITIVE_INFINITY;   // the line misses the sphere
        double root = Math.sqrt(discriminant);
        double tNear = (-halfB - root) / a;
        double tFar = (-halfB + root) / a;
        if (tNear > tMin && tNear < tMax) return tNear;
        if (tFar > tMin && tFar < tMax) return tFar;              // P0 inside the sphere: the far root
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
        Vec3 v = ray.direction().times(1 / vLength);             // the slide's V is a unit vector
        Vec3 l = centre.minus(ray.origin());                     // L = O - P0
        double tca = l.dot(v);                                   // t_ca = L^T V
        double l2 = l.dot(l);
        double r2 = radius * radius;
        boolean originOutside = l2 > r2;
        // The slide's "if t_ca < 0, no intersection" holds only when P0 lies outside: from inside, the far root is ahead.
        if (tca < 0 && originOutside) return Double.POSITIVE_INFINITY;
        double d2 = l2 - tca * tca;                              // d^2 = L^T L - t_ca^2
        if (d2 > r2) return Double.POSITIVE_INFINITY;            // d > r: no intersection
        double thc = Math.sqrt(r2 - d2);                         // t_hc = sqrt(r^2 - d^2)
        // t was measured along the unit V; divide by ||V|| to measure it along the ray's own V.
        double tNear = (tca - thc) / vLength;
        double tFar = (tca + thc) / vLength;
        if (tNear > tMin && tNear < tMax) return tNear;
        if (tFar > tMin && tFar < tMax) return tFar;
        return Double.POSITIVE_INFINITY;
        // END SOLUTION
    }
}
