package viscomp.raytrace.render;

import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Rounding;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.OriginOffset;
import viscomp.raytrace.scene.RenderSettings;

/**
 * Where secondary rays (shadow, reflection, refraction) start. Rounding puts a computed hit point slightly
 * off the surface, so a ray started exactly there can hit its own surface again ("shadow acne"). The remedy,
 * kept in this one place: start the ray a small distance off the surface, along the geometric normal, on the
 * side the ray leaves to. How far is the {@link OriginOffset}:
 * <ul>
 * <li>{@link OriginOffset#FIXED_EPSILON}: a fixed distance (1e-6 by default). Too small for a scene far from
 *     the origin or very large (acne), too large for a small one (light leaks where surfaces touch, shadows
 *     of thin gaps lost);</li>
 * <li>{@link OriginOffset#ERROR_BOUND}: twice a bound on the point's error, which grows with the magnitude
 *     of the coordinates it was computed from (pbrt's offset along the normal, sections 3.9.4 and 3.9.5 of
 *     the third edition), moved away by one more ulp per coordinate so that rounding the sum cannot undo it;</li>
 * <li>{@link OriginOffset#NONE}: none, to show acne.</li>
 * </ul>
 */
public final class SecondaryRays {
    /** The default distance of {@link OriginOffset#FIXED_EPSILON}, in scene units. */
    public static final double EPSILON = RenderSettings.DEFAULT_ORIGIN_EPSILON;

    /**
     * The error-bound mode keeps shadow rays this share of the distance short of the light, so that a surface
     * the light sits on (a lamp on a wall) does not hide it: well above t's relative error, except for a shadow
     * ray within about 1e-6 rad of grazing that surface.
     */
    static final double SHADOW_RAY_SHORTFALL = 1e-9;

    private final OriginOffset offset;
    private final double epsilon;

    public SecondaryRays(OriginOffset offset, double epsilon) {
        this.offset = offset;
        this.epsilon = epsilon;
    }

    /** The offset a scene's settings ask for. */
    public static SecondaryRays of(RenderSettings settings) {
        return new SecondaryRays(settings.originOffset(), settings.originEpsilon());
    }

    /**
     * A bound on how far the point of {@code surface}, reached by {@code ray} at {@code t}, lies from the true
     * surface: the shape's own bound, or P0 + tV's rounding when that is larger (a few ulps of |P0|, t|V| and |P|;
     * 16 roundings allowed for the t the shape computed).
     */
    public static double pointError(Ray ray, double t, SurfacePoint surface) {
        double fromRay = Rounding.gamma(16) * (Rounding.maxAbs(ray.origin()) + Math.abs(t) * Rounding.maxAbs(ray.direction())
                + Rounding.maxAbs(surface.point));
        return Math.max(surface.error, fromRay);
    }

    /**
     * A ray from {@code point} (within {@code pointError} of the surface in each coordinate) in unit direction
     * {@code direction}, its origin moved off the surface with normal {@code geometricNormal} to the side the ray leaves to.
     */
    public Ray spawn(Vec3 point, double pointError, Vec3 geometricNormal, Vec3 direction) {
        double side = geometricNormal.dot(direction) >= 0 ? 1 : -1;
        return switch (offset) {
            case NONE -> new Ray(point, direction);
            case FIXED_EPSILON -> new Ray(point.plusScaled(geometricNormal, side * epsilon), direction);
            case ERROR_BOUND -> new Ray(offsetByError(point, pointError, geometricNormal, side), direction);
        };
    }

    /**
     * pbrt's offset: the point lies in a box of half-width e around the true point; the box reaches
     * e (|n_x| + |n_y| + |n_z|) along the normal, so twice that (the next intersection test errs too) puts the
     * origin on the right side. e is never less than the rounding of the point's own coordinates.
     */
    private static Vec3 offsetByError(Vec3 p, double pointError, Vec3 n, double side) {
        double e = Math.max(pointError, Rounding.gamma(16) * Rounding.maxAbs(p));
        double distance = side * 2 * e * (Math.abs(n.x()) + Math.abs(n.y()) + Math.abs(n.z()));
        return new Vec3(awayFrom(p.x(), distance * n.x()), awayFrom(p.y(), distance * n.y()), awayFrom(p.z(), distance * n.z()));
    }

    /** The farthest {@link #spawn} moves an origin off its surface at {@code point} (coincident surfaces lie within it). */
    public double offsetDistance(Vec3 point, double pointError) {
        double e = Math.max(pointError, Rounding.gamma(16) * Rounding.maxAbs(point));
        return switch (offset) {
            case NONE -> e;
            case FIXED_EPSILON -> Math.max(epsilon, e);
            case ERROR_BOUND -> 2 * e * Math.sqrt(3);
        };
    }

    /** x + delta, rounded one more ulp in delta's direction, so rounding cannot take back part of the move. */
    private static double awayFrom(double x, double delta) {
        double moved = x + delta;
        if (delta > 0) return Math.nextUp(moved);
        if (delta < 0) return Math.nextDown(moved);
        return moved;
    }

    /** How far a shadow ray looks for occluders towards a light {@code distance} away: short of the light itself. */
    public double shadowRayLength(double distance) {
        if (distance == Double.POSITIVE_INFINITY) return distance;
        return switch (offset) {
            case NONE -> distance;
            case FIXED_EPSILON -> distance - 2 * epsilon;
            case ERROR_BOUND -> distance * (1 - SHADOW_RAY_SHORTFALL);
        };
    }
}
