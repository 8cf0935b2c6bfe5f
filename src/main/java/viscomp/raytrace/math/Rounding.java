package viscomp.raytrace.math;

/**
 * Bounds on the rounding of double arithmetic, for code that must know how far a computed number may be from
 * the exact one (pbrt's "gamma" notation, from Higham, Accuracy and Stability of Numerical Algorithms, 3.1).
 */
public final class Rounding {
    private Rounding() {}

    /** u: half an ulp of 1, the largest relative error of one rounding (2^-53). */
    public static final double UNIT_ROUNDOFF = Math.ulp(1.0) / 2;

    /** gamma_n = n u / (1 - n u): a bound on the relative error of n roundings in a row. */
    public static double gamma(int n) {
        return n * UNIT_ROUNDOFF / (1 - n * UNIT_ROUNDOFF);
    }

    /** The largest absolute coordinate of v (its infinity norm). */
    public static double maxAbs(Vec3 v) {
        return Math.max(Math.abs(v.x()), Math.max(Math.abs(v.y()), Math.abs(v.z())));
    }
}
