package viscomp.bench;

import java.util.List;
import java.util.function.Supplier;
import java.util.stream.Collectors;

import viscomp.BadInputException;

/** Every benchmark {@code bench NAME} knows. A new benchmark is one more line here. */
public final class Benchmarks {
    private Benchmarks() {}

    private static final List<Supplier<Benchmark>> ALL = List.of(
            MipFiltersBenchmark::new,
            RtAntialiasBenchmark::new,
            RtSpherePrecisionBenchmark::new,
            RtFresnelBenchmark::new,
            ReaderFuzzBenchmark::new,
            SoakBenchmark::new,
            ShadowMapsBenchmark::new,
            AccelBenchmark::new);

    /** Fresh instances of every benchmark, in the order above. */
    public static List<Benchmark> all() {
        return ALL.stream().map(Supplier::get).toList();
    }

    /** The benchmark of that name; an unknown name is bad input listing the known ones. */
    public static Benchmark byName(String name) {
        for (Supplier<Benchmark> s : ALL) {
            Benchmark b = s.get();
            if (b.name().equals(name)) return b;
        }
        throw new BadInputException("unknown benchmark '" + name + "': known are "
                + all().stream().map(Benchmark::name).collect(Collectors.joining(", ")));
    }
}
