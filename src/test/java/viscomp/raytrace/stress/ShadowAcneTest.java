package viscomp.raytrace.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Locale;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.raytrace.TestScenes;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.camera.Camera;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.geometry.Plane;
import viscomp.raytrace.geometry.Quad;
import viscomp.raytrace.geometry.Sphere;
import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.light.Attenuation;
import viscomp.raytrace.light.PointLight;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.render.RayTracer;
import viscomp.raytrace.render.RenderOptions;
import viscomp.raytrace.render.RenderResult;
import viscomp.raytrace.render.Renderer;
import viscomp.raytrace.render.TraceContext;
import viscomp.raytrace.scene.CameraSpec;
import viscomp.raytrace.scene.OriginOffset;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;
import viscomp.testing.Diagnostics;

/**
 * Shadow acne and light leaks across scales: the same scene (a floor, a sphere resting on it, a point light
 * low over the floor, so shadow rays leave the floor at a grazing 10 degrees) built at sizes from 1e-3 to 1e5,
 * rendered with each origin offset, and every pixel checked against the exact answer: lit where the point
 * faces the light and nothing is in between, dark otherwise. Pixels within a margin of a shadow's edge or of
 * the sphere's terminator are not counted (the exact answer there depends on the last digits).
 */
@Tag("raytrace-shadows")
class ShadowAcneTest {
    private static final int W = 120, H = 90;
    private static final double[] SCALES = {1e-3, 1e-2, 1e-1, 1, 10, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11};
    private static final Material WHITE = Material.builder("white").diffuse(Color.WHITE).build();

    /** Counts of one render: pixels checked, acne (lit in truth, dark in the image) and leaks (dark in truth, lit in the image). */
    record Count(int lit, int shadowed, int acne, int leaks) {}

    static Scene floorAndSphere(double s, OriginOffset offset) {
        RenderSettings settings = RenderSettings.builder().size(W, H).set(RenderKey.MAX_DEPTH, 0).set(RenderKey.ORIGIN_OFFSET, offset)
                .build();
        CameraSpec camera = new CameraSpec(new Vec3(0, 2.2, 7).times(s), new Vec3(0, 0.7, 0).times(s), Vec3.Y, 60, FovAxis.HORIZONTAL);
        return new Scene("floor and sphere at scale " + s, camera, settings,
                TestScenes.objects(new Plane(Vec3.Y, 0), WHITE, new Sphere(new Vec3(0, s, 0), s, SphereIntersector.GEOMETRIC), WHITE),
                List.of(new PointLight(new Vec3(6, 1.2, 3).times(s), Color.WHITE, Attenuation.NONE)), null, 0);
    }

    /** Renders the scene and compares each pixel with the exact lit-or-dark answer. */
    static Count acneAndLeaks(double s, OriginOffset offset) {
        Scene scene = floorAndSphere(s, offset);
        RenderResult result = Renderer.render(scene, new RenderOptions(2, Accelerators.best()), null);
        Camera camera = scene.camera().camera(W, H);
        Vec3 centre = new Vec3(0, s, 0), light = new Vec3(6, 1.2, 3).times(s);
        int lit = 0, shadowed = 0, acne = 0, leaks = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                Ray ray = camera.ray(x + 0.5, y + 0.5);
                double tSphere = SphereIntersector.PRECISION_IMPROVED.nearestHit(ray, centre, s, 0, Double.POSITIVE_INFINITY);
                double tFloor = ray.direction().y() < 0 ? -ray.origin().y() / ray.direction().y() : Double.POSITIVE_INFINITY;
                Boolean litInTruth = null; // null: too close to call
                if (tSphere < tFloor) {
                    Vec3 p = ray.at(tSphere);
                    double cos = p.minus(centre).normalized().dot(light.minus(p).normalized());
                    if (Math.abs(cos) > 0.05) litInTruth = cos > 0;
                } else if (tFloor < Double.POSITIVE_INFINITY) {
                    Vec3 p = ray.at(tFloor);
                    double miss = segmentDistance(p, light, centre) - s; // > 0: the segment to the light passes the sphere
                    if (Math.abs(miss) > 0.01 * s) litInTruth = miss > 0;
                }
                if (litInTruth == null) continue;
                boolean litInImage = result.film().get(x, y).max() > 1e-3;
                if (litInTruth) {
                    lit++;
                    if (!litInImage) acne++;
                } else {
                    shadowed++;
                    if (litInImage) leaks++;
                }
            }
        }
        return new Count(lit, shadowed, acne, leaks);
    }

    /**
     * Two touching surfaces: a sheet leaning on the floor at 4 degrees, touching it along x = 0, the light above
     * the sheet. Every floor point under the sheet is in its shadow. Probes (primary rays straight down from
     * inside the wedge) hit the floor at x = s 10^-6 .. s, where the gap to the sheet is x tan 4 degrees: an
     * offset larger than the gap starts the shadow ray beyond the sheet, and the light leaks in.
     * Returns how many of the 121 probes see the floor lit.
     */
    static int wedgeLeaks(double s, OriginOffset offset) {
        double tan = Math.tan(Math.toRadians(4));
        RenderSettings settings = RenderSettings.builder().size(1, 1).set(RenderKey.MAX_DEPTH, 0).set(RenderKey.ORIGIN_OFFSET, offset)
                .build();
        Quad sheet = new Quad(List.of(new Vec3(0, 0, -1).times(s), new Vec3(0, 0, 1).times(s), new Vec3(2, 2 * tan, 1).times(s),
                new Vec3(2, 2 * tan, -1).times(s)));
        Scene scene = new Scene("wedge at scale " + s, new CameraSpec(new Vec3(0, 1, 1), Vec3.ZERO, Vec3.Y, 60, FovAxis.HORIZONTAL),
                settings,
                TestScenes.objects(new Plane(Vec3.Y, 0), WHITE, sheet, WHITE),
                List.of(new PointLight(new Vec3(1, 3, 0.1).times(s), Color.WHITE, Attenuation.NONE)), null, 0);
        RayTracer tracer = new RayTracer(scene, Accelerators.build(Accelerators.best(), scene.shapes()));
        TraceContext ctx = new TraceContext(0);
        int leaks = 0;
        for (int k = 0; k <= 120; k++) {
            double x = s * Math.pow(10, -6 + k / 20.0);
            Ray probe = new Ray(new Vec3(x, 0.5 * x * tan, 0.3 * s), new Vec3(0, -1, 0));
            if (tracer.tracePrimary(probe, ctx).max() > 0) leaks++;
        }
        return leaks;
    }

    @Test
    void aSheetLeaningOnTheFloorLeaksNoLightUnderItWithTheErrorBoundOffset() {
        StringBuilder table = new StringBuilder(String.format(Locale.ROOT,
                "light leaks under a sheet leaning on the floor at 4 degrees (121 probes at x = 1e-6 s .. s):%n%10s %14s %14s %14s%n",
                "scale", "none", "fixed-epsilon", "error-bound"));
        int robust = 0, fixedAtSmallScales = 0;
        for (double s : SCALES) {
            int[] leaks = new int[3];
            for (OriginOffset offset : OriginOffset.values()) leaks[offset.ordinal()] = wedgeLeaks(s, offset);
            table.append(String.format(Locale.ROOT, "%10.0e %14d %14d %14d%n", s, leaks[0], leaks[1], leaks[2]));
            robust += leaks[OriginOffset.ERROR_BOUND.ordinal()];
            if (s <= 1) fixedAtSmallScales += leaks[OriginOffset.FIXED_EPSILON.ordinal()];
        }
        Diagnostics.out().print(table);
        assertEquals(0, robust, "probes under the sheet that see light, with the error-bound offset\n" + table);
        assertTrue(fixedAtSmallScales > 0, "the fixed epsilon (1e-6) is expected to leak light where the gap is thinner than it\n" + table);
    }

    /** The distance of point c from the segment a-b. */
    static double segmentDistance(Vec3 a, Vec3 b, Vec3 c) {
        Vec3 ab = b.minus(a);
        double t = Math.max(0, Math.min(1, c.minus(a).dot(ab) / ab.dot(ab)));
        return a.plus(ab.times(t)).minus(c).length();
    }

    @Test
    void theErrorBoundOffsetShowsNoAcneAndNoLeaksFromAThousandthToAHundredThousand() {
        StringBuilder table = new StringBuilder(
                String.format(Locale.ROOT, "acne and leaks, floor and sphere, %dx%d:%n%10s %-14s %8s %8s %6s %6s%n",
                        W, H, "scale", "offset", "lit", "dark", "acne", "leaks"));
        int robustAcne = 0, robustLeaks = 0, unprotectedAcne = 0, checked = 0;
        for (double s : SCALES) {
            for (OriginOffset offset : OriginOffset.values()) {
                Count c = acneAndLeaks(s, offset);
                table.append(String.format(Locale.ROOT, "%10.0e %-14s %8d %8d %6d %6d%n", s, offset.id(), c.lit(), c.shadowed(), c.acne(),
                        c.leaks()));
                if (offset == OriginOffset.ERROR_BOUND) {
                    robustAcne += c.acne();
                    robustLeaks += c.leaks();
                    checked += c.lit() + c.shadowed();
                }
                if (offset == OriginOffset.NONE) unprotectedAcne += c.acne();
            }
        }
        Diagnostics.out().print(table);
        assertTrue(checked > SCALES.length * W * H / 2, "most pixels must be decidable\n" + table);
        assertEquals(0, robustAcne, "acne pixels with the error-bound offset\n" + table);
        assertEquals(0, robustLeaks, "light-leak pixels with the error-bound offset\n" + table);
        assertTrue(unprotectedAcne > 0, "without an offset, acne is expected\n" + table);
    }
}
