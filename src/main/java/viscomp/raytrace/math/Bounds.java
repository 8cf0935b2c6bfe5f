package viscomp.raytrace.math;

/**
 * An axis-aligned bounding box, the slides' "simple bounding volume": a ray that misses it misses everything
 * inside. Boxes here are conservative: the slab test widens its far distance so rounding never makes it
 * miss a hit that the primitive test would find. An infinite box stands for unbounded shapes (planes).
 */
public record Bounds(Vec3 min, Vec3 max) {
    /** Contains nothing; the neutral element of {@link #union}. */
    public static final Bounds EMPTY = new Bounds(
            new Vec3(Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY),
            new Vec3(Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY));
    /** Contains everything: the box of an infinite plane. */
    public static final Bounds INFINITE = new Bounds(
            new Vec3(Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY),
            new Vec3(Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY));

    /**
     * 1 + 2 gamma(3) with gamma(n) = n u / (1 - n u), u = 2^-53: the factor by which the slab test's far
     * distance is widened so that the rounding of its three operations cannot lose a hit (pbrt's argument).
     */
    public static final double FAR_WIDENING = 1 + 2 * (3 * 0x1p-53 / (1 - 3 * 0x1p-53));

    public static Bounds of(Vec3 a, Vec3 b) { return new Bounds(a.min(b), a.max(b)); }

    public Bounds union(Bounds o) { return new Bounds(min.min(o.min), max.max(o.max)); }

    public Bounds include(Vec3 p) { return new Bounds(min.min(p), max.max(p)); }

    public boolean isEmpty() { return min.x() > max.x() || min.y() > max.y() || min.z() > max.z(); }

    /** False for the box of an unbounded shape. */
    public boolean isBounded() { return isEmpty() || min.isFinite() && max.isFinite(); }

    public Vec3 centre() { return min.plus(max).times(0.5); }

    public Vec3 diagonal() { return max.minus(min); }

    public boolean contains(Vec3 p) {
        return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y()
                && p.z() >= min.z() && p.z() <= max.z();
    }

    /** Grows the box by {@code margin} on every side (for boxes of curved or rounded shapes). */
    public Bounds expanded(double margin) {
        Vec3 d = new Vec3(margin, margin, margin);
        return new Bounds(min.minus(d), max.plus(d));
    }

    /** The box around the 8 transformed corners: conservative for any affine transform. */
    public Bounds transformed(Transform t) {
        if (isEmpty()) return this;
        if (!isBounded()) return INFINITE;
        Bounds b = EMPTY;
        for (int i = 0; i < 8; i++) {
            Vec3 corner = new Vec3((i & 1) == 0 ? min.x() : max.x(), (i & 2) == 0 ? min.y() : max.y(), (i & 4) == 0 ? min.z() : max.z());
            b = b.include(t.point(corner));
        }
        return b;
    }

    /**
     * The slab test: does the ray enter the box somewhere in (tMin, tMax)? For each axis the ray is inside the
     * slab between the two planes for t in [(min - o) / d, (max - o) / d]; the box is the overlap of the three.
     * A zero direction component gives +-infinity, which the comparisons handle (NaN when the origin lies
     * exactly on a slab plane: then the comparisons below keep the interval, which errs on the side of a hit).
     */
    public boolean intersects(Ray ray, double tMin, double tMax) {
        Vec3 o = ray.origin(), d = ray.direction();
        double t0 = tMin, t1 = tMax;
        for (int axis = 0; axis < 3; axis++) {
            double inv = 1 / d.get(axis);
            double tNear = (min.get(axis) - o.get(axis)) * inv;
            double tFar = (max.get(axis) - o.get(axis)) * inv;
            if (tNear > tFar) { double s = tNear; tNear = tFar; tFar = s; }
            tFar *= FAR_WIDENING;
            if (tNear > t0) t0 = tNear;
            if (tFar < t1) t1 = tFar;
            if (t0 > t1) return false;
        }
        return true;
    }
}
