package viscomp.raytrace.accel;

import java.util.Arrays;
import java.util.List;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.RecursiveTask;

import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.math.Bounds;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

/**
 * The slides' spatial data structure: a BSP tree whose planes are axis-aligned (a kd-tree). "Partition space
 * and place objects within subregions; only consider subregions that the ray passes through; avoid computing
 * intersections twice if an object lies inside multiple subregions." Each inner node cuts its cell in two at
 * a plane chosen by the surface area heuristic (pbrt-v3's costs: a primitive test 80, a traversal step 1, a
 * bonus for cutting off empty space); a primitive goes into every cell its box overlaps. The ray visits the
 * cells it crosses front to back and stops at the first cell that contains the closest hit so far. A
 * primitive in several cells is tested once per ray: each thread's mailbox remembers which ray tested it last.
 *
 * <p>Flat arrays in the hot loop: 16 bytes a node, two longs (pbrt's layout, with a double split): an inner node's
 * split position (a double's bits) and the index of its child above the plane (the one below follows it) with the
 * axis in the low two bits; a leaf's one reference itself, or the first of its entries in {@code leafRefs}, and its
 * count with 3 in the low two bits. (A float split, as pbrt's, would round the plane off the box faces it is chosen
 * at, and every triangle touching the plane would then straddle it: measured, twice the primitive tests.)
 */
public final class KdTree implements Accelerator {
    /**
     * pbrt-v3's parameters: {@code intersectionCost} and {@code traversalCost} of the SAH, the {@code emptyBonus}
     * for a split with an empty side, at most {@code maxPrimitives} a leaf unless no split pays, and the depth
     * limit ({@code maxDepth} 0: 8 + 1.3 log2 N).
     */
    public record Options(double intersectionCost, double traversalCost, double emptyBonus, int maxPrimitives, int maxDepth, int threads) {
        public Options {
            if (!(intersectionCost > 0) || !(traversalCost >= 0) || !(emptyBonus >= 0 && emptyBonus < 1)) {
                throw new IllegalArgumentException("costs must be positive and the empty bonus in [0, 1)");
            }
            if (maxPrimitives < 1 || maxDepth < 0 || maxDepth > 60) throw new IllegalArgumentException("maxPrimitives >= 1, maxDepth 0 to 60");
            if (threads < 1) throw new IllegalArgumentException("threads must be at least 1, not " + threads);
        }

        public static Options defaults() { return new Options(80, 1, 0.5, 1, 0, Runtime.getRuntime().availableProcessors()); }

        public Options withThreads(int t) { return new Options(intersectionCost, traversalCost, emptyBonus, maxPrimitives, maxDepth, t); }
    }

    private static final int LEAF = 3;
    /** Nodes with at least this many references build their two sides as parallel tasks. */
    private static final int PARALLEL_MIN = 2048;

    private final SceneReferences refs;
    private final Options options;
    private final double[] rootBox;      // min x y z, max x y z of all bounded references
    /** Two longs a node: split bits (inner) or the reference or first leaf entry (leaf); above << 2 | axis (inner) or count << 2 | 3 (leaf). */
    private final long[] nodes;
    /** Leaves' references (indices into refs' shapeOf/primitiveOf), a reference once in each leaf whose cell it overlaps. */
    private final int[] leafRefs;
    private final int depth;

    public KdTree(List<Shape> shapes) { this(shapes, Options.defaults()); }

    public KdTree(List<Shape> shapes, Options options) {
        this.options = options;
        refs = new SceneReferences(shapes, Bvh.Options.defaults().withThreads(options.threads()));
        int n = refs.count();
        rootBox = new double[6];
        if (n == 0) {
            nodes = new long[0];
            leafRefs = new int[0];
            depth = 0;
            return;
        }
        double[] boxes = refs.boxes();
        Arrays.fill(rootBox, 0, 3, Double.POSITIVE_INFINITY);
        Arrays.fill(rootBox, 3, 6, Double.NEGATIVE_INFINITY);
        for (int r = 0; r < n; r++) {
            for (int a = 0; a < 3; a++) {
                rootBox[a] = Math.min(rootBox[a], boxes[6 * r + a]);
                rootBox[3 + a] = Math.max(rootBox[3 + a], boxes[6 * r + 3 + a]);
            }
        }
        int maxDepth = options.maxDepth() > 0 ? options.maxDepth() : (int) Math.round(8 + 1.3 * (Math.log(n) / Math.log(2)));
        int[] all = new int[n];
        for (int i = 0; i < n; i++) all[i] = i;
        Builder builder = new Builder(boxes, options);
        Node root;
        if (options.threads() > 1 && n >= PARALLEL_MIN) {
            ForkJoinPool pool = new ForkJoinPool(options.threads());
            try {
                root = pool.invoke(builder.task(all, rootBox.clone(), maxDepth, 0));
            } finally {
                pool.shutdown();
            }
        } else {
            root = builder.build(all, rootBox.clone(), maxDepth, 0, false);
        }
        refs.releaseBuildInput();
        int[] size = new int[3];   // nodes, leaf entries, depth
        measure(root, 1, size);
        nodes = new long[2 * size[0]];
        leafRefs = new int[size[1]];
        depth = size[2];
        if (depth >= TraversalScratch.STACK_SIZE) throw new IllegalStateException("kd-tree too deep for the traversal stack: " + depth);
        flatten(root, 0, new int[1]);
    }

    /** A node while building. */
    private static final class Node {
        int axis = LEAF;
        double position;
        Node below, above;
        int[] refs;
    }

    private static void measure(Node node, int level, int[] size) {
        size[0]++;
        size[2] = Math.max(size[2], level);
        if (node.axis == LEAF) {
            size[1] += node.refs.length;
        } else {
            measure(node.below, level + 1, size);
            measure(node.above, level + 1, size);
        }
    }

    private int flatten(Node node, int index, int[] nextLeafEntry) {
        if (node.axis == LEAF) {
            int count = node.refs.length;
            // A leaf of one reference keeps it in the node: no detour through leafRefs (most leaves, at one primitive a leaf).
            nodes[2 * index] = count == 1 ? node.refs[0] : nextLeafEntry[0];
            nodes[2 * index + 1] = (long) count << 2 | LEAF;
            System.arraycopy(node.refs, 0, leafRefs, nextLeafEntry[0], count);
            nextLeafEntry[0] += count;
            return index + 1;
        }
        nodes[2 * index] = Double.doubleToRawLongBits(node.position);
        int above = flatten(node.below, index + 1, nextLeafEntry);
        nodes[2 * index + 1] = (long) above << 2 | node.axis;
        return flatten(node.above, above, nextLeafEntry);
    }

    /** The SAH build, pbrt-v3's rules, deterministic in parallel (each node's work depends only on its own input). */
    private static final class Builder {
        private final double[] boxes;
        private final Options o;

        Builder(double[] boxes, Options o) {
            this.boxes = boxes;
            this.o = o;
        }

        RecursiveTask<Node> task(int[] refs, double[] cell, int depthLeft, int badRefines) {
            return new RecursiveTask<>() {
                private static final long serialVersionUID = 1L;

                @Override
                protected Node compute() { return build(refs, cell, depthLeft, badRefines, true, new Sweep()); }
            };
        }

        /** The sorted box faces of a node's references: one per task, reused by each node it builds (needed only before it recurses). */
        private static final class Sweep {
            double[] mins = new double[0], maxs = mins, flats = mins;

            void ensure(int n) {
                if (mins.length < n) {
                    mins = new double[n];
                    maxs = new double[n];
                    flats = new double[n];
                }
            }
        }

        Node build(int[] refs, double[] cell, int depthLeft, int badRefines, boolean parallel) {
            return build(refs, cell, depthLeft, badRefines, parallel, new Sweep());
        }

        private Node build(int[] refs, double[] cell, int depthLeft, int badRefines, boolean parallel, Sweep sweep) {
            Node node = new Node();
            int n = refs.length;
            if (n <= o.maxPrimitives() || depthLeft == 0) return leaf(node, refs);
            double cellArea = BvhBuilder.surfaceArea(cell, 0);
            int[] longest = axesByExtent(cell);
            double bestCost = Double.POSITIVE_INFINITY, bestPosition = 0;
            int bestAxis = -1;
            sweep.ensure(n);
            double[] mins = sweep.mins, maxs = sweep.maxs, flats = sweep.flats;
            // The longest axis first; the others only if it offers no split (pbrt's order).
            for (int tried = 0; tried < 3 && bestAxis < 0; tried++) {
                int axis = longest[tried];
                double lo = cell[axis], hi = cell[3 + axis];
                if (!(hi > lo)) continue;
                for (int i = 0; i < n; i++) {
                    mins[i] = boxes[6 * refs[i] + axis];
                    maxs[i] = boxes[6 * refs[i] + 3 + axis];
                }
                int flatCount = 0;
                for (int i = 0; i < n; i++) if (mins[i] == maxs[i]) flats[flatCount++] = mins[i];
                Arrays.sort(mins, 0, n);
                Arrays.sort(maxs, 0, n);
                Arrays.sort(flats, 0, flatCount);
                // Candidate planes: every box face inside the cell. A box goes below a plane at x if it reaches
                // below x (min < x), above if it reaches above (max > x), and to both if it lies in the plane;
                // a box that only touches the plane is on one side, so shared vertices do not copy triangles.
                int e1 = (axis + 1) % 3, e2 = (axis + 2) % 3;
                double d1 = cell[3 + e1] - cell[e1], d2 = cell[3 + e2] - cell[e2];
                int i = 0, j = 0, f = 0;   // i: mins < x, j: maxs <= x, f: flats < x
                while (i < n || j < n) {
                    double x = i < n && (j >= n || mins[i] <= maxs[j]) ? mins[i] : maxs[j];
                    while (i < n && mins[i] < x) i++;
                    while (j < n && maxs[j] <= x) j++;
                    while (f < flatCount && flats[f] < x) f++;
                    int inPlane = 0;
                    while (f + inPlane < flatCount && flats[f + inPlane] == x) inPlane++;
                    double plane = x;
                    if (plane > lo && plane < hi) {
                        int below = i + inPlane, above = n - j + inPlane;
                        double belowArea = 2 * (d1 * d2 + (plane - lo) * (d1 + d2));
                        double aboveArea = 2 * (d1 * d2 + (hi - plane) * (d1 + d2));
                        double bonus = below == 0 || above == 0 ? o.emptyBonus() : 0;
                        double cost = o.traversalCost() + o.intersectionCost() * (1 - bonus)
                                * (belowArea / cellArea * below + aboveArea / cellArea * above);
                        if (cost < bestCost) {
                            bestCost = cost;
                            bestAxis = axis;
                            bestPosition = plane;
                        }
                    }
                    // Next candidate: the smallest value above x.
                    while (i < n && mins[i] <= x) i++;
                }
            }
            double leafCost = o.intersectionCost() * n;
            if (bestAxis < 0) return leaf(node, refs);
            if (bestCost > leafCost) badRefines++;
            if (bestCost > 4 * leafCost && n < 16 || badRefines >= 3) return leaf(node, refs);
            int axis = bestAxis;
            double x = bestPosition;
            int belowCount = 0, aboveCount = 0;
            for (int r : refs) {
                if (goesBelow(boxes, r, axis, x)) belowCount++;
                if (goesAbove(boxes, r, axis, x)) aboveCount++;
            }
            int[] below = new int[belowCount], above = new int[aboveCount];
            belowCount = aboveCount = 0;
            for (int r : refs) {
                if (goesBelow(boxes, r, axis, x)) below[belowCount++] = r;
                if (goesAbove(boxes, r, axis, x)) above[aboveCount++] = r;
            }
            double[] belowCell = cell.clone(), aboveCell = cell.clone();
            belowCell[3 + axis] = x;
            aboveCell[axis] = x;
            node.axis = axis;
            node.position = x;
            if (parallel && n >= PARALLEL_MIN) {
                RecursiveTask<Node> b = task(below, belowCell, depthLeft - 1, badRefines);
                b.fork();
                node.above = build(above, aboveCell, depthLeft - 1, badRefines, true, sweep);
                node.below = b.join();
            } else {
                node.below = build(below, belowCell, depthLeft - 1, badRefines, parallel, sweep);
                node.above = build(above, aboveCell, depthLeft - 1, badRefines, parallel, sweep);
            }
            return node;
        }

        /** Below the plane x: the box reaches below it, or lies in it. */
        private static boolean goesBelow(double[] boxes, int r, int axis, double x) {
            double min = boxes[6 * r + axis], max = boxes[6 * r + 3 + axis];
            return min < x || min == x && max == x;
        }

        private static boolean goesAbove(double[] boxes, int r, int axis, double x) {
            double min = boxes[6 * r + axis], max = boxes[6 * r + 3 + axis];
            return max > x || min == x && max == x;
        }

        private static Node leaf(Node node, int[] refs) {
            node.refs = refs;
            return node;
        }

        /** The axes, longest extent of the cell first (ties: x before y before z). */
        private static int[] axesByExtent(double[] cell) {
            double dx = cell[3] - cell[0], dy = cell[4] - cell[1], dz = cell[5] - cell[2];
            int first = dx >= dy && dx >= dz ? 0 : dy >= dz ? 1 : 2;
            int second = first == 0 ? (dy >= dz ? 1 : 2) : first == 1 ? (dx >= dz ? 0 : 2) : (dx >= dy ? 0 : 1);
            return new int[] {first, second, 3 - first - second};
        }
    }

    @Override
    public String name() { return AcceleratorKind.KDTREE.id(); }

    @Override
    public Bounds bounds() { return refs.bounds; }

    @Override
    public long primitiveCount() { return refs.primitiveCount; }

    public Options options() { return options; }

    public int nodeCount() { return nodes.length / 2; }

    public int depth() { return depth; }

    /** Bytes the tree keeps beyond the shapes: 16 a node, 4 a leaf entry, 8 a reference (shape, primitive). */
    public long memoryBytes() { return 8L * nodes.length + 4L * leafRefs.length + 8L * refs.count(); }

    /** Leaf entries per reference: how often a primitive is stored, on average (1 would be no duplication). */
    public double duplication() { return refs.count() == 0 ? 0 : leafRefs.length / (double) refs.count(); }

    @Override
    public boolean closestHit(Ray ray, double tMin, Hit hit, RayCounters counters) {
        boolean found = refs.closestUnbounded(ray, tMin, hit, counters);
        if (nodes.length == 0) return found;
        return traverse(ray, tMin, hit, found, false, Double.NaN, counters) || found;
    }

    @Override
    public boolean anyHit(Ray ray, double tMin, double tMax, Hit scratch, RayCounters counters) {
        if (refs.anyUnbounded(ray, tMin, tMax, scratch, counters)) return true;
        return nodes.length > 0 && traverse(ray, tMin, scratch, false, true, tMax, counters);
    }

    /**
     * The front-to-back walk (pbrt-v3's): clip the ray to the root box, then at each inner node go to the
     * child on the origin's side of the plane first, and to the other one only if the ray crosses the plane
     * within the current cell's [tmin, tmax]. After a leaf, stop if the closest hit lies before the next cell.
     * Every comparison of a distance is widened by {@link Bounds#FAR_WIDENING} in the direction that visits
     * more, so rounding never skips a cell the ray enters. {@code any}: stop at the first hit below {@code tMax}.
     */
    private boolean traverse(Ray ray, double tMin, Hit hit, boolean found, boolean any, double tMax, RayCounters counters) {
        TraversalScratch scratch = counters.scratch();
        // The ray by axis (origin, direction, 1 / direction), so a node reads its axis' values without branching.
        double[] r = scratch.rayArrays(0);
        Vec3 origin = ray.origin(), dir = ray.direction();
        r[0] = origin.x();
        r[1] = origin.y();
        r[2] = origin.z();
        r[3] = dir.x();
        r[4] = dir.y();
        r[5] = dir.z();
        r[6] = 1 / r[3];
        r[7] = 1 / r[4];
        r[8] = 1 / r[5];
        counters.boxTests++;
        // The root box, by the slab test, giving the distances where the ray enters and leaves it.
        double tEnter = tMin, tExit = (any ? tMax : hit.t) * Bounds.FAR_WIDENING;
        for (int a = 0; a < 3; a++) {
            double near = (rootBox[a] - r[a]) * r[6 + a], far = (rootBox[3 + a] - r[a]) * r[6 + a];
            if (near > far) { double s = near; near = far; far = s; }
            far *= Bounds.FAR_WIDENING;
            if (near > tEnter) tEnter = near;
            if (far < tExit) tExit = far;
        }
        if (!(tEnter <= tExit)) return false;
        int[] stack = scratch.nodeStack(0);
        double[] ranges = scratch.rangeStack(0);
        int[] mailbox = scratch.mailbox(refs.count());
        int stamp = scratch.nextStamp();
        long[] nodes = this.nodes;
        int[] leafRefs = this.leafRefs, shapeOf = refs.shapeOf, primitiveOf = refs.primitiveOf;
        long primitiveTests = 0;
        boolean foundHere = false;
        int sp = 0, node = 0;
        double cellMin = tEnter, cellMax = tExit;
        search:
        while (true) {
            // The closest hit is before this cell: nothing here or further on can be closer.
            if (!any && hit.t * Bounds.FAR_WIDENING < cellMin) break;
            long word = nodes[2 * node];
            int info = (int) nodes[2 * node + 1];
            int axis = info & 3;
            if (axis != LEAF) {
                double plane = Double.longBitsToDouble(word), o = r[axis];
                double tPlane = (plane - o) * r[6 + axis];
                int above = info >>> 2;
                boolean belowFirst = o < plane || o == plane && r[3 + axis] <= 0;
                int first = belowFirst ? node + 1 : above, second = belowFirst ? above : node + 1;
                if (tPlane > cellMax * Bounds.FAR_WIDENING || tPlane <= 0) {
                    node = first;                      // the ray stays on the near side within this cell
                } else if (tPlane * Bounds.FAR_WIDENING < cellMin) {
                    node = second;                     // it has crossed the plane before entering this cell
                } else {
                    stack[sp] = second;
                    ranges[2 * sp] = tPlane;
                    ranges[2 * sp + 1] = cellMax;
                    sp++;
                    node = first;
                    cellMax = tPlane;
                }
                continue;
            }
            int count = info >>> 2;
            for (int e = 0; e < count; e++) {
                int ref = count == 1 ? (int) word : leafRefs[(int) word + e];
                if (mailbox[ref] == stamp) continue;   // tested already by this ray, in another cell
                mailbox[ref] = stamp;
                int k = primitiveOf[ref];
                if (k >= 0) primitiveTests++;
                if (any) {
                    if (refs.any(shapeOf[ref], k, ray, tMin, tMax, hit, counters, 0)) {
                        foundHere = true;
                        break search;
                    }
                } else if (refs.closest(shapeOf[ref], k, shapeOf[ref], ray, tMin, hit, found || foundHere, counters, 0)) {
                    foundHere = true;
                }
            }
            if (sp == 0) break;
            sp--;
            node = stack[sp];
            cellMin = ranges[2 * sp];
            cellMax = ranges[2 * sp + 1];
        }
        counters.primitiveTests += primitiveTests;
        return foundHere;
    }

    // For the tests (same package): per node its info word (axis | count << 2, axis 3 a leaf) and split position.
    int[] infoArray() {
        int[] info = new int[nodes.length / 2];
        for (int i = 0; i < info.length; i++) info[i] = (int) ((nodes[2 * i + 1] & 3) == LEAF ? nodes[2 * i + 1] : nodes[2 * i + 1] & 3);
        return info;
    }

    /** The child above the plane of an inner node. */
    int aboveOf(int node) { return (int) (nodes[2 * node + 1] >>> 2); }

    /** The references of a leaf. */
    int[] leafRefsOf(int node) {
        int count = (int) (nodes[2 * node + 1] >>> 2);
        int word = (int) nodes[2 * node];
        return count == 1 ? new int[] {word} : Arrays.copyOfRange(leafRefs, word, word + count);
    }

    int[] leafRefArray() { return leafRefs.clone(); }

    double[] splitArray() {
        double[] split = new double[nodes.length / 2];
        for (int i = 0; i < split.length; i++) if ((nodes[2 * i + 1] & 3) != LEAF) split[i] = Double.longBitsToDouble(nodes[2 * i]);
        return split;
    }
}
