package viscomp.raytrace.accel;

/**
 * The memory a traversal needs besides the ray: its stacks and the kd-tree's mailbox. One per rendering
 * thread (it lives in that thread's {@link RayCounters}), allocated on first use and then reused by every
 * ray, so tracing a ray allocates nothing. A traversal that calls another one (an instance's own BVH) uses
 * the next nesting level's stacks, so the outer one's stay intact.
 */
final class TraversalScratch {
    /** Entries of one level's stack: deeper than any tree the builders make (they stop SAH splitting at depth 40, then halve). */
    static final int STACK_SIZE = 128;

    private int[][] nodeStacks = new int[2][];
    private double[][] rangeStacks = new double[2][];

    /** Mailbox of the kd-tree: the stamp of the last ray that tested each reference ("avoid computing intersections twice"). */
    private int[] mailbox = new int[0];
    private int stamp;

    /** The node stack for traversals at nesting {@code level} (0 for the scene's own tree). */
    int[] nodeStack(int level) {
        if (level >= nodeStacks.length) nodeStacks = java.util.Arrays.copyOf(nodeStacks, level + 2);
        int[] s = nodeStacks[level];
        if (s == null) s = nodeStacks[level] = new int[STACK_SIZE];
        return s;
    }

    /** Two doubles per entry of {@link #nodeStack}: the kd-tree's (tmin, tmax) of each postponed cell. */
    double[] rangeStack(int level) {
        if (level >= rangeStacks.length) rangeStacks = java.util.Arrays.copyOf(rangeStacks, level + 2);
        double[] s = rangeStacks[level];
        if (s == null) s = rangeStacks[level] = new double[2 * STACK_SIZE];
        return s;
    }

    private double[][] rayArrays = new double[2][];

    /** Nine doubles for a traversal at nesting {@code level}: the ray's origin, direction and 1 / direction by axis. */
    double[] rayArrays(int level) {
        if (level >= rayArrays.length) rayArrays = java.util.Arrays.copyOf(rayArrays, level + 2);
        double[] r = rayArrays[level];
        return r != null ? r : (rayArrays[level] = new double[9]);
    }

    /** A mailbox with room for {@code references} entries; every entry holds a stamp older than {@link #nextStamp}'s. */
    int[] mailbox(int references) {
        if (mailbox.length < references) mailbox = new int[Math.max(references, 2 * mailbox.length)];
        return mailbox;
    }

    /**
     * A stamp no entry of the mailbox holds yet: a new one for every ray, so one array serves every kd-tree this
     * thread traverses. When the int runs out (after 2^31 rays) the mailbox is cleared and stamps start again.
     */
    int nextStamp() {
        if (stamp == Integer.MAX_VALUE) {
            java.util.Arrays.fill(mailbox, 0);
            stamp = 0;
        }
        return ++stamp;
    }
}
