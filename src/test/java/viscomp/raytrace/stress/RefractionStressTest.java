package viscomp.raytrace.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.raytrace.TestScenes;
import viscomp.raytrace.accel.BruteForce;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.geometry.Plane;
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
 * Refraction at its edges: total internal reflection exactly at and beyond the critical angle, in Snell's law
 * and in the ray tracer (a ray trapped in a slab casts only reflection rays), and the slab's parallel exit.
 */
@Tag("raytrace-recursion")
class RefractionStressTest {
    private static final double GLASS = 1.5;

    /** A unit direction inside glass (y < 0 side of the face y = 0) rising at angle theta from the face's normal. */
    private static Vec3 rising(double sinTheta) {
        return new Vec3(sinTheta, Math.sqrt(1 - sinTheta * sinTheta), 0);
    }

    @Test
    void totalInternalReflectionStartsExactlyAtTheCriticalAngle() {
        Vec3 normalFacingTheRay = new Vec3(0, -1, 0);
        double critical = 1 / GLASS; // sin(theta_c) = n2 / n1
        // Exactly at it (as exactly as a double allows) the refracted ray grazes the face, or there is none.
        Vec3 atCritical = Refraction.refract(rising(critical), normalFacingTheRay, GLASS);
        if (atCritical != null) {
            assertTrue(Math.abs(atCritical.y()) < 1e-7 && Math.abs(atCritical.length() - 1) < 1e-12,
                    "at the critical angle the refracted ray runs along the face: " + atCritical);
        }
        // Beyond it, by a relative 1e-12 and more: no refracted ray.
        for (double beyond : new double[] {1e-12, 1e-9, 1e-6, 1e-3, 0.1, 0.4}) {
            double s = Math.min(1, critical * (1 + beyond));
            assertNull(Refraction.refract(rising(s), normalFacingTheRay, GLASS), "sin(theta) = " + s + ", beyond the critical " + critical);
        }
        // Just short of it: a refracted ray that obeys Snell's law, n1 sin(theta1) = n2 sin(theta2), and is a unit vector.
        for (double below : new double[] {1e-9, 1e-6, 1e-3, 0.5}) {
            double s = critical * (1 - below);
            Vec3 out = Refraction.refract(rising(s), normalFacingTheRay, GLASS);
            assertNotNull(out, "sin(theta) = " + s + " is short of the critical angle: the ray must pass");
            assertEquals(1, out.length(), 1e-12, "a unit direction");
            assertEquals(GLASS * s, Math.abs(out.x()), 1e-9, "Snell's law: n1 sin(theta1) = n2 sin(theta2) for sin(theta1) = " + s);
        }
    }

    /** A glass slab -1 < y < 0 (two planes), a sky of colour 1 all round, the settings' depth and no minimum weight. */
    private static Scene slab(int maxDepth) {
        Material glass = Material.builder("glass").transparent(Color.WHITE).ior(RefractiveIndex.constant(GLASS)).build();
        RenderSettings s = RenderSettings.builder().size(1, 1).set(RenderKey.MAX_DEPTH, maxDepth).set(RenderKey.MIN_WEIGHT, 0.0)
                .set(RenderKey.BACKGROUND, Color.WHITE).build();
        return TestScenes.scene(new CameraSpec(new Vec3(0, 2, 0), Vec3.ZERO, Vec3.Z, 30, FovAxis.HORIZONTAL), s,
                TestScenes.objects(new Plane(Vec3.Y, 0), glass, new Plane(Vec3.Y.negated(), -1), glass), List.of());
    }

    @Test
    void aRayTrappedInASlabBeyondTheCriticalAngleCastsOnlyReflectionRaysUpToTheMaximumDepth() {
        for (int depth : new int[] {1, 10, 50}) {
            Scene scene = slab(depth);
            RayTracer tracer = new RayTracer(scene, new BruteForce(scene.shapes()));
            TraceContext ctx = new TraceContext(depth);
            // From inside the slab at 60 degrees to the normal (critical: 41.8): reflected at every face, forever.
            Color c = tracer.raytrace(new Ray(new Vec3(0, -0.5, 0), rising(Math.sin(Math.toRadians(60)))), 0, 1, -1, ctx);
            assertEquals(depth, ctx.counters.rays.reflection,
                    "reflection rays of a ray trapped by total internal reflection, max depth " + depth);
            assertEquals(0, ctx.counters.rays.refraction, "no refraction ray is cast under total internal reflection");
            assertEquals(1, ctx.counters.skipped.raysAtMaxDepth, "the last ray stops at the maximum depth");
            assertEquals(Color.BLACK, c, "all light is reflected and none escapes before the depth runs out");
        }
        // Short of the critical angle the ray leaves at the first face, and what it sees is the sky: exactly 1 with
        // Fresnel off (k_t = 1 passes everything).
        Scene scene = slab(5);
        TraceContext ctx = new TraceContext(5);
        Color c = new RayTracer(scene, new BruteForce(scene.shapes()))
                .raytrace(new Ray(new Vec3(0, -0.5, 0), rising(Math.sin(Math.toRadians(30)))), 0, 1, -1, ctx);
        assertEquals(1, ctx.counters.rays.refraction, "at 30 degrees the ray leaves through the top face");
        assertEquals(1.0, c.g(), 1e-12, "and sees the sky");
    }

    @Test
    void aRayThroughASlabLeavesParallelToHowItEnteredShiftedByTheTextbookAmount() {
        // Snell's law at both faces of a slab of thickness 1, in Refraction.refract and Plane.intersectPlane:
        // the exit direction is the entry direction, and the ray is shifted sideways by sin(theta1 - theta2) / cos(theta2).
        for (double degrees = 0; degrees < 89.5; degrees += 2.5) {
            double a = Math.toRadians(degrees);
            Vec3 in = new Vec3(Math.sin(a), -Math.cos(a), 0);
            Vec3 entry = Vec3.ZERO;
            Vec3 inside = Refraction.refract(in, Vec3.Y, 1 / GLASS);
            double t = Plane.intersectPlane(new Ray(entry, inside), Vec3.Y, 1); // the bottom face y = -1
            Vec3 exit = entry.plusScaled(inside, t);
            Vec3 out = Refraction.refract(inside, Vec3.Y, GLASS);
            assertEquals(0, out.minus(in).length(), 1e-14,
                    "the exit direction at " + degrees + " degrees: " + out + ", entered along " + in);
            double theta2 = Math.asin(Math.sin(a) / GLASS);
            double shift = Math.sin(a - theta2) / Math.cos(theta2);
            // The distance between the exiting line and the line the ray entered along.
            double measured = exit.minus(entry).minus(in.times(exit.minus(entry).dot(in))).length();
            assertEquals(shift, measured, 1e-13, "the sideways shift through a unit slab at " + degrees + " degrees");
        }
    }
}
