package viscomp.raytrace.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.raytrace.accel.Accelerator;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.TriangleIntersector;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;
import viscomp.testing.Diagnostics;

/**
 * Rays from inside a closed mesh, aimed exactly at its vertices and at points on its edges (where the rounding
 * of the ray decides which triangle it is in): every one must hit the mesh. A ray that hits nothing has slipped
 * through a crack between two triangles, a leak. The watertight test must have none; how many Moller-Trumbore
 * lets through is counted, the reason the watertight test exists. The rays go through the accelerator the
 * renderer would use ({@link Accelerators#best()}), so they cover it too.
 */
@Tag("raytrace-triangle")
class WatertightnessTest {
    /** A mesh, the inside points the rays start from, and the rays' targets. */
    record Trial(ClosedMeshes mesh, List<Vec3> origins, List<Vec3> targets) {}

    static Trial icosphere;
    static Trial bunny;

    @BeforeAll
    static void buildTheTrials() {
        ClosedMeshes ico = ClosedMeshes.icosphere(4);
        ico.checkClosed();
        icosphere = new Trial(ico, List.of(Vec3.ZERO, new Vec3(0.31, -0.22, 0.17), new Vec3(-0.6, 0.05, 0.4)),
                targets(ico, 1, new Random(7)));
        ClosedMeshes b = ClosedMeshes.bunny();
        b.checkClosed();
        bunny = new Trial(b, List.of(new Vec3(-0.05, -0.2, 0.02), new Vec3(0.15, -0.25, -0.05)), targets(b, 30, new Random(11)));
    }

    /** Every {@code step}-th vertex, and on every {@code step}-th triangle its first edge's midpoint and a random point of its second edge. */
    private static List<Vec3> targets(ClosedMeshes mesh, int step, Random random) {
        List<Vec3> targets = new ArrayList<>();
        for (int i = 0; i < mesh.vertexCount(); i += step) targets.add(mesh.vertex(i));
        int[] tri = mesh.triangles();
        for (int k = 0; k < mesh.triangleCount(); k += step) {
            Vec3 a = mesh.vertex(tri[3 * k]), b = mesh.vertex(tri[3 * k + 1]), c = mesh.vertex(tri[3 * k + 2]);
            targets.add(a.plus(b).times(0.5));
            double s = random.nextDouble();
            targets.add(b.times(1 - s).plus(c.times(s)));
        }
        return targets;
    }

    /** Rays of the trial that hit nothing with {@code test}. */
    static long leaks(Trial trial, TriangleIntersector test) {
        Accelerator accelerator = Accelerators.build(Accelerators.best(), trial.mesh().shapes(test, 200));
        RayCounters counters = new RayCounters();
        Hit hit = new Hit();
        long leaks = 0;
        for (Vec3 origin : trial.origins()) {
            for (Vec3 target : trial.targets()) {
                Ray ray = new Ray(origin, target.minus(origin).normalized());
                if (!accelerator.closestHit(ray, 0, hit.reset(Double.POSITIVE_INFINITY), counters)) leaks++;
            }
        }
        return leaks;
    }

    private static void assertInside(Trial trial) {
        // An odd number of crossings along each axis direction: the origins are inside (watertight test, which is exact in sign).
        Accelerator accelerator = Accelerators.build(Accelerators.best(), trial.mesh().shapes(TriangleIntersector.WATERTIGHT, 200));
        RayCounters counters = new RayCounters();
        for (Vec3 origin : trial.origins()) {
            for (Vec3 d : new Vec3[] {Vec3.X, Vec3.Y, Vec3.Z, Vec3.X.negated(), Vec3.Y.negated(), Vec3.Z.negated()}) {
                int crossings = 0;
                double t = 0;
                Hit hit = new Hit();
                Ray ray = new Ray(origin, d.plus(new Vec3(1e-3, 2e-3, 3e-3)).normalized());
                while (accelerator.closestHit(ray, t, hit.reset(Double.POSITIVE_INFINITY), counters)) {
                    crossings++;
                    t = hit.t;
                }
                assertEquals(1, crossings % 2,
                        trial.mesh().name() + ": the origin " + origin + " must be inside (crossings towards " + d + ")");
            }
        }
    }

    @Test
    void raysFromInsideAnIcosphereAtItsVerticesAndEdgesNeverLeakWithTheWatertightTest() {
        assertInside(icosphere);
        long rays = (long) icosphere.origins().size() * icosphere.targets().size();
        long watertight = leaks(icosphere, TriangleIntersector.WATERTIGHT);
        long mollerTrumbore = leaks(icosphere, TriangleIntersector.MOLLER_TRUMBORE);
        Diagnostics.out().printf(Locale.ROOT,
                "watertightness, %s (%d triangles): %d rays at vertices and edges; leaks: watertight %d, Moller-Trumbore %d%n",
                icosphere.mesh().name(), icosphere.mesh().triangleCount(), rays, watertight, mollerTrumbore);
        assertEquals(0, watertight, "rays from inside the icosphere that hit nothing with the watertight test (of " + rays + ")");
        assertTrue(mollerTrumbore > 0,
                "Moller-Trumbore is expected to let some of the " + rays + " rays through a shared edge or vertex; it let none");
    }

    @Test
    void raysFromInsideTheBunnyAtItsVerticesAndEdgesNeverLeakWithTheWatertightTest() {
        assertInside(bunny);
        long rays = (long) bunny.origins().size() * bunny.targets().size();
        long watertight = leaks(bunny, TriangleIntersector.WATERTIGHT);
        long mollerTrumbore = leaks(bunny, TriangleIntersector.MOLLER_TRUMBORE);
        Diagnostics.out().printf(Locale.ROOT,
                "watertightness, %s (%d triangles): %d rays at vertices and edges; leaks: watertight %d, Moller-Trumbore %d%n",
                bunny.mesh().name(), bunny.mesh().triangleCount(), rays, watertight, mollerTrumbore);
        assertEquals(0, watertight, "rays from inside the bunny that hit nothing with the watertight test (of " + rays + ")");
        assertTrue(mollerTrumbore > 0,
                "Moller-Trumbore is expected to let some of the " + rays + " rays through a shared edge or vertex; it let none");
    }
}
