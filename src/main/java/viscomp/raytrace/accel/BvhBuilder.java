package viscomp.raytrace.accel;

import java.util.Arrays;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.RecursiveAction;

/**
 * Builds a bounding-volume hierarchy top-down ("construct hierarchical bounding volumes"): each node's
 * primitives are split in two along the axis where their centres spread most, at the bucket boundary that
 * the surface area heuristic (SAH) finds cheapest; a node becomes a leaf when no split is cheaper than
 * testing its primitives (and it has at most {@code maxLeafSize} of them). The method is pbrt-v4's binned
 * SAH build (Wald 2007): centres are sorted into a few buckets instead of trying every split.
 *
 * <p>No object per node, even while building: a subtree over the references [start, end) has at most
 * 2 (end - start) - 1 nodes, so it is given exactly that many slots of a scratch array (the node itself, then
 * its first child's subtree, then its second's) and fills them without knowing how the rest of the tree
 * turns out; {@link #compact} then closes the gaps, keeping the depth-first order. A child's box is the union
 * of its buckets' boxes, already known from the sweep, so it is not recomputed from its primitives.
 *
 * <p>Deterministic in parallel: each node partitions only its own range of the reference order, in a fixed
 * way, and writes only its own slots; the two halves of a large node are separate fork-join tasks. So the
 * tree is the same whatever the number of threads and their timing.
 */
final class BvhBuilder {
    /** Below this depth the SAH chooses splits; from it on, nodes are halved by count (bounds the depth, so a fixed stack suffices). */
    static final int SAH_DEPTH_LIMIT = 40;
    /** Nodes with at least this many primitives build their two halves as parallel tasks. */
    private static final int PARALLEL_MIN = 4096;

    private final double[] boxes;
    private final double[] centroids;
    /** The reference order: partitioned in place, so each leaf's references end up next to each other. */
    final int[] order;
    private final int buckets;
    private final int maxLeafSize;
    private final double traversalCost;
    /** 8 floats a slot (a node's box, then its link and info as int bits, as in {@link Bvh}); unused slots have info -1. */
    private final float[] slots;

    BvhBuilder(double[] boxes, double[] centroids, int count, int buckets, int maxLeafSize, double traversalCost) {
        this.boxes = boxes;
        this.centroids = centroids;
        this.order = new int[count];
        for (int i = 0; i < count; i++) order[i] = i;
        this.buckets = buckets;
        this.maxLeafSize = maxLeafSize;
        this.traversalCost = traversalCost;
        this.slots = new float[8 * Math.max(1, 2 * count - 1)];
    }

    /** The tree over every reference (at least one), on {@code threads} threads (1: in the calling thread), as {@link Bvh}'s node array. */
    float[] build(int threads) {
        double[] box = new double[6], centres = new double[6];
        bounds(0, order.length, box, centres);
        if (threads <= 1 || order.length < PARALLEL_MIN) {
            build(0, order.length, 0, 0, box, 0, centres, 0, new Bins(buckets), false);
        } else {
            ForkJoinPool pool = new ForkJoinPool(threads);
            try {
                pool.invoke(new Task(0, order.length, 0, 0, box, centres));
            } finally {
                pool.shutdown();
            }
        }
        return compact();
    }

    private final class Task extends RecursiveAction {
        private static final long serialVersionUID = 1L;
        private final int start, end, depth, slot;
        private final double[] box, centres;

        Task(int start, int end, int depth, int slot, double[] box, double[] centres) {
            this.start = start;
            this.end = end;
            this.depth = depth;
            this.slot = slot;
            this.box = box;
            this.centres = centres;
        }

        @Override
        protected void compute() { build(start, end, depth, slot, box, 0, centres, 0, new Bins(buckets), true); }
    }

    /**
     * A task's working memory, reused by every node it builds: the buckets' counts, boxes and centre boxes,
     * the sweep's arrays, and per depth the two children's boxes (kept while the first child's subtree is built).
     */
    private static final class Bins {
        final int[] counts;
        final double[] boxes;
        final double[] centres;
        final double[] belowArea;
        final int[] belowCount;
        final double[] costs;
        final double[] sweep = new double[6];
        private final double[][] children = new double[TraversalScratch.STACK_SIZE][];

        Bins(int buckets) {
            counts = new int[buckets];
            boxes = new double[6 * buckets];
            centres = new double[6 * buckets];
            belowArea = new double[buckets - 1];
            belowCount = new int[buckets - 1];
            costs = new double[buckets - 1];
        }

        /** At depth d: the box and centres' box of the child below (0 .. 11) and above (12 .. 23). */
        double[] children(int depth) {
            double[] c = children[depth];
            return c != null ? c : (children[depth] = new double[24]);
        }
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

    static double surfaceArea(double[] box, int o) {
        double dx = box[o + 3] - box[o], dy = box[o + 4] - box[o + 1], dz = box[o + 5] - box[o + 2];
        return 2 * (dx * dy + dy * dz + dz * dx);
    }

    /**
     * Builds the subtree over references [start, end), whose box and centres' box are given, into the slots from
     * {@code slot} on: the node, its first child at slot + 1, its second at slot + 2 (mid - start).
     */
    private void build(int start, int end, int depth, int slot, double[] box, int bo, double[] centres, int co, Bins bins, boolean parallel) {
        int n = end - start;
        writeBox(slot, box, bo);
        if (n == 1) {
            leaf(slot, start, n);
            return;
        }
        int axis = longestAxis(centres, co);
        double lo = centres[co + axis], hi = centres[co + 3 + axis];
        double nodeArea = surfaceArea(box, bo);
        // All centres in one point: no split separates them.
        if (!(hi > lo)) {
            leaf(slot, start, n);
            return;
        }
        double[] children = bins.children(depth);   // below box, below centres, above box, above centres
        int mid;
        if (depth >= SAH_DEPTH_LIMIT || !(nodeArea > 0) || !Double.isFinite(nodeArea)) {
            mid = halveByCount(start, end, axis);
            boundsInto(start, mid, children, 0);
            boundsInto(mid, end, children, 12);
        } else {
            // Sort the centres into buckets along the axis; bucket b holds centres in [lo + b w, lo + (b + 1) w).
            int[] counts = bins.counts;
            double[] bucketBoxes = bins.boxes, bucketCentres = bins.centres;
            Arrays.fill(counts, 0);
            for (int b = 0; b < buckets; b++) {
                emptyBox(bucketBoxes, 6 * b);
                emptyBox(bucketCentres, 6 * b);
            }
            double scale = buckets / (hi - lo);
            for (int i = start; i < end; i++) {
                int r = order[i];
                int b = bucket(centroids[3 * r + axis], lo, scale);
                counts[b]++;
                grow(bucketBoxes, 6 * b, boxes, 6 * r);
                growPoint(bucketCentres, 6 * b, centroids, 3 * r);
            }
            // The cost of splitting after each bucket: one sweep from below, one from above.
            int splits = buckets - 1;
            double[] belowArea = bins.belowArea, costs = bins.costs, sweep = bins.sweep;
            int[] belowCount = bins.belowCount;
            emptyBox(sweep, 0);
            int count = 0;
            for (int b = 0; b < splits; b++) {
                grow(sweep, 0, bucketBoxes, 6 * b);
                count += counts[b];
                belowArea[b] = count == 0 ? 0 : surfaceArea(sweep, 0);
                belowCount[b] = count;
            }
            emptyBox(sweep, 0);
            count = 0;
            for (int b = splits - 1; b >= 0; b--) {
                grow(sweep, 0, bucketBoxes, 6 * (b + 1));
                count += counts[b + 1];
                costs[b] = splitCost(belowArea[b], belowCount[b], count == 0 ? 0 : surfaceArea(sweep, 0), count, nodeArea, traversalCost);
            }
            int best = -1;
            double bestCost = Double.POSITIVE_INFINITY;
            for (int b = 0; b < splits; b++) {
                // Both sides non-empty (the lowest centre is in bucket 0, the highest in the last); the first cheapest wins.
                if (belowCount[b] > 0 && belowCount[b] < n && costs[b] < bestCost) {
                    bestCost = costs[b];
                    best = b;
                }
            }
            double leafCost = n;
            if (best < 0 || n <= maxLeafSize && !(bestCost < leafCost)) {
                leaf(slot, start, n);
                return;
            }
            mid = partition(start, end, axis, lo, scale, best);
            // The children's boxes are their buckets' boxes together.
            for (int k = 0; k < 24; k += 6) emptyBox(children, k);
            for (int b = 0; b < buckets; b++) {
                int side = b <= best ? 0 : 12;
                if (counts[b] == 0) continue;
                grow(children, side, bucketBoxes, 6 * b);
                grow(children, side + 6, bucketCentres, 6 * b);
            }
        }
        int secondSlot = slot + 2 * (mid - start);
        slots[8 * slot + 6] = Float.intBitsToFloat(secondSlot);
        slots[8 * slot + 7] = Float.intBitsToFloat(axis);
        if (parallel && n >= PARALLEL_MIN) {
            Task below = new Task(start, mid, depth + 1, slot + 1, Arrays.copyOfRange(children, 0, 6), Arrays.copyOfRange(children, 6, 12));
            below.fork();
            build(mid, end, depth + 1, secondSlot, children, 12, children, 18, bins, true);
            below.join();
        } else {
            // The first child's subtree writes only deeper levels of bins' children boxes, so this level's survive it.
            build(start, mid, depth + 1, slot + 1, children, 0, children, 6, bins, parallel);
            build(mid, end, depth + 1, secondSlot, children, 12, children, 18, bins, parallel);
        }
    }

    private void writeBox(int slot, double[] box, int bo) {
        int o = 8 * slot;
        for (int a = 0; a < 3; a++) {
            slots[o + a] = Bvh.floatBelow(box[bo + a]);
            slots[o + 3 + a] = Bvh.floatAbove(box[bo + 3 + a]);
        }
    }

    private void leaf(int slot, int first, int count) {
        slots[8 * slot + 6] = Float.intBitsToFloat(first);
        slots[8 * slot + 7] = Float.intBitsToFloat(count << 2);
    }

    /** Closes the gaps between the subtrees: the nodes in depth-first order, each second child's index renumbered. */
    private float[] compact() {
        int[] size = new int[2];
        count(0, 1, size);
        depth = size[1];
        float[] nodes = new float[8 * size[0]];
        int next = copy(0, 0, nodes);
        assert next == size[0];
        return nodes;
    }

    /** Levels of the last tree built (1 for a single leaf). */
    int depth;

    private void count(int slot, int level, int[] size) {
        size[0]++;
        size[1] = Math.max(size[1], level);
        if ((Float.floatToRawIntBits(slots[8 * slot + 7]) >>> 2) == 0) {
            count(slot + 1, level + 1, size);
            count(Float.floatToRawIntBits(slots[8 * slot + 6]), level + 1, size);
        }
    }

    /** Copies the subtree at {@code slot} to index {@code index} on; returns the next free index. */
    private int copy(int slot, int index, float[] nodes) {
        System.arraycopy(slots, 8 * slot, nodes, 8 * index, 8);
        if ((Float.floatToRawIntBits(slots[8 * slot + 7]) >>> 2) > 0) return index + 1;
        int second = copy(slot + 1, index + 1, nodes);
        nodes[8 * index + 6] = Float.intBitsToFloat(second);
        return copy(Float.floatToRawIntBits(slots[8 * slot + 6]), second, nodes);
    }

    private int bucket(double centre, double lo, double scale) {
        int b = (int) ((centre - lo) * scale);
        return b >= buckets ? buckets - 1 : Math.max(b, 0);
    }

    /** The box around the references' boxes, and the box around their centres. */
    private void bounds(int start, int end, double[] box, double[] centreBox) {
        emptyBox(box, 0);
        emptyBox(centreBox, 0);
        for (int i = start; i < end; i++) {
            int r = order[i];
            grow(box, 0, boxes, 6 * r);
            growPoint(centreBox, 0, centroids, 3 * r);
        }
    }

    /** {@link #bounds} into out[o .. o + 5] and out[o + 6 .. o + 11]. */
    private void boundsInto(int start, int end, double[] out, int o) {
        double[] box = new double[6], centres = new double[6];
        bounds(start, end, box, centres);
        System.arraycopy(box, 0, out, o, 6);
        System.arraycopy(centres, 0, out, o + 6, 6);
    }

    private static int longestAxis(double[] box, int o) {
        double dx = box[o + 3] - box[o], dy = box[o + 4] - box[o + 1], dz = box[o + 5] - box[o + 2];
        return dx >= dy && dx >= dz ? 0 : dy >= dz ? 1 : 2;
    }

    private static void emptyBox(double[] box, int o) {
        box[o] = box[o + 1] = box[o + 2] = Double.POSITIVE_INFINITY;
        box[o + 3] = box[o + 4] = box[o + 5] = Double.NEGATIVE_INFINITY;
    }

    // Math.min and max rather than ifs: the comparisons of binning are unpredictable, and no box holds a NaN.
    private static void grow(double[] box, int o, double[] other, int p) {
        for (int a = 0; a < 3; a++) {
            box[o + a] = Math.min(box[o + a], other[p + a]);
            box[o + 3 + a] = Math.max(box[o + 3 + a], other[p + 3 + a]);
        }
    }

    private static void growPoint(double[] box, int o, double[] points, int p) {
        for (int a = 0; a < 3; a++) {
            double c = points[p + a];
            box[o + a] = Math.min(box[o + a], c);
            box[o + 3 + a] = Math.max(box[o + 3 + a], c);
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
