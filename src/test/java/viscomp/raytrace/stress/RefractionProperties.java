package viscomp.raytrace.stress;

import java.util.List;

import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.Tag;

import viscomp.raytrace.TestScenes;
import viscomp.raytrace.accel.BruteForce;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.geometry.Plane;
import viscomp.raytrace.material.Fresnel;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.material.Refraction;
import viscomp.raytrace.material.RefractiveIndex;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.render.RayTracer;
import viscomp.raytrace.render.TraceContext;
import viscomp.raytrace.scene.CameraSpec;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;

/**
 * Refraction for any angle and index: Snell's law both ways through a slab gives back the direction (within
 * 1e-14 + 4e-15 / cos(angle): a few ulps, more towards grazing incidence), and the
 * Fresnel split loses and gains nothing: a glass surface in a sky of colour 1 looks exactly 1, from above
 * (reflected F, refracted 1 - F) and from below (the same, or all of it reflected beyond the critical angle).
 *
 * <p>Instructor-only ({@code hidden}): in the student skeleton these properties would run into the stubbed
 * formulas, and jqwik, unlike the Jupiter tests, cannot report that as "not done yet".
 */
@Tag("hidden")
@Tag("raytrace-recursion")
class RefractionProperties {
    @Provide
    Arbitrary<Double> angles() {
        return SpherePrecisionProperties.uniform(0, Math.toRadians(89.9));
    }

    @Provide
    Arbitrary<Double> indices() {
        return SpherePrecisionProperties.uniform(1.0001, 3);
    }

    @Provide
    Arbitrary<Vec3> normals() {
        return SpherePrecisionProperties.uniform(-1, 1).tuple3().map(t -> new Vec3(t.get1(), t.get2(), t.get3()))
                .filter(v -> v.length() > 0.1).map(Vec3::normalized);
    }

    @Property(tries = 2000)
    void throughASlabOfAnyOrientationTheRayLeavesAlongTheDirectionItEntered(@ForAll("angles") double angle, @ForAll("indices") double ior,
            @ForAll("normals") Vec3 n) {
        // A direction at `angle` from -n, in some plane containing n.
        Vec3 tangent = n.cross(Math.abs(n.x()) < 0.9 ? Vec3.X : Vec3.Z).normalized();
        Vec3 in = n.times(-Math.cos(angle)).plus(tangent.times(Math.sin(angle)));
        Vec3 inside = Refraction.refract(in, n, 1 / ior);
        if (inside == null)
            throw new AssertionError("from air into glass there is always a refracted ray: " + in + ", n " + n + ", ior " + ior);
        Vec3 out = Refraction.refract(inside, n, ior);
        if (out == null)
            throw new AssertionError("leaving a parallel face the way it came in cannot be total internal reflection: " + inside);
        double off = out.minus(in).length();
        // Rounding grows towards grazing incidence as 1 / cos(angle): a few ulps there, 2e-12 at 89.9 degrees.
        double bound = 1e-14 + 4e-15 / Math.cos(angle);
        if (!(off < bound))
            throw new AssertionError(
                    "left along " + out + ", entered along " + in + " (" + off + " apart, more than " + bound + "), ior " + ior);
    }

    @Property(tries = 2000)
    void schlicksReflectanceIsAShareBetweenZeroAndOne(@ForAll("angles") double angle, @ForAll("indices") double ior,
            @ForAll boolean entering) {
        double n1 = entering ? 1 : ior, n2 = entering ? ior : 1;
        double sin2 = n1 / n2 * Math.sin(angle);
        if (sin2 > 1) return; // total internal reflection: no split
        double f = Fresnel.schlick(n1, n2, Math.cos(angle), Math.sqrt(1 - sin2 * sin2));
        if (!(f >= 0 && f <= 1))
            throw new AssertionError("F = " + f + " at " + Math.toDegrees(angle) + " degrees, n1 " + n1 + ", n2 " + n2);
    }

    @Property(tries = 600)
    void theFresnelSplitOfAGlassSurfaceUnderASkyOfOneAddsUpToOne(@ForAll("angles") double angle, @ForAll("indices") double ior,
            @ForAll boolean fromAbove) {
        Material glass = Material.builder("glass").transparent(Color.WHITE).ior(RefractiveIndex.constant(ior)).fresnel(true).build();
        RenderSettings s = RenderSettings.builder().size(1, 1).set(RenderKey.MAX_DEPTH, 3).set(RenderKey.MIN_WEIGHT, 0.0)
                .set(RenderKey.BACKGROUND, Color.WHITE).build();
        Scene scene = TestScenes.scene(new CameraSpec(new Vec3(0, 2, 0), Vec3.ZERO, Vec3.Z, 30, FovAxis.HORIZONTAL), s,
                TestScenes.objects(new Plane(Vec3.Y, 0), glass), List.of());
        Vec3 origin = new Vec3(0, fromAbove ? 1 : -1, 0);
        Vec3 direction = new Vec3(Math.sin(angle), fromAbove ? -Math.cos(angle) : Math.cos(angle), 0);
        Color c = new RayTracer(scene, new BruteForce(scene.shapes())).raytrace(new Ray(origin, direction), 0, 1, -1, new TraceContext(3));
        if (!(Math.abs(c.r() - 1) < 1e-12 && Math.abs(c.g() - 1) < 1e-12 && Math.abs(c.b() - 1) < 1e-12)) {
            throw new AssertionError("expected exactly the sky's 1 (reflected F plus refracted 1 - F), but saw " + c + " at "
                    + Math.toDegrees(angle) + " degrees " + (fromAbove ? "from above" : "from inside the glass") + ", ior " + ior);
        }
    }
}
