package viscomp.bench;

import java.awt.image.BufferedImage;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Random;

import org.knowm.xchart.XYChart;

import viscomp.BadInputException;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.material.Fresnel;
import viscomp.raytrace.render.RenderOptions;
import viscomp.raytrace.render.Renderer;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;
import viscomp.sampling.Metrics;

/**
 * {@code bench rt-fresnel}: Schlick's approximation against the exact dielectric Fresnel equations, per evaluation
 * (time per call, and Schlick's error over all angles and at grazing ones, for air to glass and glass to air) and per
 * pixel (a glass scene rendered with each form: time per pixel, and the image's error against the exact form's).
 *
 * <p>Parameters: {@code evaluations} (per timed run, default 2,000,000; quick 100,000), {@code width} and {@code height}
 * of the render (default 320 x 240; quick 64 x 48).
 */
public final class RtFresnelBenchmark implements Benchmark {
    static final double GLASS = 1.5;
    /** Angles of incidence from this many degrees on count as grazing. */
    static final double GRAZING_DEGREES = 75;

    @Override
    public String name() {
        return "rt-fresnel";
    }

    @Override
    public String description() {
        return "Schlick's Fresnel approximation against the exact equations: time per evaluation and per pixel against the error";
    }

    /** Angles of incidence, uniform in degrees from 0 to 90 (TIR excluded from glass to air), with cos(theta2). */
    record Angles(double n1, double n2, double[] cosIncident, double[] cosTransmitted, double[] degrees) {}

    static Angles angles(double n1, double n2, int count, long seed) {
        Random random = new Random(seed);
        double critical = n1 > n2 ? Math.toDegrees(Math.asin(n2 / n1)) : 90;
        double[] ci = new double[count], ct = new double[count], deg = new double[count];
        for (int i = 0; i < count; i++) {
            double d = critical * random.nextDouble();
            double sin2 = n1 / n2 * Math.sin(Math.toRadians(d));
            deg[i] = d;
            ci[i] = Math.cos(Math.toRadians(d));
            ct[i] = Math.sqrt(Math.max(0, 1 - sin2 * sin2));
        }
        return new Angles(n1, n2, ci, ct, deg);
    }

    /** Schlick's largest and root-mean-square error against the exact value, over all the angles and over grazing ones. */
    record Errors(double max, double rms, double maxGrazing, double worstDegrees) {}

    static Errors errors(Angles a) {
        double max = 0, sum = 0, maxGrazing = 0, worst = 0;
        for (int i = 0; i < a.degrees().length; i++) {
            double e = Math.abs(Fresnel.schlick(a.n1(), a.n2(), a.cosIncident()[i], a.cosTransmitted()[i])
                    - Fresnel.exact(a.n1(), a.n2(), a.cosIncident()[i], a.cosTransmitted()[i]));
            sum += e * e;
            if (e > max) {
                max = e;
                worst = a.degrees()[i];
            }
            double grazingFrom = a.n1() > a.n2() ? Math.toDegrees(Math.asin(a.n2() / a.n1())) * GRAZING_DEGREES / 90 : GRAZING_DEGREES;
            if (a.degrees()[i] >= grazingFrom) maxGrazing = Math.max(maxGrazing, e);
        }
        return new Errors(max, Math.sqrt(sum / a.degrees().length), maxGrazing, worst);
    }

    @Override
    public BenchResult run(BenchContext context) {
        int evaluations = context.intParameter("evaluations", context.quick() ? 100_000 : 2_000_000);
        int width = context.intParameter("width", context.quick() ? 64 : 320),
                height = context.intParameter("height", context.quick() ? 48 : 240);
        if (evaluations < 1000) throw new BadInputException("--set evaluations=" + evaluations + ": at least 1000");
        if (width < 8 || height < 8) throw new BadInputException("--set width/height: at least 8 x 8");
        Angles in = angles(1, GLASS, 4096, 17), out = angles(GLASS, 1, 4096, 18);
        int repeats = Math.max(1, evaluations / (2 * 4096));
        long perRun = 2L * 4096 * repeats;
        context.log().printf(Locale.ROOT, "rt-fresnel: %d evaluations per timed run; renders of %d x %d%n", perRun, width, height);

        double[] sink = new double[1];
        Map<String, Runnable> evaluate = new LinkedHashMap<>();
        evaluate.put("schlick, per evaluation", () -> sink[0] += loop(Fresnel.Form.SCHLICK, in, out, repeats));
        evaluate.put("exact, per evaluation", () -> sink[0] += loop(Fresnel.Form.EXACT, in, out, repeats));
        Map<String, Timing> evaluationTimes = context.timeInTurns(evaluate);

        // The glass scene: Whitted's spheres (scenes/whitted.yaml, its glass sphere weighted by Fresnel) rendered with each form.
        Scene whitted = viscomp.raytrace.io.DefaultScene.read();
        Map<String, BufferedImage> frames = new LinkedHashMap<>();
        Map<String, java.util.function.DoubleSupplier> renders = new LinkedHashMap<>();
        for (Fresnel.Form form : List.of(Fresnel.Form.SCHLICK, Fresnel.Form.EXACT)) {
            Scene scene = withFresnel(whitted, form, width, height);
            String id = form.id() + ", per pixel";
            renders.put(id, () -> {
                long start = System.nanoTime();
                frames.put(id, Renderer.render(scene, new RenderOptions(1, AcceleratorKind.BVH), null).image());
                return (System.nanoTime() - start) / 1e6;
            });
        }
        Map<String, Timing> renderTimes = context.timeInTurnsReported(renders);
        Metrics.Report image = Metrics.compare(frames.get("exact, per pixel"), frames.get("schlick, per pixel"), null, 2);

        Errors errorIn = errors(in), errorOut = errors(out);
        Errors worst = errorIn.max() >= errorOut.max() ? errorIn : errorOut;
        BenchResult.Builder result = BenchResult.builder(name(), "Schlick's Fresnel approximation against the exact equations", context)
                .description(String.format(Locale.ROOT,
                        "Per evaluation: %d random angles of incidence each way, air to glass (n = 1.5) and glass to air (below the "
                                + "critical angle), evaluated %d times per timed run (%d calls), one thread, the two forms in turns. "
                                + "Error: |Schlick - exact| of the reflectance; grazing means from %.0f degrees (glass to air: the same "
                                + "share of the critical angle). Per pixel: scenes/whitted.yaml at %d x %d (4 spp, max depth 6) with its "
                                + "glass sphere weighted by each form, one thread, BVH; the error is the 8-bit image's against the exact "
                                + "form's.",
                        4096, repeats, perRun, GRAZING_DEGREES, width, height))
                .column("ns", "ns per evaluation or per pixel", 2)
                .column("max_error", "largest error of F (evaluation) or of a channel, of 255 (pixel)", -2)
                .column("rms_error", "RMS error of F (evaluation) or RMSE of 255 (pixel)", -2)
                .column("max_error_grazing", "largest error of F at grazing angles", -2)
                .plot("cost", "rt-fresnel: time per evaluation against the largest error of F", "ns", "max_error", false, false);
        Timing ts = evaluationTimes.get("schlick, per evaluation"), te = evaluationTimes.get("exact, per evaluation");
        result.row("schlick, per evaluation", ts, ts.medianMillis() * 1e6 / perRun, worst.max(),
                Math.sqrt((errorIn.rms() * errorIn.rms() + errorOut.rms() * errorOut.rms()) / 2),
                Math.max(errorIn.maxGrazing(), errorOut.maxGrazing()));
        result.row("exact, per evaluation", te, te.medianMillis() * 1e6 / perRun, 0, 0, 0);
        long pixels = (long) width * height;
        Timing rs = renderTimes.get("schlick, per pixel"), re = renderTimes.get("exact, per pixel");
        result.row("schlick, per pixel", rs, rs.medianMillis() * 1e6 / pixels, image.maxAbsError(), image.rmse(), Double.NaN);
        result.row("exact, per pixel", re, re.medianMillis() * 1e6 / pixels, 0, 0, Double.NaN);
        result.chart("", r -> chart());
        result.image("schlick-vs-exact-diff", Metrics.diffImage(frames.get("exact, per pixel"), frames.get("schlick, per pixel"), null, 2));
        result.note(String.format(Locale.ROOT,
                "Schlick's largest error of F: %.4f air to glass (at %.1f degrees), %.4f glass to air (at %.1f degrees); at grazing angles "
                        + "%.4f and %.4f. The exact form is the reference (error 0). Exact costs %.2fx Schlick's time per evaluation and "
                        + "%.3fx per pixel (the renders' ratio; a pixel's time is mostly intersection and shading, not Fresnel). "
                        + "The plot rt-fresnel.png shows both forms' reflectance and Schlick's error against the angle.",
                errorIn.max(), errorIn.worstDegrees(), errorOut.max(), errorOut.worstDegrees(), errorIn.maxGrazing(), errorOut.maxGrazing(),
                te.medianMillis() / ts.medianMillis(), re.medianMillis() / rs.medianMillis()));
        if (sink[0] == 42) context.log().println(); // keeps the loops' results alive
        return result.build();
    }

    private static double loop(Fresnel.Form form, Angles in, Angles out, int repeats) {
        double sum = 0;
        for (int k = 0; k < repeats; k++) {
            for (int i = 0; i < in.degrees().length; i++) sum += form.reflectance(1, GLASS, in.cosIncident()[i], in.cosTransmitted()[i]);
            for (int i = 0; i < out.degrees().length; i++) sum += form.reflectance(GLASS, 1, out.cosIncident()[i], out.cosTransmitted()[i]);
        }
        return sum;
    }

    /** {@code scene} at the size given, every Fresnel-weighted material switched to {@code form}. */
    static Scene withFresnel(Scene scene, Fresnel.Form form, int width, int height) {
        RenderSettings s = scene.settings().toBuilder().size(width, height).set(RenderKey.SEED, 7L).build();
        List<viscomp.raytrace.scene.SceneObject> objects = scene.objects().stream().map(o -> o.material().fresnel() == Fresnel.Form.NONE
                ? o
                : new viscomp.raytrace.scene.SceneObject(o.name(), o.shape(), o.material().withFresnel(form))).toList();
        return new Scene(scene.name(), scene.camera(), s, objects, scene.lights(), scene.fog(), scene.droppedTriangles());
    }

    /** Both forms' reflectance against the angle of incidence, air to glass and glass to air, and Schlick's error. */
    static XYChart chart() {
        XYChart chart = LineCharts.chart("rt-fresnel: reflectance F against the angle of incidence (n = 1.5)",
                "angle of incidence (degrees)",
                "F (solid: exact, dashed: Schlick); error: |Schlick - exact|", false, false);
        int n = 181;
        double[] deg = new double[n];
        double[][] y = new double[6][n];
        for (int i = 0; i < n; i++) {
            deg[i] = 90.0 * i / (n - 1);
            double c = Math.cos(Math.toRadians(deg[i]));
            for (int way = 0; way < 2; way++) {
                double n1 = way == 0 ? 1 : GLASS, n2 = way == 0 ? GLASS : 1;
                double sin2 = n1 / n2 * Math.sin(Math.toRadians(deg[i]));
                double exact = Fresnel.exactAt(n1, n2, c);
                double schlick = sin2 >= 1 ? 1 : Fresnel.schlick(n1, n2, c, Math.sqrt(1 - sin2 * sin2));
                y[3 * way][i] = exact;
                y[3 * way + 1][i] = schlick;
                y[3 * way + 2][i] = Math.abs(schlick - exact);
            }
        }
        String[] ways = {"air to glass", "glass to air"};
        for (int way = 0; way < 2; way++) {
            LineCharts.line(chart, ways[way] + ", exact", deg, y[3 * way], 2 * way, false);
            LineCharts.line(chart, ways[way] + ", Schlick", deg, y[3 * way + 1], 2 * way, true);
            LineCharts.line(chart, ways[way] + ", error", deg, y[3 * way + 2], 2 * way + 1, false);
        }
        return chart;
    }
}
