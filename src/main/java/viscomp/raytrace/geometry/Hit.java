package viscomp.raytrace.geometry;

/**
 * The slides' "position t on the ray and the nearest object n": filled in as objects are tested, closer hits
 * replacing farther ones. Mutable and reused (one per recursion level and thread), so testing a primitive
 * allocates nothing. {@link Shape#surface} turns it into a {@link SurfacePoint} once the closest is known.
 */
public final class Hit {
    /** Distance along the ray; set to tMax ("infinity") before the search, and the search only shrinks it. */
    public double t;
    /** Index of the nearest object n in the accelerator's shape list, or -1 while nothing is hit. */
    public int shape;
    /** Which primitive of that shape (a mesh's triangle); 0 for single shapes. */
    public int primitive;
    /** The shape's own parameters at the hit: barycentrics of a triangle, (s, t) of a quad. */
    public double u, v;

    public Hit() { reset(Double.POSITIVE_INFINITY); }

    /** "Initialise position t on the ray to infinity (here tMax) and the nearest object n to empty." */
    public Hit reset(double tMax) {
        t = tMax;
        shape = -1;
        primitive = -1;
        u = v = 0;
        return this;
    }

    public boolean found() { return shape >= 0; }
}
