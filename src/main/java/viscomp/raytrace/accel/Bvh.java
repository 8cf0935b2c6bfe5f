package viscomp.raytrace.accel;

import java.util.List;

import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.math.Bounds;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

/**
 * The slides' "bounding volume hierarchies": boxes around boxes, so a ray that misses a box skips everything
 * inside it. Built by the surface area heuristic ({@link BvhBuilder}); traversed near child first, skipping
 * every box that starts beyond the closest hit found so far.
 *
 * <p>The hot loop reads flat arrays, no object per node: the nodes ({@link BvhNodes}, 32 bytes each, as
 * pbrt-v4's), and the references in leaf order in {@code leafShape}/{@code leafPrimitive}. A leaf's references
 * are next to each other in those arrays (the build sorts them), so testing a leaf reads one run of memory.
 */
public final class Bvh implements Accelerator {
    /**
     * How to build: {@code buckets} of the binned SAH, at most {@code maxLeafSize} primitives a leaf unless the
     * SAH prefers splitting, {@code traversalCost} of one node step in units of a primitive test, {@code threads}.
     */
    public record Options(int buckets, int maxLeafSize, double traversalCost, int threads) {
        public Options {
            if (buckets < 2 || buckets > 1024) throw new IllegalArgumentException("buckets must be 2 to 1024, not " + buckets);
            if (maxLeafSize < 1 || maxLeafSize > 255) {
                throw new IllegalArgumentException("maxLeafSize must be 1 to 255, not " + maxLeafSize);
            }
            if (!(traversalCost >= 0) || !Double.isFinite(traversalCost)) {
                throw new IllegalArgumentException("traversalCost must be >= 0, not " + traversalCost);
            }
            if (threads < 1) throw new IllegalArgumentException("threads must be at least 1, not " + threads);
        }

        /**
         * pbrt-v4's 12 buckets and at most 4 primitives a leaf; a node step costs one primitive test (pbrt-v4: half
         * of one), measured as fast on the bunny with 46 instead of 68 bytes a triangle (README, "Acceleration"); all cores.
         */
        public static Options defaults() { return new Options(12, 4, 1, Runtime.getRuntime().availableProcessors()); }

        public Options withThreads(int t) { return new Options(buckets, maxLeafSize, traversalCost, t); }
    }

    private final SceneReferences refs;
    private final BvhNodes nodes;
    /** The references (shape, primitive) in leaf order: the scene references' own arrays, reordered. */
    private final int[] leafShape;
    private final int[] leafPrimitive;

    public Bvh(List<Shape> shapes) { this(shapes, Options.defaults()); }

    public Bvh(List<Shape> shapes, Options options) {
        refs = new SceneReferences(shapes, options);
        int n = refs.count();
        if (n == 0) {
            nodes = new BvhNodes(0);
            leafShape = leafPrimitive = new int[0];
            return;
        }
        BvhBuilder.Tree tree = BvhBuilder.build(refs.boxes(), refs.centroids(), options);
        nodes = tree.nodes();
        refs.releaseBuildInput();
        if (tree.depth() >= TraversalScratch.STACK_SIZE) {
            throw new IllegalStateException("BVH too deep for the traversal stack: " + tree.depth());
        }
        // The references in leaf order: each leaf's are contiguous.
        refs.reorder(tree.order());
        leafShape = refs.shapeOf;
        leafPrimitive = refs.primitiveOf;
    }

    /**
     * The slab test: where does the ray P0 + tV enter the box {@code boxes[o .. o + 5]} (min x, y, z, max x, y, z),
     * if it meets it for some t with tMin <= t <= tMax? The box is the overlap of three slabs, each the space
     * between two parallel planes; the ray is inside the x slab for t between (min_x - P0_x) / V_x and
     * (max_x - P0_x) / V_x (the nearer of the two first), and likewise for y and z. It meets the box where all
     * three intervals and [tMin, tMax] overlap: from the largest entry to the smallest exit. Returns that
     * largest entry (tMin when the ray starts inside the box), or {@code Double.POSITIVE_INFINITY} when the
     * intervals do not overlap (a miss). The traversal visits the nearer of two children first and skips a
     * postponed child once a hit closer than its entry is found.
     *
     * <p>The caller passes 1 / V per axis (infinite for a zero component: then the interval is all t, or none,
     * as the origin is inside the slab or not). Conservative bounds: each far distance is widened by
     * {@link Bounds#FAR_WIDENING} = 1 + 2 gamma(3) (pbrt's argument: min - P0, 1 / V and the product each round
     * once, so each computed distance is within gamma(3) of the exact one, near ones too; widening the far one
     * by twice that keeps every interval that overlaps exactly). The comparisons are written so that a NaN (a
     * zero direction component with the origin exactly on a slab plane, 0 * infinity) keeps the interval:
     * an unsure case counts as a hit. Callers have tMin >= 0, so a negative far distance is a box behind the
     * ray whether widened or not.
     */
    static double slabEntry(float[] boxes, int o, double ox, double oy, double oz, double invDx, double invDy, double invDz,
            double tMin, double tMax) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Ray tracer (raytrace-bvh) step 1: the slab test: where the ray enters and leaves each axis' slab, and where those intervals and [tMin, tMax] overlap");
        double t0 = tMin, t1 = tMax;
        double near = (boxes[o] - ox) * invDx, far = (boxes[o + 3] - ox) * invDx;
        if (near > far) { double s = near; near = far; far = s; }
        far *= Bounds.FAR_WIDENING;
        if (near > t0) t0 = near;
        if (far < t1) t1 = far;
        near = (boxes[o + 1] - oy) * invDy;
        far = (boxes[o + 4] - oy) * invDy;
        if (near > far) { double s = near; near = far; far = s; }
        far *= Bounds.FAR_WIDENING;
        if (near > t0) t0 = near;
        if (far < t1) t1 = far;
        near = (boxes[o + 2] - oz) * invDz;
        far = (boxes[o + 5] - oz) * invDz;
        if (near > far) { double s = near; near = far; far = s; }
        far *= Bounds.FAR_WIDENING;
        if (near > t0) t0 = near;
        if (far < t1) t1 = far;
        return t0 <= t1 ? t0 : Double.POSITIVE_INFINITY;
        // END SOLUTION
    }

    @Override
    public String name() { return AcceleratorKind.BVH.id(); }

    @Override
    public Bounds bounds() { return refs.bounds; }

    @Override
    public long primitiveCount() { return refs.primitiveCount; }

    /** Nodes in the tree. */
    public int nodeCount() { return nodes.count(); }

    /** Bytes the tree keeps beyond the shapes: its nodes and its two references a primitive. */
    public long memoryBytes() {
        return (long) BvhNodes.BYTES * nodeCount() + 4L * leafShape.length + 4L * leafPrimitive.length;
    }

    @Override
    public boolean closestHit(Ray ray, double tMin, Hit hit, RayCounters counters, TraversalScratch traversal) {
        boolean found = refs.closestUnbounded(ray, tMin, hit, counters, traversal);
        if (nodeCount() == 0) return found;
        return traverseClosest(ray, tMin, hit, found, -1, counters, traversal) || found;
    }

    @Override
    public boolean anyHit(Ray ray, double tMin, double tMax, Hit scratch, RayCounters counters, TraversalScratch traversal) {
        if (refs.anyUnbounded(ray, tMin, tMax, scratch, counters, traversal)) return true;
        return nodeCount() > 0 && traverseAny(ray, tMin, tMax, scratch, counters, traversal);
    }

    /**
     * An instance's closest hit: {@code ray} is in this tree's (object) space, hits are reported as shape {@code reportAs},
     * and {@code traversal} is the memory of this nested traversal.
     */
    boolean closestInInstance(Ray ray, double tMin, Hit hit, boolean found, int reportAs, RayCounters counters,
            TraversalScratch traversal) {
        return nodeCount() > 0 && traverseClosest(ray, tMin, hit, found, reportAs, counters, traversal);
    }

    boolean anyInInstance(Ray ray, double tMin, double tMax, Hit scratch, RayCounters counters, TraversalScratch traversal) {
        return nodeCount() > 0 && traverseAny(ray, tMin, tMax, scratch, counters, traversal);
    }

    /**
     * Nearer child first: at an inner node both children's boxes are tested, the one the ray enters first is
     * visited next and the other pushed with its entry distance; every box is tested against (tMin, hit.t], so
     * once a hit is found the boxes beyond it are not entered, and a pushed child whose entry lies beyond the
     * closest hit found since is dropped when it comes off the stack, without a second test (its entry is what a
     * second test would compare). Returns whether this traversal found a (closer) hit.
     */
    private boolean traverseClosest(Ray ray, double tMin, Hit hit, boolean found, int reportAs, RayCounters counters,
            TraversalScratch traversal) {
        Vec3 origin = ray.origin(), dir = ray.direction();
        double ox = origin.x(), oy = origin.y(), oz = origin.z();
        double invDx = 1 / dir.x(), invDy = 1 / dir.y(), invDz = 1 / dir.z();
        int[] stack = traversal.nodeStack;
        double[] entries = traversal.entryStack;
        BvhNodes nodes = this.nodes;
        float[] boxes = nodes.floats;
        int[] leafShape = this.leafShape, leafPrimitive = this.leafPrimitive;
        long boxTests = 1, primitiveTests = 0;
        boolean foundHere = false;
        // hit.t widened like a far distance: a box whose entry rounds to just above a hit's t is not skipped.
        double limit = hit.t * Bounds.FAR_WIDENING;
        if (slabEntry(boxes, 0, ox, oy, oz, invDx, invDy, invDz, tMin, limit) == Double.POSITIVE_INFINITY) {
            counters.tests.box += boxTests;
            return false;
        }
        int sp = 0, node = 0;
        search : while (true) {
            if (!nodes.isLeaf(node)) {
                int first = node + 1, second = nodes.secondChild(node);
                double e1 = slabEntry(boxes, BvhNodes.boxOffset(first), ox, oy, oz, invDx, invDy, invDz, tMin, limit);
                double e2 = slabEntry(boxes, BvhNodes.boxOffset(second), ox, oy, oz, invDx, invDy, invDz, tMin, limit);
                boxTests += 2;
                if (e1 != Double.POSITIVE_INFINITY) {
                    if (e2 != Double.POSITIVE_INFINITY) {
                        if (e2 < e1) {
                            entries[sp] = e1;
                            stack[sp++] = first;
                            node = second;
                        } else {
                            entries[sp] = e2;
                            stack[sp++] = second;
                            node = first;
                        }
                    } else node = first;
                    continue;
                }
                if (e2 != Double.POSITIVE_INFINITY) {
                    node = second;
                    continue;
                }
            } else {
                for (int i = nodes.firstReference(node), end = i + nodes.referenceCount(node); i < end; i++) {
                    int s = leafShape[i], k = leafPrimitive[i];
                    if (k >= 0) primitiveTests++;
                    int reported = reportAs < 0 ? s : reportAs;
                    if (refs.closest(s, k, reported, ray, tMin, hit, found || foundHere, counters, traversal)) foundHere = true;
                }
                limit = hit.t * Bounds.FAR_WIDENING;
            }
            while (sp > 0) {
                node = stack[--sp];
                if (entries[sp] <= limit) continue search;
            }
            break;
        }
        counters.tests.box += boxTests;
        counters.tests.primitive += primitiveTests;
        return foundHere;
    }

    /** Any hit: the same walk, stopping at the first primitive hit (a shadow ray needs no more). */
    private boolean traverseAny(Ray ray, double tMin, double tMax, Hit scratch, RayCounters counters, TraversalScratch traversal) {
        Vec3 origin = ray.origin(), dir = ray.direction();
        double ox = origin.x(), oy = origin.y(), oz = origin.z();
        double invDx = 1 / dir.x(), invDy = 1 / dir.y(), invDz = 1 / dir.z();
        int[] stack = traversal.nodeStack;
        BvhNodes nodes = this.nodes;
        float[] boxes = nodes.floats;
        long boxTests = 1, primitiveTests = 0;
        double limit = tMax * Bounds.FAR_WIDENING; // widened as in traverseClosest
        boolean hit = false;
        if (slabEntry(boxes, 0, ox, oy, oz, invDx, invDy, invDz, tMin, limit) == Double.POSITIVE_INFINITY) {
            counters.tests.box += boxTests;
            return false;
        }
        int sp = 0, node = 0;
        search : while (true) {
            if (!nodes.isLeaf(node)) {
                int first = node + 1, second = nodes.secondChild(node);
                double e1 = slabEntry(boxes, BvhNodes.boxOffset(first), ox, oy, oz, invDx, invDy, invDz, tMin, limit);
                double e2 = slabEntry(boxes, BvhNodes.boxOffset(second), ox, oy, oz, invDx, invDy, invDz, tMin, limit);
                boxTests += 2;
                if (e1 != Double.POSITIVE_INFINITY) {
                    if (e2 != Double.POSITIVE_INFINITY) {
                        if (e2 < e1) {
                            stack[sp++] = first;
                            node = second;
                        } else {
                            stack[sp++] = second;
                            node = first;
                        }
                    } else node = first;
                    continue;
                }
                if (e2 != Double.POSITIVE_INFINITY) {
                    node = second;
                    continue;
                }
            } else {
                for (int i = nodes.firstReference(node), end = i + nodes.referenceCount(node); i < end; i++) {
                    int k = leafPrimitive[i];
                    if (k >= 0) primitiveTests++;
                    if (refs.any(leafShape[i], k, ray, tMin, tMax, scratch, counters, traversal)) {
                        hit = true;
                        break search;
                    }
                }
            }
            if (sp == 0) break;
            node = stack[--sp];
        }
        counters.tests.box += boxTests;
        counters.tests.primitive += primitiveTests;
        return hit;
    }
}
