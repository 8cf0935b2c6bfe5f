package viscomp.bench;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.knowm.xchart.XYChart;

import viscomp.gl.GlLab;
import viscomp.gl.GlThread;
import viscomp.gl.LiveObjects;
import viscomp.gl.Snapshots;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.render.RenderOptions;
import viscomp.raytrace.render.Renderer;
import viscomp.raytrace.scene.Scene;
import viscomp.texture.Labs;

/**
 * {@code bench soak}: many renders and many snapshot cycles in one JVM, the live heap (after a collection) and the GL
 * objects alive sampled as they go: both curves must be flat. {@code renders} renders of scenes/starter/06-glass.yaml
 * at 64 x 48 (default 1,000; quick 40) and {@code snapshots} init/draw/dispose cycles of the textured-quad lab at
 * 32 x 32 (default 10,000; quick 100; 0 or no GL skips them). A row per sample.
 */
public final class SoakBenchmark implements Benchmark {
    private static final int SAMPLES = 20;

    @Override
    public String name() {
        return "soak";
    }

    @Override
    public String description() {
        return "repeated renders and snapshot init/dispose cycles: live heap and GL objects against the iteration (flat, or something leaks)";
    }

    @Override
    public BenchResult run(BenchContext context) {
        int renders = context.intParameter("renders", context.quick() ? 40 : 1000);
        int snapshots = context.intParameter("snapshots", context.quick() ? 100 : 10_000);
        Scene scene = SceneReader.read(Path.of(context.parameter("scene", "scenes/starter/06-glass.yaml")));
        Scene small = scene.withSettings(scene.settings().toBuilder().size(64, 48).build());
        List<double[]> renderCurve = new ArrayList<>(), snapshotCurve = new ArrayList<>();
        Heaps renderHeaps = new Heaps(), snapshotHeaps = new Heaps();
        BenchResult.Builder result = BenchResult.builder(name(), "live heap and GL objects over repeated work", context)
                .column("iteration", "iteration", 0).column("heap_mib", "live heap after a collection, MiB", 1)
                .column("gl_objects", "GL objects alive (snapshots)", 0).column("newest_name", "newest GL name handed out", 0)
                .plot("heap", "soak: live heap against the iteration", "iteration", "heap_mib", false, false);
        int every = Math.max(1, renders / SAMPLES);
        double[] blockMillis = new double[every];
        for (int i = 1; i <= renders; i++) {
            long start = System.nanoTime();
            Renderer.render(small, new RenderOptions(1, AcceleratorKind.BVH), null);
            blockMillis[(i - 1) % every] = (System.nanoTime() - start) / 1e6;
            if (i % every == 0 || i == 1) {
                double heap = renderHeaps.sample(renderCurve.size());
                renderCurve.add(new double[] {i, heap});
                result.row(String.format(Locale.ROOT, "render %d", i), Timing.of(java.util.Arrays.copyOf(blockMillis, i == 1 ? 1 : every)),
                        i,
                        heap, Double.NaN, Double.NaN);
                context.log().printf(Locale.ROOT, "  render %5d: live heap %.1f MiB%n", i, heap);
            }
        }
        String glNote = "";
        if (snapshots > 0 && GlThread.whyUnavailable() == null) {
            GlLab<?> lab = Labs.byName(context.parameter("lab", "textured-quad"));
            try (GlThread gl = GlThread.start()) {
                int base = gl.call(g -> LiveObjects.count(g).total());
                int everySnapshot = Math.max(1, snapshots / SAMPLES);
                double[] millis = new double[everySnapshot];
                for (int i = 1; i <= snapshots; i++) {
                    long start = System.nanoTime();
                    Snapshots.renderSelectedMode(gl, lab, 32, 32, 1, Duration.ofMinutes(1));
                    millis[(i - 1) % everySnapshot] = (System.nanoTime() - start) / 1e6;
                    if (i % everySnapshot == 0 || i == 1) {
                        int objects = gl.call(g -> LiveObjects.count(g).total()) - base;
                        int newest = gl.call(LiveObjects::newestName);
                        double heap = snapshotHeaps.sample(snapshotCurve.size());
                        snapshotCurve.add(new double[] {i, heap, objects, newest});
                        result.row(String.format(Locale.ROOT, "snapshot %d", i),
                                Timing.of(java.util.Arrays.copyOf(millis, i == 1 ? 1 : everySnapshot)), i, heap, objects, newest);
                        context.log().printf(Locale.ROOT,
                                "  snapshot %5d: live heap %.1f MiB, %d GL objects beyond the context's own, newest name %d%n", i, heap,
                                objects, newest);
                    }
                }
            }
        } else {
            glNote = " Snapshots skipped: " + (snapshots == 0 ? "--set snapshots=0" : GlThread.whyUnavailable()) + ".";
        }
        result.description(String.format(Locale.ROOT,
                "%d renders of %s at 64 x 48 (one thread, BVH), then %d snapshot cycles (init, one frame, "
                        + "read back, dispose) of a lab at 32 x 32 on one GL thread; every %d-th iteration the live heap (HotSpot's class histogram: the bytes of the objects still reachable, after a "
                        + "collection) and "
                        + "the GL objects alive (glIs* over every name up to the newest the driver hands out, at least 1..%d, less those "
                        + "alive before the first cycle), and that newest name (Mesa does not reuse deleted names unless driconf's "
                        + "force_gl_names_reuse is set; JOGL's buffer tracker keeps an entry for every buffer name it saw deleted). millis: "
                        + "the median time of one render or cycle in the block before the sample.%s",
                renders, scene.name(), snapshots, every, LiveObjects.NAME_LIMIT, glNote));
        result.note(drift("renders", renderCurve) + grown(renderHeaps) + "\n\n" + drift("snapshots", snapshotCurve) + grown(snapshotHeaps));
        result.chart("", r -> chart(renderCurve, snapshotCurve));
        return result.build();
    }

    /**
     * The samples' live heaps, and two histograms to say what grew: one taken right after the second sample's (after
     * warm-up: the first is iteration 1), kept from then on, and the latest, let go before the next is taken. The kept
     * one is itself on the heap, as the second sample's histogram was when it was taken: its own bytes (the two
     * histograms' difference) are taken off every later sample, and class by class the later ones are compared with
     * it, so every figure counts the same objects as the second sample's.
     */
    static final class Heaps {
        private LiveHeap.Histogram baseline, latest;
        private long baselineOwnBytes;

        /** The live heap in MiB at sample {@code index} (0 for the first). */
        double sample(int index) {
            latest = null;
            LiveHeap.Histogram h = LiveHeap.now();
            if (index == 1) {
                // Kept: a second histogram, which counts the first one's objects, as later ones count its own.
                baseline = LiveHeap.now();
                baselineOwnBytes = Math.max(0, baseline.totalBytes() - h.totalBytes());
                return h.mib();
            }
            if (index < 1) return h.mib();
            latest = h;
            return (h.totalBytes() - baselineOwnBytes) / (double) (1 << 20);
        }
    }

    /** The classes that grew most from the second sample to the last. */
    static String grown(Heaps heaps) {
        if (heaps.baseline == null || heaps.latest == null || heaps.latest.byClass().isEmpty()) return "";
        List<String> top = heaps.latest.grownSince(heaps.baseline, 5);
        return top.isEmpty() ? "; no class grew" : "; grew most: " + String.join(", ", top);
    }

    /** The heap's change from the second sample (after warm-up) to the last, and the GL objects' range. */
    static String drift(String what, List<double[]> curve) {
        if (curve.size() < 3) return what + ": too few samples";
        double first = curve.get(1)[1], last = curve.get(curve.size() - 1)[1];
        String gl = "";
        if (curve.get(0).length > 2) {
            double lo = curve.stream().mapToDouble(p -> p[2]).min().orElse(0), hi = curve.stream().mapToDouble(p -> p[2]).max().orElse(0);
            gl = String.format(Locale.ROOT, "; GL objects alive after a cycle: %.0f to %.0f", lo, hi);
            double names = curve.get(curve.size() - 1)[3] - curve.get(1)[3];
            if (names > 0)
                gl += String.format(Locale.ROOT, "; %.0f new GL names meanwhile, %.1f bytes of heap per new name", names,
                        (last - first) * (1 << 20) / names);
        }
        return String.format(Locale.ROOT, "%s: live heap %.1f MiB after iteration %.0f, %.1f MiB after %.0f (%+.1f MiB)%s", what, first,
                curve.get(1)[0], last, curve.get(curve.size() - 1)[0], last - first, gl);
    }

    static XYChart chart(List<double[]> renders, List<double[]> snapshots) {
        XYChart chart = LineCharts.chart("soak: live heap after a collection against the iteration", "iteration (share of the run)",
                "live heap (MiB); GL objects alive", false, false);
        addCurve(chart, "renders: heap (MiB)", renders, 1, 0);
        addCurve(chart, "snapshots: heap (MiB)", snapshots, 1, 1);
        addCurve(chart, "snapshots: GL objects", snapshots, 2, 2);
        return chart;
    }

    private static void addCurve(XYChart chart, String name, List<double[]> curve, int column, int colour) {
        if (curve.isEmpty()) return;
        double last = curve.get(curve.size() - 1)[0];
        double[] x = curve.stream().mapToDouble(p -> p[0] / last).toArray(), y = curve.stream().mapToDouble(p -> p[column]).toArray();
        LineCharts.line(chart, name, x, y, colour, false);
    }
}
