package viscomp.raytrace.render;

import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

/**
 * Where secondary rays (shadow, reflection, refraction) start. Rounding puts a computed hit point slightly
 * off the surface, so a ray started exactly there can hit its own surface again ("shadow acne"). The one
 * remedy, kept in this one place: start the ray a small distance off the surface, along the geometric
 * normal, on the side the ray leaves to.
 */
public final class SecondaryRays {
    private SecondaryRays() {}

    /** The offset in scene units: far above double rounding for scenes of size 1e-3 to 1e5, far below any feature. */
    public static final double EPSILON = 1e-6;

    /** How to choose the offset. Only the fixed epsilon exists yet; a robust, error-bound offset can be added beside it. */
    public enum OriginOffset { FIXED_EPSILON }

    /** A ray from {@code point} in unit direction {@code direction}, its origin moved off the surface with normal {@code geometricNormal}. */
    public static Ray spawn(Vec3 point, Vec3 geometricNormal, Vec3 direction) {
        double side = geometricNormal.dot(direction) >= 0 ? EPSILON : -EPSILON;
        return new Ray(point.plusScaled(geometricNormal, side), direction);
    }

    /** How far a shadow ray looks for occluders towards a light {@code distance} away: short of the light itself. */
    public static double shadowRayLength(double distance) {
        return distance == Double.POSITIVE_INFINITY ? distance : distance - 2 * EPSILON;
    }
}
