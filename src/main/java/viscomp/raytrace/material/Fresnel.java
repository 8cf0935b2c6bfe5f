package viscomp.raytrace.material;

import java.util.Locale;

/**
 * The Fresnel reflectance, the share of light a dielectric boundary reflects (1 - F is refracted, so the two weights
 * sum to 1), in two forms a material chooses between ({@code fresnel: schlick | exact}):
 * <ul>
 * <li>Schlick's approximation F = R0 + (1 - R0)(1 - cos(theta))^5 with R0 = ((n1 - n2) / (n1 + n2))^2, theta measured on
 *     the side of the less dense medium: one power, no division but R0's;</li>
 * <li>the exact dielectric Fresnel equations for unpolarised light, the average of the s- and p-polarised reflectances
 *     R_s = ((n1 cos(theta1) - n2 cos(theta2)) / (n1 cos(theta1) + n2 cos(theta2)))^2 and
 *     R_p = ((n1 cos(theta2) - n2 cos(theta1)) / (n1 cos(theta2) + n2 cos(theta1)))^2. R_p is 0 at Brewster's angle.</li>
 * </ul>
 * Both equal R0 head on and 1 at grazing incidence; between, Schlick's is off by up to a few hundredths for glass
 * (docs/robustness.md has the numbers, {@code bench rt-fresnel} measures them).
 */
public final class Fresnel {
    private Fresnel() {}

    /** How a material weights reflection against refraction. */
    public enum Form {
        /** The material's fixed k_r and k_t (the lecture's Whitted weights). */
        NONE,
        /** Schlick's approximation ({@link #schlick}). */
        SCHLICK,
        /** The exact unpolarised dielectric equations ({@link #exact}). */
        EXACT;

        /** The name in a scene file. */
        public String id() { return name().toLowerCase(Locale.ROOT); }

        /**
         * The reflectance at a boundary from index n1 to n2. Where n1 = n2 there is no boundary and nothing is
         * reflected (Schlick's formula would still give (1 - cos)^5 at grazing angles).
         */
        public double reflectance(double n1, double n2, double cosIncident, double cosTransmitted) {
            if (n1 == n2) return 0;
            return switch (this) {
                case NONE -> 0;
                case SCHLICK -> schlick(n1, n2, cosIncident, cosTransmitted);
                case EXACT -> exact(n1, n2, cosIncident, cosTransmitted);
            };
        }
    }

    /**
     * @param cosIncident cos(theta1), on the side the light arrives from (index n1)
     * @param cosTransmitted cos(theta2) of the refracted ray (index n2)
     */
    public static double schlick(double n1, double n2, double cosIncident, double cosTransmitted) {
        double r0 = (n1 - n2) / (n1 + n2);
        r0 *= r0;
        double cos = n1 <= n2 ? cosIncident : cosTransmitted; // the angle in the less dense medium
        double m = 1 - cos;
        return r0 + (1 - r0) * m * m * m * m * m;
    }

    /**
     * The exact reflectance of unpolarised light, (R_s + R_p) / 2. Symmetric: exact(n1, n2, c1, c2) = exact(n2, n1, c2, c1).
     *
     * @param cosIncident cos(theta1), on the side the light arrives from (index n1)
     * @param cosTransmitted cos(theta2) of the refracted ray (index n2); only when there is one (no total internal reflection)
     */
    public static double exact(double n1, double n2, double cosIncident, double cosTransmitted) {
        double s = (n1 * cosIncident - n2 * cosTransmitted) / (n1 * cosIncident + n2 * cosTransmitted);
        double p = (n1 * cosTransmitted - n2 * cosIncident) / (n1 * cosTransmitted + n2 * cosIncident);
        return 0.5 * (s * s + p * p);
    }

    /**
     * The exact reflectance at incidence angle theta1 (cos(theta1) = {@code cosIncident}): 1 beyond the critical angle
     * (total internal reflection), else {@link #exact} with theta2 from Snell's law.
     */
    public static double exactAt(double n1, double n2, double cosIncident) {
        double sin2Squared = (n1 / n2) * (n1 / n2) * (1 - cosIncident * cosIncident);
        if (sin2Squared >= 1) return 1;
        return exact(n1, n2, cosIncident, Math.sqrt(1 - sin2Squared));
    }
}
