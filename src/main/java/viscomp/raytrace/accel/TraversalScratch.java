package viscomp.raytrace.accel;

import java.util.Arrays;

/**
 * The memory a traversal needs besides the ray: its node stack, the kd-tree's cell ranges and mailbox. One per
 * rendering thread, made once and then reused by every ray, so tracing a ray allocates nothing. A traversal that
 * calls another one (an instance's own BVH) uses {@link #inner}'s memory, so its own stack stays intact.
 */
public final class TraversalScratch {
    /** Entries of a stack: deeper than any tree the builders make (they stop SAH splitting at depth 40, then halve). */
    static final int STACK_SIZE = 128;

    private static final ThreadLocal<TraversalScratch> PER_THREAD = ThreadLocal.withInitial(TraversalScratch::new);

    /** The node stack. */
    final int[] nodeStack = new int[STACK_SIZE];
    /** The BVH's entry distance of each postponed node on {@link #nodeStack}. */
    final double[] entryStack = new double[STACK_SIZE];
    /** Two doubles per entry of {@link #nodeStack}: the kd-tree's (tmin, tmax) of each postponed cell. */
    final double[] rangeStack = new double[2 * STACK_SIZE];
    /** Nine doubles: the ray's origin, direction and 1 / direction by axis (the kd-tree's). */
    final double[] rayArrays = new double[9];

    /** Mailbox of the kd-tree: the stamp of the last ray that tested each reference ("avoid computing intersections twice"). */
    private int[] mailbox = new int[0];
    private int stamp;
    private TraversalScratch inner;

    /** The calling thread's own: for a caller that keeps none (a test, a one-off query). */
    static TraversalScratch ofCurrentThread() {
        return PER_THREAD.get();
    }

    /** The memory of a traversal nested in this one, made on first use. */
    TraversalScratch inner() {
        TraversalScratch s = inner;
        return s != null ? s : (inner = new TraversalScratch());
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
            Arrays.fill(mailbox, 0);
            stamp = 0;
        }
        return ++stamp;
    }
}
