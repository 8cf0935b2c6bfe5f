package viscomp.bench;

import java.awt.image.BufferedImage;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.knowm.xchart.XYChart;

import viscomp.gl.Frame;
import viscomp.gl.GlThread;
import viscomp.gl.RenderTarget;
import viscomp.gl.Snapshots;
import viscomp.sampling.Mask;
import viscomp.sampling.Metrics;
import viscomp.texture.ShadowMapLab;
import viscomp.texture.ShadowMapScene;
import viscomp.versus.ExactShadowRays;
import viscomp.versus.ExactShadowRays.Truth;

/**
 * {@code bench shadow-maps}: the GL shadow-map lab's shadow test against the ray tracer's exact hard shadow of
 * the same scene and camera, for shadow-map resolutions, depth biases and percentage-closer filtering, with the
 * GL frame time. The lab draws {@link ShadowMapLab.Mode#SHADOW_MASK} (white lit, black shadowed, red where no
 * surface is); the ray tracer casts, for the same pixel's camera ray ({@link ShadowMapScene#cameraRay}), a
 * shadow ray from the first surface to the light, through the same triangles the lab draws (floor, boxes, the
 * sphere's 96 x 48 tessellation) with the watertight test and the error-bound offset. Two halves of the kit
 * checking each other.
 *
 * <p>Only pixels where both see a surface and the light's frustum contains it are compared: outside the
 * frustum the lab shadows nothing (its shadow map does not reach there), which is the lab's design, not an error.
 *
 * <p>Parameters: {@code width}, {@code height} (default 640 x 480; quick 160 x 120).
 */
public final class ShadowMapsBenchmark implements Benchmark {
    private static final Duration GL_TIMEOUT = Duration.ofMinutes(2);
    private static final String NOTE = "Columns: acne is a lit pixel the shadow map shadows (the surface shadows itself: the bias is too "
            + "small for the map's texel size); a leak is a shadowed pixel shown lit (the bias is so large that the shadow comes loose "
            + "from its caster: peter panning, here at the thin wall's foot). Beside this report: `shadow-maps-exact.png` (the ray "
            + "tracer's answer: white lit, black shadowed, red no surface), `shadow-maps-best.png` (the GL mask with the fewest wrong "
            + "pixels) and `shadow-maps-diff-default.png` (where the lab's default, 2048 with bias 0.02, is wrong: red; dark blue: not "
            + "compared).";

    @Override
    public String name() {
        return "shadow-maps";
    }

    @Override
    public String description() {
        return "the GL shadow map's test against the ray tracer's exact hard shadows: "
                + "wrong pixels against resolution, bias and PCF, and GL frame time";
    }

    /** A shadow-map setting. */
    record Config(int resolution, float bias, boolean pcf) {
        String id() {
            return String.format(Locale.ROOT, "%d, bias %s%s", resolution, trim(bias), pcf ? ", pcf" : "");
        }

        private static String trim(float bias) {
            String s = String.format(Locale.ROOT, "%.3f", bias);
            return s.replaceFirst("0+$", "").replaceFirst("\\.$", "");
        }
    }

    static List<Config> configs(boolean quick) {
        int[] resolutions = quick ? new int[] {256, 1024} : new int[] {256, 512, 1024, 2048, 4096};
        float[] biases = quick ? new float[] {0, 0.02f, 0.5f} : new float[] {0, 0.005f, 0.01f, 0.02f, 0.05f, 0.1f, 0.2f, 0.5f};
        List<Config> configs = new ArrayList<>();
        for (boolean pcf : new boolean[] {false, true}) {
            for (int r : resolutions) for (float b : biases) configs.add(new Config(r, b, pcf));
        }
        return configs;
    }

    @Override
    public BenchResult run(BenchContext context) {
        try (GlThread gl = GlThread.start()) {
            return run(context, gl);
        }
    }

    /** The benchmark on a GL thread that already exists (the tests share theirs). */
    BenchResult run(BenchContext context, GlThread gl) {
        int width = context.intParameter("width", context.quick() ? 160 : 640);
        int height = context.intParameter("height", context.quick() ? 120 : 480);
        if (width < 16 || height < 16)
            throw new viscomp.BadInputException("--set width/height: at least 16 pixels, got " + width + "x"
                    + height);
        ShadowMapScene scene = ShadowMapScene.standard();
        long start = System.nanoTime();
        Truth[][] truth = exactShadows(scene, width, height);
        context.log().printf(Locale.ROOT, "shadow-maps: the exact shadows of %dx%d pixels in %.1f s%n", width, height,
                (System.nanoTime() - start) / 1e9);
        context.log().flush();

        List<Config> configs = configs(context.quick());
        Map<Config, BufferedImage> masks = new LinkedHashMap<>();
        for (Config c : configs) {
            ShadowMapLab lab = new ShadowMapLab();
            lab.setResolution(c.resolution());
            lab.setBias(c.bias());
            lab.setPcf(c.pcf());
            masks.put(c, Snapshots.render(gl, lab, ShadowMapLab.Mode.SHADOW_MASK, width, height, 1, GL_TIMEOUT));
        }
        Map<String, Timing> timings = frameTimes(context, gl, configs, scene, width, height);

        BufferedImage exactImage = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        long compared = 0, outside = 0, noSurface = 0;
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                exactImage.setRGB(x, y, truth[y][x] == Truth.LIT || truth[y][x] == Truth.OUTSIDE_FRUSTUM
                        ? 0xffffff
                        : truth[y][x] == Truth.SHADOWED ? 0 : ShadowMapLab.MASK_BACKGROUND);
                if (truth[y][x] == Truth.LIT || truth[y][x] == Truth.SHADOWED) compared++;
                if (truth[y][x] == Truth.OUTSIDE_FRUSTUM) outside++;
                if (truth[y][x] == Truth.NO_SURFACE) noSurface++;
            }
        }
        BenchResult.Builder result = BenchResult.builder(name(), "GL shadow maps against exact ray-traced hard shadows", context)
                .column("resolution", "shadow map (texels a side)", 0)
                .column("bias", "bias (world units)", 3)
                .column("pcf", "PCF (1 = on)", 0)
                .column("wrong_share", "share of pixels wrong", 4)
                .column("acne_share", "lit, shown shadowed (acne)", 4)
                .column("leak_share", "shadowed, shown lit (leaks, peter panning)", 4)
                .column("rmse", "RMSE of the mask (of 255)", 2)
                .column("silhouette_pixels", "pixels where only one sees a surface", 0);
        List<Double> wrongShares = new ArrayList<>();
        Map<Config, Mask> comparedMasks = new LinkedHashMap<>();
        for (Config c : configs) {
            BufferedImage mask = masks.get(c);
            long silhouette = 0, acne = 0, leaks = 0;
            boolean[] excluded = new boolean[width * height];
            for (int y = 0; y < height; y++) {
                for (int x = 0; x < width; x++) {
                    boolean glSurface = (mask.getRGB(x, y) & 0xffffff) != ShadowMapLab.MASK_BACKGROUND;
                    boolean rtSurface = truth[y][x] != Truth.NO_SURFACE;
                    if (glSurface != rtSurface) silhouette++;
                    boolean compare = glSurface && (truth[y][x] == Truth.LIT || truth[y][x] == Truth.SHADOWED);
                    excluded[y * width + x] = !compare;
                    if (!compare) continue;
                    double lit = (mask.getRGB(x, y) & 0xff) / 255.0;
                    if (truth[y][x] == Truth.LIT && lit < 0.5) acne++;
                    if (truth[y][x] == Truth.SHADOWED && lit > 0.5) leaks++;
                }
            }
            Mask comparedOnly = Mask.of(width, height, (x, y) -> excluded[y * width + x]);
            comparedMasks.put(c, comparedOnly);
            Metrics.Report r = Metrics.compare(exactImage, mask, comparedOnly, 127);
            double n = Math.max(1, r.pixels());
            Timing t = timings.get(c.id());
            result.row(c.id(), t, c.resolution(), c.bias(), c.pcf() ? 1 : 0, r.overShare(), acne / n, leaks / n, r.rmse(), silhouette);
            wrongShares.add(r.overShare());
        }
        result.description(String.format(Locale.ROOT,
                "`ShadowMapScene.standard()` (a floor, a box, a thin wall, a floating sphere, one point light) at %dx%d. GL: the lab's "
                        + "`shadow-mask` mode under Mesa's llvmpipe, one frame per configuration; the exact answer: the ray tracer's "
                        + "shadow ray from each pixel's first surface through the lab's own triangles (the sphere's 96 x 48 tessellation), "
                        + "watertight test, error-bound offset. Compared: the %d pixels whose surface the light's frustum contains (%d "
                        + "more lie outside it, where the lab shadows nothing by design; %d show no surface). A pixel is wrong when the GL "
                        + "mask (with PCF a share of 9 tests) is more than 1/2 from the exact 0 or 1. GL frame time: a frame of the lab's "
                        + "`shadowed` mode (the shadow pass and the shaded view) with the light moved by 0.001 degrees between frames, so "
                        + "that every frame redraws the shadow map; timed in turns, glFinish included.",
                width, height, compared, outside, noSurface));
        result.chart("", r -> errorAgainstBias(r, configs));
        result.chart("time", r -> errorAgainstTime(r, configs));
        result.image("exact", exactImage);
        int best = 0;
        for (int i = 1; i < configs.size(); i++) if (wrongShares.get(i) < wrongShares.get(best)) best = i;
        result.image("best", masks.get(configs.get(best)));
        // Where the lab's own default (2048, bias 0.02, no PCF) is wrong: red over 1/2 off, dark blue not compared.
        Config labDefault = new Config(ShadowMapLab.DEFAULT_SETTINGS.resolution(), ShadowMapLab.DEFAULT_SETTINGS.bias(),
                ShadowMapLab.DEFAULT_SETTINGS.pcf());
        if (masks.containsKey(labDefault))
            result.image("diff-default",
                    Metrics.diffImage(exactImage, masks.get(labDefault), comparedMasks.get(labDefault), 127));
        result.note(NOTE + " The fewest wrong pixels: " + configs.get(best).id() + ".");
        return result.build();
    }

    /** Per pixel (row from the top, column): what the ray tracer sees, through the same triangles the lab draws. */
    static Truth[][] exactShadows(ShadowMapScene scene, int width, int height) {
        ExactShadowRays.Picture picture = ExactShadowRays.trace(scene, width, height);
        Truth[][] truth = new Truth[height][width];
        for (int y = 0; y < height; y++) for (int x = 0; x < width; x++) truth[y][x] = picture.truth(x, y);
        return truth;
    }

    /**
     * The GL frame time of each configuration: one lab per resolution in the shaded mode (so switching bias or PCF
     * reallocates nothing), the light moved by 0.001 degrees between frames so that each frame draws the shadow pass.
     */
    private static Map<String, Timing> frameTimes(BenchContext context, GlThread gl, List<Config> configs, ShadowMapScene scene, int width,
            int height) {
        Map<Integer, ShadowMapLab> labs = new LinkedHashMap<>();
        RenderTarget[] target = new RenderTarget[1];
        ShadowMapScene moved = scene.withLightTurned(0.001);
        long[] frame = new long[1];
        try {
            gl.call(g -> {
                target[0] = RenderTarget.create(g, width, height);
                for (Config c : configs) {
                    if (labs.containsKey(c.resolution())) continue;
                    ShadowMapLab lab = new ShadowMapLab();
                    lab.selectMode(ShadowMapLab.Mode.SHADOWED);
                    lab.setResolution(c.resolution());
                    lab.init(g);
                    labs.put(c.resolution(), lab);
                }
                return null;
            }, GL_TIMEOUT);
            Map<String, Runnable> runs = new LinkedHashMap<>();
            for (Config c : configs) {
                runs.put(c.id(), () -> gl.call(g -> {
                    ShadowMapLab lab = labs.get(c.resolution());
                    lab.setBias(c.bias());
                    lab.setPcf(c.pcf());
                    lab.setScene(frame[0] % 2 == 0 ? moved : scene);
                    lab.display(g, new Frame(width, height, target[0].framebuffer(), 0, frame[0]++));
                    g.glFinish();
                    return null;
                }, GL_TIMEOUT));
            }
            return context.timeInTurns(runs);
        } finally {
            gl.call(g -> {
                for (ShadowMapLab lab : labs.values()) lab.dispose(g);
                if (target[0] != null) target[0].delete(g);
                return null;
            }, GL_TIMEOUT);
        }
    }

    /** Wrong pixels against bias (0 drawn at 0.001), a line per resolution; PCF dashed. */
    static XYChart errorAgainstBias(BenchResult result, List<Config> configs) {
        XYChart chart = LineCharts.chart("shadow-maps: wrong pixels against bias (PCF dashed; bias 0 drawn at 0.001)",
                "bias (world units)", "share of pixels wrong", true, true);
        List<Integer> resolutions = configs.stream().map(Config::resolution).distinct().toList();
        double minY = 1, maxY = 0;
        for (boolean pcf : new boolean[] {false, true}) {
            for (int k = 0; k < resolutions.size(); k++) {
                int res = resolutions.get(k);
                List<Config> line = configs.stream().filter(c -> c.resolution() == res && c.pcf() == pcf).toList();
                double[] x = line.stream().mapToDouble(c -> Math.max(0.001, c.bias())).toArray();
                double[] y = line.stream().mapToDouble(c -> Math.max(1e-5, result.row(c.id()).value("wrong_share"))).toArray();
                for (double v : y) {
                    minY = Math.min(minY, v);
                    maxY = Math.max(maxY, v);
                }
                LineCharts.line(chart, res + (pcf ? ", pcf" : ""), x, y, k, pcf);
            }
        }
        LineCharts.decades(chart, 0.001, 0.5, minY, maxY);
        return chart;
    }

    /** Wrong pixels against GL frame time, every configuration, with the Pareto front. */
    static XYChart errorAgainstTime(BenchResult result, List<Config> configs) {
        XYChart chart = LineCharts.chart("shadow-maps: wrong pixels against GL frame time (all configurations)",
                "ms per frame (median)", "share of pixels wrong", true, true);
        List<Integer> resolutions = configs.stream().map(Config::resolution).distinct().toList();
        for (int k = 0; k < resolutions.size(); k++) {
            int res = resolutions.get(k);
            List<BenchResult.Row> rows = configs.stream().filter(c -> c.resolution() == res).map(c -> result.row(c.id())).toList();
            LineCharts.points(chart, String.valueOf(res), rows.stream().mapToDouble(r -> r.value(BenchResult.MILLIS)).toArray(),
                    rows.stream().mapToDouble(r -> Math.max(1e-5, r.value("wrong_share"))).toArray(), k);
        }
        List<BenchResult.Row> front = paretoFront(configs.stream().map(c -> result.row(c.id())).toList());
        var line = LineCharts.line(chart, "Pareto front", front.stream().mapToDouble(r -> r.value(BenchResult.MILLIS)).toArray(),
                front.stream().mapToDouble(r -> Math.max(1e-5, r.value("wrong_share"))).toArray(), 7, true);
        line.setLineColor(java.awt.Color.BLACK);
        double minX = result.rows().stream().mapToDouble(r -> r.value(BenchResult.MILLIS)).min().orElse(1);
        double maxX = result.rows().stream().mapToDouble(r -> r.value(BenchResult.MILLIS)).max().orElse(10);
        double minY = result.rows().stream().mapToDouble(r -> Math.max(1e-5, r.value("wrong_share"))).min().orElse(1e-3);
        double maxY = result.rows().stream().mapToDouble(r -> r.value("wrong_share")).max().orElse(1);
        LineCharts.decades(chart, minX, maxX, minY, maxY);
        return chart;
    }

    /** The rows no other beats in both frame time and wrong share, by time. */
    static List<BenchResult.Row> paretoFront(List<BenchResult.Row> rows) {
        List<BenchResult.Row> front = new ArrayList<>();
        for (BenchResult.Row p : rows) {
            boolean dominated = false;
            for (BenchResult.Row q : rows) {
                if (q == p) continue;
                double tq = q.value(BenchResult.MILLIS), tp = p.value(BenchResult.MILLIS);
                double eq = q.value("wrong_share"), ep = p.value("wrong_share");
                if (tq <= tp && eq <= ep && (tq < tp || eq < ep)) dominated = true;
            }
            if (!dominated) front.add(p);
        }
        front.sort(Comparator.comparingDouble(r -> r.value(BenchResult.MILLIS)));
        return front;
    }
}
