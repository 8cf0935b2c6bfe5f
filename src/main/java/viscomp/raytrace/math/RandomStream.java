package viscomp.raytrace.math;

/**
 * A small, fast random number stream (SplitMix64). The renderer seeds one per pixel from the pixel's index and
 * the scene's seed, so the random numbers a pixel uses never depend on which thread renders it or in what
 * order: the same image for 1 thread and for N.
 */
public final class RandomStream {
    private long state;

    public RandomStream(long seed) { this.state = seed; }

    /** Restarts the stream for another pixel (no allocation). */
    public void reseed(long seed) { this.state = seed; }

    /** A seed for pixel {@code index} of a render with seed {@code sceneSeed}: the two mixed so neighbours are unrelated. */
    public static long pixelSeed(long sceneSeed, long index) {
        return mix(mix(sceneSeed) ^ (index * 0x9E3779B97F4A7C15L));
    }

    public long nextLong() {
        state += 0x9E3779B97F4A7C15L;
        return mix(state);
    }

    /** Uniform in [0, 1). */
    public double nextDouble() { return (nextLong() >>> 11) * 0x1.0p-53; }

    private static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }
}
