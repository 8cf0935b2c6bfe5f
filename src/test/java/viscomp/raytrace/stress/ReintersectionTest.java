package viscomp.raytrace.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.EnumMap;
import java.util.Locale;
import java.util.Map;
import java.util.Random;

import org.junit.jupiter.api.Test;

import viscomp.raytrace.geometry.Sphere;
import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.geometry.TriangleIntersector;
import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.OriginOffset;
import viscomp.testing.Diagnostics;

/**
 * The re-intersection experiment with a fixed seed for every pairing of triangle test and origin offset, so the
 * numbers can be quoted: the robust pair (watertight, error bound) must have no self-hits; the others show
 * what each part contributes.
 */
class ReintersectionTest {
    private static final int TRIANGLES = 3000;
    private static final int SPAWNS = 100;

    static Map<OriginOffset, SelfIntersection.Count> run(TriangleIntersector test) {
        Map<OriginOffset, SelfIntersection.Count> counts = new EnumMap<>(OriginOffset.class);
        for (OriginOffset offset : OriginOffset.values()) {
            Random random = new Random(20130101);
            SelfIntersection.Count total = new SelfIntersection.Count(0, 0, 0);
            for (int i = 0; i < TRIANGLES; i++) {
                TriangleMesh mesh = SelfIntersection.triangle(SelfIntersection.logUniformPoint(random),
                        SelfIntersection.logUniformPoint(random),
                        SelfIntersection.logUniformPoint(random), test);
                double b1 = random.nextDouble(), b2 = random.nextDouble() * (1 - b1);
                Vec3 from = SelfIntersection.logUniformPoint(random);
                if (mesh == null) continue;
                total = total.plus(SelfIntersection.triangleExperiment(mesh, from, b1, b2, offset, random, SPAWNS));
            }
            counts.put(offset, total);
        }
        return counts;
    }

    @Test
    void theErrorBoundOffsetKeepsRaysSpawnedFromSpheresOffThemAtEveryScale() {
        StringBuilder table = new StringBuilder(
                "rays spawned from random spheres (radius 1e-4..1e4, centre coordinates 1e-8..1e8) that hit them again:\n");
        long robust = 0, unprotected = 0;
        for (SphereIntersector form : SphereIntersector.values()) {
            for (OriginOffset offset : OriginOffset.values()) {
                Random random = new Random(2019);
                SelfIntersection.Count total = new SelfIntersection.Count(0, 0, 0);
                for (int i = 0; i < 1000; i++) {
                    double radius = Math.pow(10, -4 + 8 * random.nextDouble());
                    Vec3 centre = SelfIntersection.logUniformPoint(random);
                    Vec3 from = centre
                            .plus(SelfIntersection.unitVector(random).times(radius * Math.pow(10, 0.01 + 4 * random.nextDouble())));
                    total = total.plus(SelfIntersection.sphereExperiment(new Sphere(centre, radius, form), from, offset, random, SPAWNS));
                }
                table.append(String.format(Locale.ROOT, "  %-20s %-14s %8d of %8d%n", form.id(), offset.id(), total.selfHits(),
                        total.spawned()));
                if (offset == OriginOffset.ERROR_BOUND) robust += total.selfHits();
                if (offset == OriginOffset.NONE) unprotected += total.selfHits();
            }
        }
        Diagnostics.out().print(table);
        assertEquals(0, robust, "self-hits with the error-bound offset\n" + table);
        assertTrue(unprotected > 0, "without an offset some rays are expected to hit their own sphere\n" + table);
    }

    @Test
    void theErrorBoundOffsetKeepsSpawnedRaysOffTrianglesWithCoordinatesFrom1eMinus8To1e8() {
        StringBuilder table = new StringBuilder("rays spawned from random triangles (coordinates 1e-8..1e8) that hit them again:\n");
        Map<TriangleIntersector, Map<OriginOffset, SelfIntersection.Count>> all = new EnumMap<>(TriangleIntersector.class);
        for (TriangleIntersector test : TriangleIntersector.values()) {
            all.put(test, run(test));
            all.get(test).forEach((offset, c) -> table.append(String.format(Locale.ROOT, "  %-16s %-14s %8d of %8d%n",
                    test.id(), offset.id(), c.selfHits(), c.spawned())));
        }
        Diagnostics.out().print(table);
        SelfIntersection.Count robust = all.get(TriangleIntersector.WATERTIGHT).get(OriginOffset.ERROR_BOUND);
        assertTrue(robust.spawned() > TRIANGLES * SPAWNS / 2, "most first rays must hit their triangle: " + robust);
        assertEquals(0, robust.selfHits(), "self-hits with the watertight test and the error-bound offset\n" + table);
        assertEquals(0, all.get(TriangleIntersector.MOLLER_TRUMBORE).get(OriginOffset.ERROR_BOUND).selfHits(),
                "self-hits with Moller-Trumbore and the error-bound offset (which allows for Moller-Trumbore's error in t)\n" + table);
        assertTrue(all.get(TriangleIntersector.MOLLER_TRUMBORE).get(OriginOffset.NONE).selfHits() > 0,
                "without an offset some spawned rays are expected to hit their own triangle\n" + table);
    }
}
