package viscomp.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.cli.Main;

/** The quick runs of {@code bench rt-sphere-precision} and {@code bench rt-antialias}: their files, and what their numbers must say. */
class AccuracyBenchmarksTest {
    @TempDir
    Path dir;

    /** The CSV as config -> column -> value. */
    static Map<String, Map<String, Double>> csv(Path file) throws Exception {
        List<String> lines = Files.readAllLines(file);
        String[] header = lines.get(0).split(",");
        Map<String, Map<String, Double>> rows = new HashMap<>();
        for (String line : lines.subList(1, lines.size())) {
            String config = line.startsWith("\"") ? line.substring(1, line.indexOf('"', 1)) : line.substring(0, line.indexOf(','));
            String rest = line.startsWith("\"") ? line.substring(line.indexOf('"', 1) + 2) : line.substring(line.indexOf(',') + 1);
            String[] values = rest.split(",");
            Map<String, Double> row = new HashMap<>();
            for (int i = 0; i < values.length; i++) row.put(header[i + 1], Double.parseDouble(values[i].replace("inf", "Infinity")));
            rows.put(config, row);
        }
        return rows;
    }

    private int bench(String name) {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int code = Main.run(new String[] {"bench", name, "--out", dir.toString(), "--quick", "--runs", "5", "--warmups", "1"},
                new PrintWriter(out), new PrintWriter(err));
        assertEquals(0, code, name + ": " + err + out);
        return code;
    }

    @Test
    void spherePrecisionShowsTheSlideFormsLosingDigitsWithDistanceAndTheImprovedFormNot() throws Exception {
        bench("rt-sphere-precision");
        for (String f : new String[] {"rt-sphere-precision.csv", "rt-sphere-precision.md", "rt-sphere-precision.png",
                "rt-sphere-precision-cost.png"}) {
            assertTrue(Files.size(dir.resolve(f)) > 0, f);
        }
        Map<String, Map<String, Double>> rows = csv(dir.resolve("rt-sphere-precision.csv"));
        assertEquals(3, rows.size(), "one row per form: " + rows.keySet());
        Map<String, Double> improved = rows.get("precision-improved");
        assertTrue(improved.get("max_rel_error") < 1e-14, "the improved form stays within a few ulps at every distance: " + improved);
        assertEquals(0.0, improved.get("missed_share"), "the improved form misses none of the rays aimed inside the disk");
        for (String form : new String[] {"algebraic", "geometric"}) {
            Map<String, Double> r = rows.get(form);
            assertTrue(r.get("max_rel_error_1e8") > 100 * r.get("max_rel_error_1e4") && r.get("max_rel_error_1e8") > 1e-10,
                    form + ": the slides' form loses digits with distance, 1e8 radii away more than 1e-10 relative: " + r);
            assertTrue(r.get("max_error_radii_1e8") > 0.1, form + ": 1e8 radii away its hit is off by a tenth of the radius or more: " + r);
        }
        // Scientific columns keep their digits in the CSV (errors of 1e-16 are not 0.000000).
        assertTrue(Files.readString(dir.resolve("rt-sphere-precision.csv")).contains("e-16"),
                "the CSV keeps tiny errors in scientific notation");
    }

    @Test
    void antialiasingErrorFallsWithSamplesAndTheParetoFrontIsMarked() throws Exception {
        bench("rt-antialias");
        for (String f : new String[] {"rt-antialias.csv", "rt-antialias.md", "rt-antialias.png", "rt-antialias-earth.png"}) {
            assertTrue(Files.size(dir.resolve(f)) > 0, f);
        }
        Map<String, Map<String, Double>> rows = csv(dir.resolve("rt-antialias.csv"));
        for (String scene : new String[] {"whitted", "earth"}) {
            double one = rows.get(scene + ", regular 1").get("rmse"), sixteen = rows.get(scene + ", regular 16").get("rmse");
            assertTrue(sixteen < one / 2, scene + ": 16 samples a pixel at least halve the error of one: " + one + " -> " + sixteen);
            long front = rows.entrySet().stream().filter(e -> e.getKey().startsWith(scene + ",") && e.getValue().get("pareto") == 1)
                    .count();
            assertTrue(front >= 2, scene + ": the Pareto front has the fastest and the most accurate configuration at least: " + rows);
            // Which configuration is fastest is a measurement (it changes with the machine's load); that the fastest and the
            // most accurate measured ones are marked is the front's definition.
            List<Map<String, Double>> ofScene = rows.entrySet().stream().filter(e -> e.getKey().startsWith(scene + ","))
                    .map(Map.Entry::getValue).toList();
            Map<String, Double> fastest = ofScene.stream().min(Comparator.comparingDouble((Map<String, Double> r) -> r.get("millis"))
                    .thenComparingDouble(r -> r.get("rmse"))).orElseThrow();
            Map<String, Double> mostAccurate = ofScene.stream().min(Comparator.comparingDouble((Map<String, Double> r) -> r.get("rmse"))
                    .thenComparingDouble(r -> r.get("millis"))).orElseThrow();
            assertEquals(1.0, fastest.get("pareto"), scene + ": the fastest configuration is on the front: " + fastest);
            assertEquals(1.0, mostAccurate.get("pareto"), scene + ": the most accurate configuration is on the front: " + mostAccurate);
        }
    }

    @Test
    void aChartOfItsOwnCanBeTheMainFigureButNotBesideAPlotThatClaimsIt() {
        BenchContext context = BenchWriterTest.context();
        BenchResult own = BenchResult.builder("own-figure", "a benchmark that draws its own figure", context)
                .column("error", "error", -2).row("only", Timing.of(new double[] {1, 2, 3, 4, 5}), 1.25e-16)
                .chart("", r -> LineCharts.chart("t", "x", "y", false, false)).build();
        assertTrue(BenchWriter.csv(own).contains("1.250000e-16"), BenchWriter.csv(own));
        assertTrue(BenchWriter.markdown(own, Machine.current()).contains("| 1.25e-16 |"), "scientific notation in the table");
        assertThrows(IllegalStateException.class, () -> BenchResult.builder("both", "t", context).column("e", "e", 1)
                .plot("", "scatter", BenchResult.MILLIS, "e", false, false).chart("", r -> LineCharts.chart("t", "x", "y", false, false))
                .build());
    }
}
