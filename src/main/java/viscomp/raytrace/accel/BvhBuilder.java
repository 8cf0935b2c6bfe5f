package viscomp.raytrace.accel;

import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.RecursiveTask;

/**
 * Builds a bounding-volume hierarchy top-down ("construct hierarchical bounding volumes"): each node's
 * primitives are split in two along the axis where their centres spread most, at the bucket boundary that
 * the surface area heuristic (SAH) finds cheapest; a node becomes a leaf when no split is cheaper than
 * testing its primitives (and it has at most {@code maxLeafSize} of them). The method is pbrt-v4's binned
 * SAH build (Wald 2007): centres are sorted into a few buckets instead of trying every split.
 *
 * <p>Deterministic in parallel: each node partitions only its own range of the reference order, in a fixed
 * way, and the two halves of a large node are built as separate fork-join tasks whose results are joined
 * in a fixed place; so the tree is the same whatever the number of threads and their timing.
 */
final class BvhBuilder {
    /** Below this depth the SAH chooses splits; from it on, nodes are halved by count (bounds the depth, so a fixed stack suffices). */
    static final int SAH_DEPTH_LIMIT = 40;
    /** Nodes with at least this many primitives build their two halves as parallel tasks. */
    private static final int PARALLEL_MIN = 4096;

    /** A node while building (objects here; {@link Bvh} flattens them into arrays). */
    static final class Node {
        final double[] box = new double[6];
        Node below, above;
        int axis;
        /** A leaf's range of the reference order. */
        int first, count;

        boolean isLeaf() { return below == null; }
    }

    private final double[] boxes;
    private final double[] centroids;
    /** The reference order: partitioned in place, so each leaf's references end up next to each other. */
    final int[] order;
    private final int buckets;
    private final int maxLeafSize;
    private final double traversalCost;

    BvhBuilder(double[] boxes, double[] centroids, int count, int buckets, int maxLeafSize, double traversalCost) {
        this.boxes = boxes;
        this.centroids = centroids;
        this.order = new int[count];
        for (int i = 0; i < count; i++) order[i] = i;
        this.buckets = buckets;
        this.maxLeafSize = maxLeafSize;
        this.traversalCost = traversalCost;
    }

    /** The tree over every reference, on {@code threads} threads (1: in the calling thread). */
    Node build(int threads) {
        if (threads <= 1 || order.length < PARALLEL_MIN) return build(0, order.length, 0, false);
        ForkJoinPool pool = new ForkJoinPool(threads);
        try {
            return pool.invoke(new Task(0, order.length, 0));
        } finally {
            pool.shutdown();
        }
    }

    private final class Task extends RecursiveTask<Node> {
        private static final long serialVersionUID = 1L;
        private final int start, end, depth;

        Task(int start, int end, int depth) {
            this.start = start;
            this.end = end;
            this.depth = depth;
        }

        @Override
        protected Node compute() { return build(start, end, depth, true); }
    }

    /**
     * The SAH's estimate of what a ray that meets a node costs if the node is split: one traversal step, plus
     * the primitives of each child times the probability that the ray also meets that child, which for a
     * random ray is the ratio of the child's surface area to the node's. (The cost of one primitive test is
     * the unit, so a leaf of n primitives costs n.)
     *
     * @param belowArea surface area of the box around the primitives below the split
     * @param belowCount how many primitives are below
     * @param aboveArea surface area of the box around those above
     * @param aboveCount how many are above
     * @param nodeArea surface area of the node's box (positive)
     * @param traversalCost what one traversal step costs, in primitive tests
     */
    static double splitCost(double belowArea, int belowCount, double aboveArea, int aboveCount, double nodeArea, double traversalCost) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Ray tracer (raytrace-bvh) step 2: the SAH cost of a split: traversal plus each child's primitives weighted by its share of the surface area");
        return traversalCost + (belowCount * belowArea + aboveCount * aboveArea) / nodeArea;
        // END SOLUTION
    }

    static double surfaceArea(double[] box) {
        double dx = box[3] - box[0], dy = box[4] - box[1], dz = box[5] - box[2];
        return 2 * (dx * dy + dy * dz + dz * dx);
    }

    private Node build(int start, int end, int depth, boolean parallel) {
        Node node = new Node();
        int n = end - start;
        double[] centreBox = new double[6];
        bounds(start, end, node.box, centreBox);
        if (n == 1) return leaf(node, start, n);
        int axis = longestAxis(centreBox);
        double lo = centreBox[axis], hi = centreBox[3 + axis];
        // All centres in one point: no split separates them.
        if (!(hi > lo)) return leaf(node, start, n);
        double nodeArea = surfaceArea(node.box);
        int mid;
        if (depth >= SAH_DEPTH_LIMIT || !(nodeArea > 0) || !Double.isFinite(nodeArea)) {
            mid = halveByCount(start, end, axis);
        } else {
            // Sort the centres into buckets along the axis; bucket b holds centres in [lo + b w, lo + (b + 1) w).
            int[] counts = new int[buckets];
            double[] bucketBoxes = new double[6 * buckets];
            for (int b = 0; b < buckets; b++) emptyBox(bucketBoxes, 6 * b);
            double scale = buckets / (hi - lo);
            for (int i = start; i < end; i++) {
                int r = order[i];
                int b = bucket(centroids[3 * r + axis], lo, scale);
                counts[b]++;
                grow(bucketBoxes, 6 * b, boxes, 6 * r);
            }
            // The cost of splitting after each bucket: one sweep from below, one from above.
            int splits = buckets - 1;
            double[] belowArea = new double[splits];
            int[] belowCount = new int[splits];
            double[] sweep = new double[6];
            emptyBox(sweep, 0);
            int count = 0;
            for (int b = 0; b < splits; b++) {
                grow(sweep, 0, bucketBoxes, 6 * b);
                count += counts[b];
                belowArea[b] = count == 0 ? 0 : surfaceArea(sweep);
                belowCount[b] = count;
            }
            emptyBox(sweep, 0);
            count = 0;
            int best = -1;
            double bestCost = Double.POSITIVE_INFINITY;
            double[] costs = new double[splits];
            for (int b = splits - 1; b >= 0; b--) {
                grow(sweep, 0, bucketBoxes, 6 * (b + 1));
                count += counts[b + 1];
                costs[b] = splitCost(belowArea[b], belowCount[b], count == 0 ? 0 : surfaceArea(sweep), count, nodeArea, traversalCost);
            }
            for (int b = 0; b < splits; b++) {
                // Both sides non-empty (the lowest centre is in bucket 0, the highest in the last); the first cheapest wins.
                if (belowCount[b] > 0 && belowCount[b] < n && costs[b] < bestCost) {
                    bestCost = costs[b];
                    best = b;
                }
            }
            double leafCost = n;
            if (best < 0 || n <= maxLeafSize && !(bestCost < leafCost)) return leaf(node, start, n);
            mid = partition(start, end, axis, lo, scale, best);
        }
        node.axis = axis;
        if (parallel && n >= PARALLEL_MIN) {
            Task below = new Task(start, mid, depth + 1);
            below.fork();
            node.above = build(mid, end, depth + 1, true);
            node.below = below.join();
        } else {
            node.below = build(start, mid, depth + 1, parallel);
            node.above = build(mid, end, depth + 1, parallel);
        }
        return node;
    }

    private int bucket(double centre, double lo, double scale) {
        int b = (int) ((centre - lo) * scale);
        return b >= buckets ? buckets - 1 : Math.max(b, 0);
    }

    private static Node leaf(Node node, int first, int count) {
        node.first = first;
        node.count = count;
        return node;
    }

    /** The box around the references' boxes, and the box around their centres. */
    private void bounds(int start, int end, double[] box, double[] centreBox) {
        emptyBox(box, 0);
        emptyBox(centreBox, 0);
        for (int i = start; i < end; i++) {
            int r = order[i];
            grow(box, 0, boxes, 6 * r);
            for (int a = 0; a < 3; a++) {
                double c = centroids[3 * r + a];
                if (c < centreBox[a]) centreBox[a] = c;
                if (c > centreBox[3 + a]) centreBox[3 + a] = c;
            }
        }
    }

    private static int longestAxis(double[] box) {
        double dx = box[3] - box[0], dy = box[4] - box[1], dz = box[5] - box[2];
        return dx >= dy && dx >= dz ? 0 : dy >= dz ? 1 : 2;
    }

    private static void emptyBox(double[] box, int o) {
        box[o] = box[o + 1] = box[o + 2] = Double.POSITIVE_INFINITY;
        box[o + 3] = box[o + 4] = box[o + 5] = Double.NEGATIVE_INFINITY;
    }

    private static void grow(double[] box, int o, double[] other, int p) {
        for (int a = 0; a < 3; a++) {
            if (other[p + a] < box[o + a]) box[o + a] = other[p + a];
            if (other[p + 3 + a] > box[o + 3 + a]) box[o + 3 + a] = other[p + 3 + a];
        }
    }

    /** Moves the references whose centre is in a bucket up to {@code split} before the others; returns where the others start. */
    private int partition(int start, int end, int axis, double lo, double scale, int split) {
        int i = start, j = end - 1;
        while (i <= j) {
            if (bucket(centroids[3 * order[i] + axis], lo, scale) <= split) {
                i++;
            } else {
                int t = order[i];
                order[i] = order[j];
                order[j--] = t;
            }
        }
        return i;
    }

    /** Splits the range into halves by count, the lower centres first (quickselect on the axis; deterministic pivots). */
    private int halveByCount(int start, int end, int axis) {
        int mid = (start + end) >>> 1;
        int lo = start, hi = end - 1;
        while (lo < hi) {
            double pivot = centroids[3 * order[(lo + hi) >>> 1] + axis];
            int i = lo, j = hi;
            while (i <= j) {
                while (centroids[3 * order[i] + axis] < pivot) i++;
                while (centroids[3 * order[j] + axis] > pivot) j--;
                if (i <= j) {
                    int t = order[i];
                    order[i++] = order[j];
                    order[j--] = t;
                }
            }
            if (mid <= j) hi = j;
            else if (mid >= i) lo = i;
            else break;
        }
        return mid;
    }
}
