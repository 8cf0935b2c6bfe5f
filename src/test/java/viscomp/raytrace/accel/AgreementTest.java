package viscomp.raytrace.accel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Function;
import java.util.function.Supplier;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.geometry.TriangleIntersector;
import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.math.Bounds;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Transform;
import viscomp.raytrace.math.Vec3;

/**
 * Every accelerator returns exactly brute force's hits: for random rays over the bunny, the teapot, the Cornell
 * box, random triangle soups (slivers, needles, tiny, flat, huge, duplicated and degenerate triangles), a
 * scene of every shape (spheres, a plane, a quad, an ellipsoid, instances), and the teapot and a soup with the
 * watertight triangle test, the same closest t (compared with
 * ==, no tolerance), shape, primitive and barycentrics (for the shapes that record them); and any-hit agrees: something is hit below infinity
 * exactly when a closest hit exists, something below nextUp(t) but nothing below t itself.
 *
 * <p>Ties (several primitives hit at exactly the same t: the soups' duplicates) are not excused: brute force
 * reports the lowest (shape, primitive) of them, and so must every accelerator.
 */
@Tag("raytrace-bvh")
class AgreementTest {
    record Structure(String name, Function<List<Shape>, Accelerator> build) {
        @Override
        public String toString() { return name; }
    }

    static final List<Structure> STRUCTURES = List.of(
            new Structure("bvh", Bvh::new),
            new Structure("bvh (2 buckets, 1 a leaf, 1 thread)", s -> new Bvh(s, new Bvh.Options(2, 1, 0.5, 1))),
            new Structure("bvh (32 buckets, 16 a leaf)", s -> new Bvh(s, new Bvh.Options(32, 16, 2, 2))),
            new Structure("kdtree", KdTree::new),
            new Structure("kdtree (8 a leaf, depth 6, 1 thread)", s -> new KdTree(s, new KdTree.Options(80, 1, 0.5, 8, 6, 1))));

    /** A scene, its rays, and brute force's answers for them (computed once, shared by every structure). */
    record Case(String scene, List<Shape> shapes, List<Ray> rays, double[] tMins, Hit[] truth, boolean[] found) {
        static Case of(String scene, List<Shape> shapes, int rayCount) {
            Bounds box = finiteBox(shapes);
            List<Ray> rays = AccelScenes.rays(box, shapes, 17, rayCount);
            double[] tMins = new double[rays.size()];
            Hit[] truth = new Hit[rays.size()];
            boolean[] found = new boolean[rays.size()];
            BruteForce bruteForce = new BruteForce(shapes);
            RayCounters counters = new RayCounters();
            for (int i = 0; i < rays.size(); i++) {
                // Every fourth ray starts its search beyond 0 (as a secondary ray's tMin would be).
                tMins[i] = i % 4 == 3 ? 0.3 * box.diagonal().length() : 0;
                truth[i] = new Hit();
                found[i] = bruteForce.closestHit(rays.get(i), tMins[i], truth[i], counters);
            }
            return new Case(scene, shapes, rays, tMins, truth, found);
        }

        @Override
        public String toString() { return scene; }
    }

    /**
     * A scene by name, its rays and brute force's answers computed when the first structure needs them (inside
     * a test, so that a stub the scene runs into, as in the student skeleton, is that test's outcome and not
     * an error of the whole parameterized test), then shared by the other structures.
     */
    static final class LazyCase {
        private final String name;
        private final Supplier<Case> make;
        private Case made;

        LazyCase(String name, Supplier<Case> make) {
            this.name = name;
            this.make = make;
        }

        synchronized Case get() {
            if (made == null) made = make.get();
            return made;
        }

        @Override
        public String toString() { return name; }
    }

    static Stream<Arguments> cases() {
        List<LazyCase> scenes = List.of(
                new LazyCase("bunny", () -> Case.of("bunny", AccelScenes.mesh("bunny.off"), 1500)),
                new LazyCase("teapot", () -> Case.of("teapot", AccelScenes.mesh("teapot.obj"), 4000)),
                new LazyCase("cornell box", () -> Case.of("cornell box", AccelScenes.mesh("cornell_box.obj"), 6000)),
                new LazyCase("soup", () -> Case.of("soup", List.of(AccelScenes.soup(11, 3000)), 6000)),
                new LazyCase("mixed shapes and instances", () -> Case.of("mixed shapes and instances", AccelScenes.mixed(5), 6000)),
                // The structures call the mesh's own test, whichever form it uses.
                new LazyCase("teapot, watertight triangle test",
                        () -> Case.of("teapot, watertight triangle test", watertight(AccelScenes.mesh("teapot.obj")), 3000)),
                new LazyCase("soup, watertight triangle test",
                        () -> Case.of("soup, watertight triangle test", watertight(List.of(AccelScenes.soup(12, 3000))), 4000)));
        List<Arguments> args = new ArrayList<>();
        for (LazyCase c : scenes) for (Structure s : STRUCTURES) args.add(Arguments.of(s, c));
        return args.stream();
    }

    static List<Shape> watertight(List<Shape> shapes) {
        return shapes.stream().map(s -> (Shape) ((TriangleMesh) s).withIntersector(TriangleIntersector.WATERTIGHT)).toList();
    }

    @ParameterizedTest(name = "{0} on {1}")
    @MethodSource("cases")
    void everyStructureReturnsBruteForcesHitsAndAnyHitAgrees(Structure structure, LazyCase lazy) {
        Case scene = lazy.get();
        Accelerator accel = structure.build().apply(scene.shapes());
        assertEquals(new BruteForce(scene.shapes()).primitiveCount(), accel.primitiveCount(), "primitive count");
        RayCounters counters = new RayCounters();
        int hits = 0;
        for (int i = 0; i < scene.rays().size(); i++) {
            check(structure.name() + " on " + scene.scene(), i, scene.rays().get(i), scene.tMins()[i], scene.shapes(), scene.found()[i],
                    scene.truth()[i], accel, counters);
            if (scene.found()[i]) hits++;
        }
        assertTrue(hits > scene.rays().size() / 5, "enough rays hit something to compare: " + hits + " of " + scene.rays().size());
    }

    /** Compares one ray's hits with brute force's ({@code e}: whether it found one, {@code expected}: which). */
    static void check(String where, int i, Ray ray, double tMin, List<Shape> shapes, boolean e, Hit expected, Accelerator accel,
            RayCounters counters) {
        Hit actual = new Hit();
        boolean a = accel.closestHit(ray, tMin, actual, counters);
        String r = String.format(Locale.ROOT, "%s, ray %d (origin %s, direction %s, tMin %s)", where, i, ray.origin(), ray.direction(),
                tMin);
        if (e != a || e && (expected.t != actual.t || expected.shape != actual.shape || expected.primitive != actual.primitive
                || recordsUv(shapes, ray, tMin, expected) && (expected.u != actual.u || expected.v != actual.v))) {
            fail(r + ": brute force " + describe(e, expected) + ", " + accel.name() + " " + describe(a, actual));
        }
        boolean any = accel.anyHit(ray, tMin, Double.POSITIVE_INFINITY, new Hit(), counters);
        if (any != e) fail(r + ": any-hit says " + any + " but brute force's closest hit is " + describe(e, expected));
        if (e) {
            if (!accel.anyHit(ray, tMin, Math.nextUp(expected.t), new Hit(), counters)) {
                fail(r + ": any-hit finds nothing before nextUp(t) = " + Math.nextUp(expected.t) + ", but the closest hit is at t = "
                        + expected.t);
            }
            if (accel.anyHit(ray, tMin, expected.t, new Hit(), counters)) {
                fail(r + ": any-hit finds something before t = " + expected.t + ", where brute force's closest hit is");
            }
        }
    }

    /** Whether the hit's shape records its own (u, v) (triangles, quads do; spheres and planes leave them as they were). */
    static boolean recordsUv(List<Shape> shapes, Ray ray, double tMin, Hit hit) {
        Hit again = new Hit();
        again.u = again.v = Double.NaN;
        shapes.get(hit.shape).intersect(hit.primitive, ray, tMin, again);
        return !Double.isNaN(again.u);
    }

    static String describe(boolean found, Hit h) {
        return found
                ? String.format(Locale.ROOT, "hits shape %d primitive %d at t = %s (u %s, v %s)", h.shape, h.primitive, h.t, h.u, h.v)
                : "misses";
    }

    static Bounds finiteBox(List<Shape> shapes) {
        Bounds b = Bounds.EMPTY;
        for (Shape s : shapes) if (s.bounds().isBounded()) b = b.union(s.bounds());
        return b;
    }

    @Test
    void ofTrianglesHitAtExactlyTheSameDistanceTheLowestShapeAndPrimitiveIsReportedByEveryStructure() {
        // The same triangle four times: twice in one mesh, once in each of two more meshes, in shape order 0, 1, 2.
        double[] one = {-1, -1, 0, 1, -1, 0, 0, 1, 0};
        double[] twice = new double[18];
        System.arraycopy(one, 0, twice, 0, 9);
        System.arraycopy(one, 0, twice, 9, 9);
        List<Shape> shapes = new ArrayList<>();
        shapes.add(AccelScenes.soup(3, 50)); // other triangles
        shapes.add(new TriangleMesh(twice, new int[] {0, 1, 2, 3, 4, 5}, null, null, Transform.IDENTITY));
        shapes.add(new TriangleMesh(one, new int[] {0, 1, 2}, null, null, Transform.IDENTITY));
        RayCounters counters = new RayCounters();
        for (Structure s : STRUCTURES) {
            Accelerator accel = s.build().apply(shapes);
            for (int i = 0; i < 50; i++) {
                Ray ray = new Ray(new Vec3(-0.5 + i * 0.02, -0.3 + i * 0.01, 3), new Vec3(0, 0, -1));
                Hit hit = new Hit();
                Hit truth = new Hit();
                new BruteForce(shapes).closestHit(ray, 0, truth, counters);
                assertTrue(accel.closestHit(ray, 0, hit, counters), s + ": ray " + i + " hits the stacked triangles");
                if (truth.t == 3) {
                    assertEquals(1, hit.shape, s + ": ray " + i + ": of four triangles at t = 3 the first mesh's comes first");
                    assertEquals(0, hit.primitive, s + ": ray " + i + ": and of its two the first");
                }
                assertEquals(truth.shape, hit.shape, s + ": ray " + i + ": the shape brute force reports");
                assertEquals(truth.primitive, hit.primitive, s + ": ray " + i + ": the primitive brute force reports");
            }
        }
    }

    @Test
    void anEmptySceneAndAPlaneAloneAreHandled() {
        Ray ray = new Ray(new Vec3(0, 1, 0), new Vec3(0, -1, 0));
        RayCounters counters = new RayCounters();
        for (Structure s : STRUCTURES) {
            Accelerator empty = s.build().apply(List.of());
            assertTrue(!empty.closestHit(ray, 0, new Hit(), counters), s + ": nothing to hit in an empty scene");
            assertTrue(!empty.anyHit(ray, 0, Double.POSITIVE_INFINITY, new Hit(), counters), s + ": any-hit in an empty scene");
            Accelerator plane = s.build().apply(List.of(viscomp.raytrace.geometry.Plane.through(Vec3.ZERO, Vec3.Y)));
            Hit hit = new Hit();
            assertTrue(plane.closestHit(ray, 0, hit, counters), s + ": the plane y = 0 below the origin");
            assertEquals(1, hit.t, s + ": at t = 1");
            assertTrue(plane.anyHit(ray, 0, 2, new Hit(), counters), s + ": any-hit finds the plane");
            assertTrue(!plane.anyHit(ray, 0, 0.5, new Hit(), counters), s + ": but not before t = 0.5");
        }
    }
}
