package viscomp.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;

/**
 * {@code bench reader-fuzz}: {@link ReaderFuzz} over every reader, {@code inputs} mutated files each (default 12,500, so
 * 100,000 in all; quick 200). A row per reader: how many inputs were accepted, refused as bad input with the file and a
 * position, and how many were findings (another exception, no position, more than a second of CPU, a hang); the
 * "millis" are the median CPU time per input. Run from the project folder (the YAML seeds are scenes/*.yaml).
 */
public final class ReaderFuzzBenchmark implements Benchmark {
    @Override
    public String name() {
        return "reader-fuzz";
    }

    @Override
    public String description() {
        return "every reader fed mutated files: outcomes (accepted, refused with file and position, findings) and time per input";
    }

    @Override
    public BenchResult run(BenchContext context) {
        int perReader = context.intParameter("inputs", context.quick() ? 200 : 12_500);
        if (perReader < 10) throw new viscomp.BadInputException("--set inputs=" + perReader + ": at least 10 per reader");
        long seed = context.intParameter("seed", 1);
        Path dir;
        try {
            dir = Files.createTempDirectory("reader-fuzz");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        ReaderFuzz fuzz = new ReaderFuzz(dir, Path.of(""));
        long start = System.nanoTime();
        String only = context.parameter("readers", String.join(",", fuzz.readers()));
        Map<String, ReaderFuzz.Outcome> outcomes = fuzz.run(perReader, seed, java.util.List.of(only.split(",")));
        double seconds = (System.nanoTime() - start) / 1e9;
        BenchResult.Builder result = BenchResult.builder(name(), "every reader fed mutated files", context)
                .description(String.format(Locale.ROOT, "%d mutated inputs per reader (the first is the valid seed itself), seed %d, one "
                        + "worker thread; mutations: bytes flipped, inserted, deleted, repeated; truncation; numbers replaced by NaN, "
                        + "infinities, huge and negative values; lines deleted, repeated (up to 2000 times) and swapped; nesting up to "
                        + "20,000 deep. Time is the reading thread's CPU time (limit %d ms; a hang is %d ms of wall time). The whole "
                        + "run took %.0f s.", perReader, seed, ReaderFuzz.LIMIT_MILLIS, ReaderFuzz.HANG_MILLIS, seconds))
                .column("inputs", "inputs", 0).column("accepted", "accepted", 0).column("refused", "refused (file and position)", 0)
                .column("findings", "findings", 0).column("slowest_ms", "slowest input, ms of CPU", 1)
                .plot("", "reader-fuzz: the slowest input's CPU time against the findings, per reader", "slowest_ms", "findings", false,
                        false);
        StringBuilder notes = new StringBuilder("Slowest input of each reader, and the findings (at most 5 a reader):\n\n");
        for (ReaderFuzz.Outcome o : outcomes.values()) {
            double[] ms = o.millis.stream().mapToDouble(Double::doubleValue).toArray();
            result.row(o.reader, Timing.of(ms), o.inputs, o.accepted, o.refused, o.findings, o.slowestMillis);
            notes.append("- ").append(o.reader).append(": slowest ").append(String.format(Locale.ROOT, "%.1f ms", o.slowestMillis))
                    .append(" (").append(o.slowestInput).append(")");
            for (String f : o.findingDescriptions) notes.append("\n  - ").append(f.replace("|", "\\|"));
            notes.append('\n');
            context.log().println(ReaderFuzz.summary(o));
            for (String f : o.findingDescriptions) context.log().println("  finding: " + f);
        }
        result.note(notes.toString());
        return result.build();
    }
}
