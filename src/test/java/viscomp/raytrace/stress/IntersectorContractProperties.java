package viscomp.raytrace.stress;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Tag;

import viscomp.bench.ExactSphere;
import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.Plane;
import viscomp.raytrace.geometry.Polygon;
import viscomp.raytrace.geometry.Quad;
import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.geometry.Sphere;
import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.geometry.TransformedShape;
import viscomp.raytrace.geometry.TriangleIntersector;
import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Transform;
import viscomp.raytrace.math.Vec3;

/**
 * Every intersector keeps its documented contract for any bounds: {@link Shape#intersect} reports the nearest t with
 * tMin < t < hit.t, or nothing (and leaves the hit alone), for tMin and tMax anywhere: negative, zero, positive,
 * infinite, between the roots, beyond them. Over every shape and form: the three sphere forms (plain and inside a
 * scaled, moved {@link TransformedShape}), the plane, the quad, the polygon, and a mesh with each triangle test. The
 * roots come from outside the code under test: a 60-digit solve for spheres ({@link ExactSphere}), the plane equation
 * for flat shapes with rays aimed well inside or well outside them. Bounds within a millionth of a root are not drawn
 * (there either answer is right).
 *
 * <p>Hidden, like {@link SpherePrecisionProperties}: in the student skeleton the shapes' tests are stubs, which jqwik
 * cannot report as "not done yet".
 */
@Tag("hidden")
@Tag("raytrace-sphere")
class IntersectorContractProperties {
    /** One shape and what its ray's roots are (all of them, ascending). */
    private record Case(String what, Shape shape, Ray ray, double[] roots) {}

    private static Vec3 unit(Random r) {
        double z = 2 * r.nextDouble() - 1, phi = 2 * Math.PI * r.nextDouble(), s = Math.sqrt(1 - z * z);
        return new Vec3(s * Math.cos(phi), s * Math.sin(phi), z);
    }

    private static Vec3 point(Random r, double size) {
        return new Vec3(size * (2 * r.nextDouble() - 1), size * (2 * r.nextDouble() - 1), size * (2 * r.nextDouble() - 1));
    }

    /** A sphere case: the ray from outside or inside, aimed within 0.9 r of the centre's disk, or at least 1.2 r off it. */
    private static Case sphere(Random r, int kind) {
        SphereIntersector form = SphereIntersector.values()[kind % 3];
        boolean transformed = kind >= 3;
        Vec3 centre = point(r, 5);
        double radius = 0.2 + 3 * r.nextDouble();
        Vec3 origin;
        if (r.nextInt(4) == 0) origin = centre.plus(unit(r).times(0.8 * radius * r.nextDouble())); // inside
        else origin = centre.plus(unit(r).times(radius * (1.5 + 20 * r.nextDouble())));
        Vec3 back = origin.minus(centre).length() > 0 ? origin.minus(centre).normalized() : Vec3.Z;
        Vec3 side = unit(r);
        Vec3 across = side.minus(back.times(side.dot(back)));
        across = across.length() > 1e-6 ? across.normalized() : Vec3.X;
        boolean aimedToHit = r.nextInt(3) > 0;
        double offset = aimedToHit ? 0.9 * radius * r.nextDouble() : radius * (1.2 + 3 * r.nextDouble());
        Vec3 target = centre.plus(across.times(offset));
        Vec3 direction = target.minus(origin).normalized().times(r.nextBoolean() ? 1 : 0.3 + 3 * r.nextDouble()); // V not always unit
        if (r.nextInt(3) == 0) direction = direction.negated(); // the sphere behind the origin
        Ray ray = new Ray(origin, direction);
        ExactSphere exact = ExactSphere.of(ray, centre, radius);
        double[] roots = exact.hits() ? new double[] {exact.near(), exact.far()} : new double[0];
        Shape shape = transformed
                ? new TransformedShape(new Sphere(Vec3.ZERO, 1, form),
                        Transform.translate(centre.x(), centre.y(), centre.z()).times(Transform.scale(radius, radius, radius)))
                : new Sphere(centre, radius, form);
        return new Case((transformed ? "transformed sphere, " : "sphere, ") + form.id(), shape, ray, roots);
    }

    /** A flat case: a ray aimed at a point well inside (or, for bounded shapes, well outside) a planar shape. */
    private static Case flat(Random r, int kind) {
        Vec3 centre = point(r, 5), n = unit(r);
        Vec3 u = n.cross(Math.abs(n.x()) < 0.9 ? Vec3.X : Vec3.Y).normalized(), v = n.cross(u);
        double size = 0.5 + 2 * r.nextDouble();
        List<Vec3> square = List.of(centre.plus(u.times(-size)).plus(v.times(-size)), centre.plus(u.times(size)).plus(v.times(-size)),
                centre.plus(u.times(size)).plus(v.times(size)), centre.plus(u.times(-size)).plus(v.times(size)));
        boolean inside = kind == 0 || r.nextInt(3) > 0; // the plane is unbounded: always "inside"
        double a = (inside ? 0.8 : 1.3 + r.nextDouble()) * size * (2 * r.nextDouble() - 1);
        double b = inside ? 0.8 * size * (2 * r.nextDouble() - 1) : (1.3 + r.nextDouble()) * size * (r.nextBoolean() ? 1 : -1);
        if (kind == 2 && inside) { a *= 0.5; b *= 0.5; } // within the polygon's inscribed square
        Vec3 target = centre.plus(u.times(a)).plus(v.times(b));
        Vec3 origin = target.plus(unit(r).times(1 + 10 * r.nextDouble()));
        Vec3 toTarget = target.minus(origin);
        if (Math.abs(toTarget.normalized().dot(n)) < 0.1) origin = target.plus(n.times(3)); // not nearly parallel
        Vec3 direction = target.minus(origin).normalized().times(r.nextBoolean() ? 1 : 0.3 + 3 * r.nextDouble());
        if (r.nextInt(3) == 0) direction = direction.negated();
        Ray ray = new Ray(origin, direction);
        double t = centre.minus(origin).dot(n) / direction.dot(n); // the plane equation, along the ray's own V
        double[] roots = inside ? new double[] {t} : new double[0];
        Shape shape;
        String what;
        switch (kind) {
            case 0 -> {
                shape = new Plane(n, -n.dot(centre));
                what = "plane";
            }
            case 1 -> {
                shape = new Quad(square);
                what = "quad";
            }
            case 2 -> {
                List<Vec3> octagon = new ArrayList<>();
                for (int i = 0; i < 8; i++) {
                    double angle = 2 * Math.PI * i / 8;
                    octagon.add(centre.plus(u.times(size * Math.cos(angle))).plus(v.times(size * Math.sin(angle))));
                }
                shape = new Polygon(octagon);
                what = "polygon";
            }
            case 3 -> {
                shape = new TransformedShape(new Quad(square), Transform.IDENTITY);
                what = "transformed quad";
            }
            default -> {
                double[] p = new double[12];
                for (int i = 0; i < 4; i++) {
                    p[3 * i] = square.get(i).x();
                    p[3 * i + 1] = square.get(i).y();
                    p[3 * i + 2] = square.get(i).z();
                }
                TriangleIntersector test = TriangleIntersector.values()[(kind - 4) % 2];
                shape = new TriangleMesh(p, new int[] {0, 1, 2, 0, 2, 3}, null, null, Transform.IDENTITY).withIntersector(test);
                what = "mesh, " + test.id();
            }
        }
        return new Case(what, shape, ray, roots);
    }

    /** A bound: infinite, zero, or somewhere around and between the roots (never within a millionth of one). */
    private static double bound(Random r, double[] roots, boolean lower) {
        int pick = r.nextInt(6);
        if (pick == 0) return lower ? Double.NEGATIVE_INFINITY : Double.POSITIVE_INFINITY;
        if (pick == 1) return 0;
        double scale = 1;
        for (double t : roots) scale = Math.max(scale, Math.abs(t));
        return scale * (4 * r.nextDouble() - 2);
    }

    private static boolean nearARoot(double bound, double[] roots) {
        for (double t : roots) if (Math.abs(bound - t) <= 1e-6 * (1 + Math.abs(t))) return true;
        return false;
    }

    @Property(tries = 2000)
    void everyIntersectorReportsTheNearestRootBetweenItsBoundsOrNothing(@ForAll long seed) {
        Random r = new Random(seed);
        Case c = r.nextBoolean() ? sphere(r, r.nextInt(6)) : flat(r, r.nextInt(6));
        double tMin = bound(r, c.roots(), true), tMax = bound(r, c.roots(), false);
        if (nearARoot(tMin, c.roots()) || nearARoot(tMax, c.roots())) return;
        double expected = Double.NaN;
        for (double t : c.roots()) {
            if (t > tMin && t < tMax) {
                expected = t;
                break;
            }
        }
        Hit hit = new Hit().reset(tMax);
        boolean found = c.shape().intersectAll(c.ray(), tMin, hit, new RayCounters());
        String where = c.what() + " with tMin = " + tMin + ", tMax = " + tMax + ", roots " + java.util.Arrays.toString(c.roots()) + ", ray "
                + c.ray() + " (seed " + seed + ")";
        if (Double.isNaN(expected)) {
            if (found) throw new AssertionError("no root lies between the bounds, but t = " + hit.t + " was reported: " + where);
            if (hit.t != tMax) throw new AssertionError("a miss changed hit.t to " + hit.t + ": " + where);
            return;
        }
        if (!found) throw new AssertionError("the root " + expected + " lies between the bounds but nothing was reported: " + where);
        if (!(hit.t > tMin && hit.t < tMax)) throw new AssertionError("t = " + hit.t + " is outside the bounds: " + where);
        double tolerance = 1e-7 * (1 + Math.abs(expected)) * (1 + c.ray().origin().length());
        if (Math.abs(hit.t - expected) > tolerance) {
            throw new AssertionError("t = " + hit.t + " is not the nearest root between the bounds, " + expected + ": " + where);
        }
    }
}
