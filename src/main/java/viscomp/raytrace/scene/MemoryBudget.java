package viscomp.raytrace.scene;

import java.util.Locale;

import viscomp.BadInputException;

/**
 * Memory known before it is spent: every large allocation of the ray tracer (a film, an acceleration structure, a
 * mesh read from a file, a decoded texture) is estimated first and checked here against what the JVM's heap can
 * still hold. Work that would not fit is refused as bad input, in one line that says how much it needs, how much
 * there is, and the {@code -Xmx} that would do, instead of a 15-line {@link OutOfMemoryError} halfway through.
 *
 * <p>The rule: the estimate, plus a tenth for what it leaves out (the collector's own room, a large array that finds no
 * contiguous space), plus {@link #HEADROOM}, must be at most the heap's limit less what is in use now. "In use" is
 * measured after a collection, so garbage does not count against the work.
 */
public final class MemoryBudget {
    private MemoryBudget() {}

    /** Kept free beyond every estimate: the rest of the program (a PNG encoder, picocli, the JIT's objects). */
    public static final long HEADROOM = 64L << 20;
    /** Each estimate is taken this much larger. */
    public static final double MARGIN = 1.10;

    private static final long GIB = 1L << 30, MIB = 1L << 20;

    /** The heap's limit ({@code -Xmx}, or the JVM's default: a quarter of the machine's memory). */
    public static long maxHeap() {
        return Runtime.getRuntime().maxMemory();
    }

    /** The heap in use now (live objects and garbage not yet collected). */
    public static long usedHeap() {
        Runtime r = Runtime.getRuntime();
        return r.totalMemory() - r.freeMemory();
    }

    /** What an estimate of {@code bytes} takes from the budget: the estimate with its margin and the headroom. */
    public static long withMargin(long bytes) {
        return (long) Math.min(Long.MAX_VALUE / 2, Math.ceil(Math.max(0, bytes) * MARGIN)) + HEADROOM;
    }

    /** Whether {@code bytes} fit beside {@code used} in a heap of {@code max}. */
    public static boolean fits(long bytes, long used, long max) {
        return withMargin(bytes) <= max - used;
    }

    /**
     * Refuses {@code what} (e.g. "a 16384x16384 render") if the {@code bytes} it needs do not fit in the heap now (checked
     * again after a garbage collection before refusing).
     *
     * @param source the file the work comes from (named in the message)
     * @param parts what the bytes are made of, for the message ("film 3.0 GiB, image 1.0 GiB"), or null
     * @param smaller how else the work could fit ("render a smaller image"), or null
     * @throws BadInputException naming the file, the need, the room and the {@code -Xmx} that would do
     */
    public static void require(String source, String what, long bytes, String parts, String smaller) {
        String refusal = check(what, bytes, parts, smaller);
        if (refusal != null) throw new BadInputException(source, 0, refusal);
    }

    /** As {@link #require}, for a caller that names the place itself: null when the bytes fit, else the refusal. */
    public static String check(String what, long bytes, String parts, String smaller) {
        if (fits(bytes, usedHeap(), maxHeap())) return null;
        System.gc(); // what looked used may be garbage; count only what is live
        long used = usedHeap(), max = maxHeap();
        return fits(bytes, used, max) ? null : refusal(what, bytes, parts, smaller, used, max);
    }

    /** The one-line refusal (a function of its arguments, for the tests). */
    public static String refusal(String what, long bytes, String parts, String smaller, long used, long max) {
        long gib = suggestedGiB(bytes, used);
        return String.format(Locale.ROOT, "%s needs about %s (%s%d%% and %s to spare), but the Java heap has %s free of its limit %s; "
                + "give it more with -Xmx: java -Xmx%dg -jar target/viscomp-labs.jar ... (for mvn exec:java, MAVEN_OPTS=-Xmx%dg)%s", what,
                size(withMargin(bytes)), parts == null ? "" : parts + "; ", Math.round((MARGIN - 1) * 100), size(HEADROOM),
                size(Math.max(0, max - used)), size(max), gib, gib, smaller == null ? "" : ", or " + smaller);
    }

    /** The whole gibibytes of a heap that holds what is in use now and the work with its margin. */
    static long suggestedGiB(long bytes, long used) {
        return Math.max(1, (used + withMargin(bytes) + GIB - 1) / GIB);
    }

    /** A size for people: "4.3 GiB", "112 MiB", "900 KiB". */
    public static String size(long bytes) {
        if (bytes >= GIB) return String.format(Locale.ROOT, "%.1f GiB", bytes / (double) GIB);
        if (bytes >= MIB) return String.format(Locale.ROOT, "%d MiB", Math.round(bytes / (double) MIB));
        return String.format(Locale.ROOT, "%d KiB", Math.max(1, Math.round(bytes / 1024.0)));
    }
}
