package viscomp.raytrace.material;

import viscomp.raytrace.math.Vec3;

/** "Compute perfect reflection vector r of d at t": the angle of incidence equals the angle of reflection. */
public final class Reflection {
    private Reflection() {}

    /** r = d - 2 (d.N) N, for a unit normal N (either side). */
    public static Vec3 reflect(Vec3 d, Vec3 n) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Ray tracer (raytrace-recursion) step 1: the perfect reflection of d about N");
        return d.minus(n.times(2 * d.dot(n)));
        // END SOLUTION
    }
}
