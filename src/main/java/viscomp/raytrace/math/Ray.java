package viscomp.raytrace.math;

/**
 * The slides' ray P(t) = P0 + tV. Camera and secondary rays have a unit V, so t is a distance; a ray
 * taken into an object's space keeps its V unnormalised, so that t means the same point in both spaces.
 */
public record Ray(Vec3 origin, Vec3 direction) {
    /** P(t) = P0 + tV. */
    public Vec3 at(double t) { return origin.plusScaled(direction, t); }
}
