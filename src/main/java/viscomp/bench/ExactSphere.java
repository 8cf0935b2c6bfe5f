package viscomp.bench;

import java.math.BigDecimal;
import java.math.MathContext;

import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

/**
 * The high-precision reference for ray-sphere tests: the quadratic (V.V) t^2 + 2 (f.V) t + (f.f - r^2) = 0
 * (f = P0 - O) set up exactly from the doubles of the ray, the centre and the radius (BigDecimal products and
 * sums of doubles are exact), then solved with 60 significant digits. So the reference answers the problem the
 * doubles pose, and every difference from it is the intersector's own rounding.
 *
 * @param discriminant (f.V)^2 - (V.V)(f.f - r^2), rounded to double (its sign is exact)
 * @param near the smaller root (NaN when the line misses)
 * @param far the larger root
 * @param halfChord t_hc = sqrt(discriminant) / (V.V), the half chord in units of t
 * @param lineDistance the distance of the line from the centre
 */
public record ExactSphere(int sign, double discriminant, double near, double far, double halfChord, double lineDistance) {
    private static final MathContext DIGITS = new MathContext(60);

    public static ExactSphere of(Ray ray, Vec3 centre, double radius) {
        BigDecimal fx = exact(ray.origin().x()).subtract(exact(centre.x()));
        BigDecimal fy = exact(ray.origin().y()).subtract(exact(centre.y()));
        BigDecimal fz = exact(ray.origin().z()).subtract(exact(centre.z()));
        BigDecimal vx = exact(ray.direction().x()), vy = exact(ray.direction().y()), vz = exact(ray.direction().z());
        BigDecimal a = vx.multiply(vx).add(vy.multiply(vy)).add(vz.multiply(vz));
        BigDecimal halfB = fx.multiply(vx).add(fy.multiply(vy)).add(fz.multiply(vz));
        BigDecimal ff = fx.multiply(fx).add(fy.multiply(fy)).add(fz.multiply(fz));
        BigDecimal c = ff.subtract(exact(radius).multiply(exact(radius)));
        BigDecimal disc = halfB.multiply(halfB).subtract(a.multiply(c));
        // |l|^2 = f.f - (f.V)^2 / (V.V): the squared distance of the line from the centre.
        double lineDistance = ff.subtract(halfB.multiply(halfB).divide(a, DIGITS)).max(BigDecimal.ZERO).sqrt(DIGITS).doubleValue();
        if (disc.signum() < 0) return new ExactSphere(-1, disc.doubleValue(), Double.NaN, Double.NaN, Double.NaN, lineDistance);
        BigDecimal root = disc.sqrt(DIGITS);
        // The stable form here too, so that no digits are lost to cancellation even at 60 digits.
        BigDecimal q = halfB.signum() >= 0 ? halfB.add(root).negate() : root.subtract(halfB);
        double t0, t1;
        if (q.signum() == 0) {
            t0 = t1 = 0;
        } else {
            t0 = c.divide(q, DIGITS).doubleValue();
            t1 = q.divide(a, DIGITS).doubleValue();
        }
        return new ExactSphere(disc.signum(), disc.doubleValue(), Math.min(t0, t1), Math.max(t0, t1),
                root.divide(a, DIGITS).doubleValue(), lineDistance);
    }

    public boolean hits() { return sign > 0; }

    /** The root a test with tMin = 0 should return: the near one if ahead, else the far one if ahead, else NaN. */
    public double firstAhead() {
        if (!hits()) return Double.NaN;
        if (near > 0) return near;
        return far > 0 ? far : Double.NaN;
    }

    private static BigDecimal exact(double x) {
        return new BigDecimal(x);
    }
}
