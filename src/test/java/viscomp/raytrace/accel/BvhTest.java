package viscomp.raytrace.accel;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.camera.Camera;
import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.geometry.TransformedShape;
import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.math.Bounds;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Transform;
import viscomp.raytrace.math.Vec3;

@Tag("raytrace-bvh")
class BvhTest {
    private static final float[] UNIT_BOX = {1, 1, 1, 2, 2, 2};

    private static boolean slab(double ox, double oy, double oz, double dx, double dy, double dz, double tMin, double tMax) {
        return Bvh.slabEntry(UNIT_BOX, 0, ox, oy, oz, 1 / dx, 1 / dy, 1 / dz, tMin, tMax) != Double.POSITIVE_INFINITY;
    }

    /** The BVH over {@code shapes} as {@link Bvh} builds it: its references, and the tree its builder makes of them. */
    private record Built(SceneReferences refs, BvhBuilder.Tree tree) {
        static Built of(List<Shape> shapes, Bvh.Options options) {
            SceneReferences refs = new SceneReferences(shapes, options);
            return new Built(refs, BvhBuilder.build(refs.boxes(), refs.centroids(), options));
        }

        float[] floats() { return tree.nodes().floats; }

        /** The shape and primitive of leaf entry i. */
        int shape(int i) { return refs.shapeOf[tree.order()[i]]; }

        int primitive(int i) { return refs.primitiveOf[tree.order()[i]]; }
    }

    private static void expectSlab(boolean expected, String ray, double ox, double oy, double oz, double dx, double dy, double dz,
            double tMin, double tMax) {
        boolean seen = slab(ox, oy, oz, dx, dy, dz, tMin, tMax);
        if (seen != expected) {
            fail(String.format(Locale.ROOT,
                    "the box [1, 2] x [1, 2] x [1, 2] and the ray from (%s, %s, %s) along (%s, %s, %s), t in [%s, %s] (%s): "
                            + "expected %s, the slab test said %s",
                    ox, oy, oz, dx, dy, dz, tMin, tMax, ray, expected ? "a hit" : "a miss", seen ? "hit" : "miss"));
        }
    }

    @Test
    @Graded(lab = "raytrace-bvh", points = 2, hint = "Step 1: the slab test (Bvh.slabEntry): the interval of t inside each pair of planes, their overlap with [tMin, tMax], and where it begins")
    void theSlabTestKeepsRaysThatCrossTheBoxAndRejectsRaysThatPassIt() {
        double inf = Double.POSITIVE_INFINITY;
        expectSlab(true, "straight through along x", 0, 1.5, 1.5, 1, 0, 0, 0, inf);
        expectSlab(true, "along -x, coming from the other side", 3, 1.5, 1.5, -1, 0, 0, 0, inf);
        expectSlab(true, "diagonally through two corners", 0, 0, 0, 1, 1, 1, 0, inf);
        expectSlab(true, "starting inside the box", 1.5, 1.5, 1.5, -0.3, 0.8, 0.2, 0, inf);
        expectSlab(false, "passing above it", 0, 3, 1.5, 1, 0, 0, 0, inf);
        expectSlab(false, "the box is behind the ray", 3, 1.5, 1.5, 1, 0, 0, 0, inf);
        expectSlab(false, "it crosses the x slab for t in [1, 2] but the y slab only for t in [5, 10]", 0, 0, 1.5, 1, 0.2, 0, 0, inf);
        expectSlab(false, "the box begins at t = 1, after tMax = 0.5", 0, 1.5, 1.5, 1, 0, 0, 0, 0.5);
        expectSlab(false, "the box ends at t = 2, before tMin = 2.5", 0, 1.5, 1.5, 1, 0, 0, 2.5, inf);
        expectSlab(true, "tMin = 1.5 is inside the box", 0, 1.5, 1.5, 1, 0, 0, 1.5, inf);
        expectSlab(false, "parallel to the y and z planes (1 / V = infinity) but outside the z slab", 0, 1.5, 5, 1, 0, 0, 0, inf);
        expectSlab(true, "along -z from above the box (1 / V_x and 1 / V_y infinite)", 1.2, 1.7, 9, 0, 0, -1, 0, inf);
        // Where the ray enters: the largest entry of the three slabs, or tMin when it starts inside.
        expectEntry(1, "straight through along x: enters at x = 1", 0, 1.5, 1.5, 1, 0, 0, 0, inf);
        expectEntry(1, "along -x from x = 3: enters at x = 2", 3, 1.5, 1.5, -1, 0, 0, 0, inf);
        expectEntry(2, "from (0, -1, 1.5) along (1, 1, 0): the x slab from t = 1, the y slab from t = 2", 0, -1, 1.5, 1, 1, 0, 0, inf);
        expectEntry(0, "starting inside the box: tMin", 1.5, 1.5, 1.5, -0.3, 0.8, 0.2, 0, inf);
        expectEntry(1.5, "tMin = 1.5 is inside the box: tMin", 0, 1.5, 1.5, 1, 0, 0, 1.5, inf);
        expectEntry(8, "along -z from z = 10: enters at z = 2", 1.2, 1.7, 10, 0, 0, -1, 0, inf);
    }

    private static void expectEntry(double expected, String ray, double ox, double oy, double oz, double dx, double dy, double dz,
            double tMin, double tMax) {
        double seen = Bvh.slabEntry(UNIT_BOX, 0, ox, oy, oz, 1 / dx, 1 / dy, 1 / dz, tMin, tMax);
        assertEquals(expected, seen, 1e-12, String.format(Locale.ROOT,
                "the box [1, 2] x [1, 2] x [1, 2] and the ray from (%s, %s, %s) along (%s, %s, %s), t in [%s, %s] (%s): the ray enters at",
                ox, oy, oz, dx, dy, dz, tMin, tMax, ray));
    }

    @Test
    @Graded(lab = "raytrace-bvh", points = 2, hint = "Step 2: the SAH cost of a split (BvhBuilder.splitCost): traversal cost plus, per side, its primitives times its share of the node's surface area")
    void theSahCostOfASplitIsOneTraversalStepPlusEachSidesPrimitivesTimesItsShareOfTheArea() {
        double[][] cases = {
                // belowArea, belowCount, aboveArea, aboveCount, nodeArea, traversalCost, expected
                {2, 3, 4, 5, 8, 1, 1 + (2 * 3 + 4 * 5) / 8.0},
                {1, 10, 1, 10, 4, 0.5, 0.5 + 20 / 4.0},
                {6, 1, 6, 1, 6, 0, 2},
        };
        for (double[] c : cases) {
            double cost = BvhBuilder.splitCost(c[0], (int) c[1], c[2], (int) c[3], c[4], c[5]);
            assertEquals(c[6], cost, 1e-12, String.format(Locale.ROOT,
                    "splitCost(belowArea %s, belowCount %d, aboveArea %s, aboveCount %d, nodeArea %s, traversalCost %s)", c[0], (int) c[1],
                    c[2], (int) c[3], c[4], c[5]));
        }
        // Two clusters of triangles far apart: the cheapest split of the root separates them.
        List<Shape> shapes = List.of(twoClusters());
        BvhNodes nodes = Built.of(shapes, new Bvh.Options(12, 4, 1, 1)).tree().nodes();
        float[] f = nodes.floats;
        int first = BvhNodes.boxOffset(1), second = BvhNodes.boxOffset(nodes.secondChild(0));
        assertTrue(f[first + 3] < 0 && f[second] > 0 || f[second + 3] < 0 && f[first] > 0,
                "the root's children should be the cluster near x = -10 and the one near x = +10, but their boxes are x in ["
                        + f[first] + ", " + f[first + 3] + "] and [" + f[second] + ", " + f[second + 3] + "]");
    }

    /** 40 small triangles around x = -10 and 40 around x = +10. */
    static TriangleMesh twoClusters() {
        double[] p = new double[9 * 80];
        java.util.SplittableRandom r = new java.util.SplittableRandom(4);
        for (int k = 0; k < 80; k++) {
            double cx = k < 40 ? -10 : 10;
            for (int j = 0; j < 3; j++) {
                p[9 * k + 3 * j] = cx + r.nextDouble(-1, 1);
                p[9 * k + 3 * j + 1] = r.nextDouble(-1, 1);
                p[9 * k + 3 * j + 2] = r.nextDouble(-1, 1);
            }
        }
        int[] t = new int[240];
        for (int i = 0; i < t.length; i++) t[i] = i;
        return new TriangleMesh(p, t, null, null, Transform.IDENTITY);
    }

    @Test
    @Graded(lab = "raytrace-bvh", points = 2, hint = "Steps 1 and 2: a ray should only test the triangles in the few leaves whose boxes it crosses")
    void onTheBunnyTheBvhTestsAThousandTimesFewerTrianglesPerRayThanBruteForce() {
        List<Shape> bunny = AccelScenes.mesh("bunny.off");
        Camera camera = AccelScenes.bunnyCamera(bunny.get(0).bounds(), 32);
        Accelerator bvh = new Bvh(bunny), bruteForce = new BruteForce(bunny);
        RayCounters withBvh = new RayCounters(), withBruteForce = new RayCounters();
        int rays = 0;
        for (int y = 0; y < 32; y++) {
            for (int x = 0; x < 32; x++) {
                Ray ray = camera.ray(x + 0.5, y + 0.5);
                Hit a = new Hit(), b = new Hit();
                boolean hitA = bvh.closestHit(ray, 0, a, withBvh);
                boolean hitB = bruteForce.closestHit(ray, 0, b, withBruteForce);
                assertEquals(hitB, hitA, "pixel (" + x + ", " + y + "): the BVH and brute force must agree on whether the bunny is hit");
                if (hitB) assertEquals(b.t, a.t, "pixel (" + x + ", " + y + "): the BVH's closest hit must be brute force's");
                rays++;
            }
        }
        double perRayBvh = withBvh.tests.primitive / (double) rays, perRayBruteForce = withBruteForce.tests.primitive / (double) rays;
        assertTrue(perRayBvh * 1000 <= perRayBruteForce, String.format(Locale.ROOT,
                "triangle tests per primary ray on the bunny: brute force %.0f, the BVH %.1f; expected at least 1000 times fewer",
                perRayBruteForce, perRayBvh));
        double boxesPerRay = withBvh.tests.box / (double) rays;
        assertTrue(boxesPerRay <= 80, String.format(Locale.ROOT, "box tests per primary ray: %.1f, expected at most 80", boxesPerRay));
    }

    @Test
    void onDesignsBunnyViewAPrimaryRayTestsAtMostTenTrianglesAndEightyBoxes() {
        List<Shape> bunny = AccelScenes.mesh("bunny.off");
        Camera camera = AccelScenes.bunnyCamera(bunny.get(0).bounds(), 128);
        Bvh bvh = new Bvh(bunny);
        RayCounters counters = new RayCounters();
        for (int y = 0; y < 128; y++) for (int x = 0; x < 128; x++) bvh.closestHit(camera.ray(x + 0.5, y + 0.5), 0, new Hit(), counters);
        double rays = 128 * 128;
        assertTrue(counters.tests.primitive / rays <= 10,
                "triangle tests per primary ray: " + counters.tests.primitive / rays + ", target at most 10");
        assertTrue(counters.tests.box / rays <= 80, "box tests per primary ray: " + counters.tests.box / rays + ", target at most 80");
        double bytesPerTriangle = bvh.memoryBytes() / (double) bvh.primitiveCount();
        assertTrue(bytesPerTriangle <= 64,
                "the BVH keeps " + bytesPerTriangle + " bytes a triangle beyond the triangles; target at most 64");
    }

    @Test
    void theSameInputGivesTheSameTreeWhateverTheNumberOfThreads() {
        List<Shape> bunny = AccelScenes.mesh("bunny.off");
        Built one = Built.of(bunny, Bvh.Options.defaults().withThreads(1));
        for (int threads : new int[] {1, 2, 3}) {
            Built other = Built.of(bunny, Bvh.Options.defaults().withThreads(threads));
            assertArrayEquals(one.floats(), other.floats(),
                    threads + " threads: the nodes (boxes, links, counts) differ from a build on 1 thread");
            assertArrayEquals(one.tree().order(), other.tree().order(), threads + " threads: the leaves' reference order differs");
        }
    }

    @Test
    void everyNodesFloatBoxContainsItsChildrenAndEveryPrimitiveIsInExactlyOneLeaf() {
        for (List<Shape> scene : List.of(List.<Shape>of(AccelScenes.soup(7, 2000)), AccelScenes.mixed(9),
                AccelScenes.mesh("cornell_box.obj"))) {
            Built bvh = Built.of(scene, new Bvh.Options(8, 2, 1, 2));
            int[] seen = new int[bvh.refs().count()];
            checkNode(scene, bvh, 0, seen);
            for (int i = 0; i < seen.length; i++) assertEquals(1, seen[i], "leaf entry " + i + " should be in exactly one leaf");
            List<String> refs = new ArrayList<>();
            for (int i = 0; i < seen.length; i++) refs.add(bvh.shape(i) + "/" + bvh.primitive(i));
            assertEquals(refs.size(), new java.util.HashSet<>(refs).size(), "no reference appears twice");
        }
    }

    /** Checks the subtree at {@code node}; returns the index after it. */
    private static int checkNode(List<Shape> scene, Built bvh, int node, int[] seen) {
        BvhNodes nodes = bvh.tree().nodes();
        float[] f = nodes.floats;
        int o = BvhNodes.boxOffset(node);
        if (nodes.isLeaf(node)) {
            for (int i = nodes.firstReference(node); i < nodes.firstReference(node) + nodes.referenceCount(node); i++) {
                seen[i]++;
                Shape s = scene.get(bvh.shape(i));
                Bounds b = bvh.primitive(i) >= 0 ? s.primitiveBounds(bvh.primitive(i)) : s.bounds();
                assertContains(f, o, b,
                        "leaf " + node + ", entry " + i + " (shape " + bvh.shape(i) + " primitive " + bvh.primitive(i) + ")");
            }
            return node + 1;
        }
        int second = nodes.secondChild(node);
        assertContains(f, o, floatBox(f, BvhNodes.boxOffset(node + 1)), "node " + node + ", first child");
        assertContains(f, o, floatBox(f, BvhNodes.boxOffset(second)), "node " + node + ", second child");
        int next = checkNode(scene, bvh, node + 1, seen);
        assertEquals(second, next, "node " + node + ": the second child follows the first child's subtree");
        return checkNode(scene, bvh, second, seen);
    }

    private static Bounds floatBox(float[] nodes, int o) {
        return new Bounds(new Vec3(nodes[o], nodes[o + 1], nodes[o + 2]), new Vec3(nodes[o + 3], nodes[o + 4], nodes[o + 5]));
    }

    private static void assertContains(float[] nodes, int o, Bounds b, String where) {
        for (int a = 0; a < 3; a++) {
            if (!(nodes[o + a] <= b.min().get(a) && nodes[o + 3 + a] >= b.max().get(a))) {
                fail(where + ": the node's float box " + floatBox(nodes, o) + " does not contain " + b + " on axis " + a);
            }
        }
    }

    @Test
    void aTransformedMeshIsAnInstanceOverItsOwnTreeBuiltOnceForAllItsInstances() {
        TriangleMesh mesh = AccelScenes.soup(2, 500);
        Transform a = Transform.translate(3, 0, 0), b = Transform.rotate(new Vec3(0, 1, 0), 90).times(Transform.scale(2, 1, 1));
        List<Shape> shapes = List.of(new TransformedShape(mesh, a), new TransformedShape(mesh, b));
        Bvh bvh = new Bvh(shapes);
        SceneReferences refs = new SceneReferences(shapes, Bvh.Options.defaults());
        // The top level holds two references, the instances; the inner tree is shared.
        assertEquals(2, refs.count(), "two instances, two references in the top-level tree");
        assertEquals(2L * mesh.triangleCount(), bvh.primitiveCount(), "each instance counts its mesh's triangles");
        assertTrue(refs.instances[0].inner() == refs.instances[1].inner(), "one object-space tree for both instances of the mesh");
        // A ray that misses both instances' boxes costs one box test and no triangle test.
        RayCounters counters = new RayCounters();
        assertTrue(!bvh.closestHit(new Ray(new Vec3(0, 50, 0), new Vec3(0, 1, 0)), 0, new Hit(), counters));
        assertEquals(0, counters.tests.primitive, "a ray away from both instances tests no triangle");
    }

    @Test
    void eachStructureIsChosenByItsName() {
        assertEquals(AcceleratorKind.KDTREE, Accelerators.parse("kdtree"));
        assertEquals(AcceleratorKind.BVH, Accelerators.parse("bvh"));
        assertEquals(AcceleratorKind.NONE, Accelerators.parse("none"));
    }

    @Test
    void optionsOutsideTheirRangeAreRefused() {
        assertThrows(IllegalArgumentException.class, () -> new Bvh.Options(1, 4, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new Bvh.Options(12, 0, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new Bvh.Options(12, 4, -1, 1));
        assertThrows(IllegalArgumentException.class, () -> new Bvh.Options(12, 4, 1, 0));
    }
}
