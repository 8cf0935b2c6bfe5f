package viscomp.bench;

/**
 * One run-time-against-error benchmark: {@code bench NAME --out DIR} runs it and {@link BenchWriter}
 * writes what it returns as DIR/NAME.csv, DIR/NAME.md and DIR/NAME.png.
 *
 * <p>To add one: implement this (time each configuration with {@link BenchContext#time}, measure its error,
 * add a row per configuration to a {@link BenchResult}), then add one line to {@link Benchmarks}.
 */
public interface Benchmark {
    /** The command-line name, lowercase kebab-case ({@code mip-filters}); also the files' name. */
    String name();

    /** One sentence: what is measured against what. */
    String description();

    /** Runs every configuration; may read {@link BenchContext#parameter} for what it lets a user change. */
    BenchResult run(BenchContext context);
}
