package viscomp.raytrace.accel;

/**
 * A BVH's nodes, 8 floats (32 bytes, as pbrt-v4's {@code LinearBVHNode}) a node in one flat array, so the
 * traversal's hot loop reads one run of memory and makes no object per node. A node is its box (min x, y, z,
 * max x, y, z, rounded outwards to float) and two ints kept as float bits:
 * <ul>
 *   <li>an inner node: the index of its second child (the first child follows the node) and the split axis;</li>
 *   <li>a leaf: the first of its references (in leaf order) and their count, shifted left by two.</li>
 * </ul>
 * These accessors are the layout's names (pbrt's {@code IsLeaf}, {@code SecondChildOffset}, {@code Axis}):
 * the builder writes through them and the traversal reads through them.
 *
 * <p>Ints kept in a float[] as their bits: Float.intBitsToFloat and floatToRawIntBits give back the same bits for
 * every pattern that is not a NaN, and non-negative ints below 0x7f800000 (indices, count << 2) are not.
 */
final class BvhNodes {
    /** Floats a node. */
    static final int FLOATS = 8;
    /** Bytes a node. */
    static final int BYTES = 4 * FLOATS;
    /** Where a node's two ints are, after its box. */
    private static final int LINK = 6, INFO = 7;

    /**
     * The nodes' floats: node i's box is {@code floats[boxOffset(i)]} to {@code floats[boxOffset(i) + 5]}, as
     * {@link Bvh#slabEntry} reads it.
     */
    final float[] floats;

    BvhNodes(int count) { floats = new float[FLOATS * count]; }

    int count() { return floats.length / FLOATS; }

    static int boxOffset(int node) { return node * FLOATS; }

    boolean isLeaf(int node) { return referenceCount(node) > 0; }

    /** An inner node's second child; its first child is {@code node + 1}. */
    int secondChild(int node) { return link(node); }

    /** The axis (0 x, 1 y, 2 z) an inner node's children are split along: the first child holds the lower centres. */
    int splitAxis(int node) {
        return info(node);
    }

    /** A leaf's first reference, in leaf order. */
    int firstReference(int node) { return link(node); }

    /** A leaf's references; 0 for an inner node. */
    int referenceCount(int node) { return info(node) >>> 2; }

    /** Sets the node's box to {@code box[o .. o + 5]}, rounded outwards. */
    void setBox(int node, double[] box, int o) {
        int f = boxOffset(node);
        for (int a = 0; a < 3; a++) {
            floats[f + a] = floatBelow(box[o + a]);
            floats[f + 3 + a] = floatAbove(box[o + 3 + a]);
        }
    }

    void setInner(int node, int secondChild, int axis) {
        floats[boxOffset(node) + LINK] = Float.intBitsToFloat(secondChild);
        floats[boxOffset(node) + INFO] = Float.intBitsToFloat(axis);
    }

    void setLeaf(int node, int firstReference, int count) {
        floats[boxOffset(node) + LINK] = Float.intBitsToFloat(firstReference);
        floats[boxOffset(node) + INFO] = Float.intBitsToFloat(count << 2);
    }

    /** Copies node {@code from} of {@code source} (box and ints) to node {@code to} of these nodes. */
    void copy(BvhNodes source, int from, int to) {
        System.arraycopy(source.floats, boxOffset(from), floats, boxOffset(to), FLOATS);
    }

    private int link(int node) { return Float.floatToRawIntBits(floats[boxOffset(node) + LINK]); }

    private int info(int node) { return Float.floatToRawIntBits(floats[boxOffset(node) + INFO]); }

    /** The largest float not above x (a box corner rounded outwards, so the float box still contains the double one). */
    static float floatBelow(double x) {
        float f = (float) x;
        return f > x ? Math.nextDown(f) : f;
    }

    static float floatAbove(double x) {
        float f = (float) x;
        return f < x ? Math.nextUp(f) : f;
    }
}
