package viscomp.raytrace.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.raytrace.TestScenes;
import viscomp.raytrace.TestScenes.AxisPlane;
import viscomp.raytrace.TestScenes.AxisSquare;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.geometry.Sphere;
import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.material.Fresnel;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.material.RefractiveIndex;
import viscomp.raytrace.math.Bounds;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;
import viscomp.raytrace.scene.SceneObject;

/**
 * Media that nest ({@link Media}): n1 is the medium a ray is in, n2 the one it enters, for glass in glass, glass on
 * water, three spheres one inside the other, and a liquid touching its glass; Beer-Lambert absorption on the way.
 */
@Tag("raytrace-recursion")
class NestedMediaTest {
    /** A pure dielectric: only transparent, weighted by the exact Fresnel equations. */
    private static Material dielectric(String name, double n) {
        return Material.builder(name).transparent(Color.WHITE).ior(RefractiveIndex.constant(n)).fresnel(Fresnel.Form.EXACT).build();
    }

    /** Only refraction (no Fresnel reflection): one path through the media, so every crossing is on it. */
    private static Material refractOnly(String name, double n) {
        return Material.builder(name).transparent(Color.WHITE).ior(RefractiveIndex.constant(n)).build();
    }

    /** A test double: the slab lo < y < hi, closed (its top's normal is +y, its bottom's -y), unbounded in x and z. */
    record Slab(double lo, double hi) implements Shape {
        @Override
        public int primitiveCount() { return 2; }

        @Override
        public Bounds bounds() { return Bounds.INFINITE; }

        @Override
        public boolean intersect(int primitive, Ray ray, double tMin, Hit hit) {
            double dy = ray.direction().y();
            if (dy == 0) return false;
            double t = ((primitive == 0 ? hi : lo) - ray.origin().y()) / dy;
            if (!(t > tMin && t < hit.t)) return false;
            hit.t = t;
            hit.primitive = primitive;
            return true;
        }

        @Override
        public void surface(Ray ray, Hit hit, SurfacePoint out) {
            Vec3 p = ray.at(hit.t);
            out.set(p, hit.primitive == 0 ? Vec3.Y : Vec3.Y.negated(), p.x(), p.z(), Vec3.X, Vec3.Z);
        }
    }

    private record Crossing(int depth, int object, double n1, double n2, Vec3 point, Vec3 direction) {}

    /** Traces one primary ray and returns the transparent surfaces it (and its children) crossed, in order. */
    private static List<Crossing> crossings(Scene scene, Ray ray) {
        RayTracer tracer = new RayTracer(scene, Accelerators.build(AcceleratorKind.NONE, scene.shapes()));
        List<Crossing> log = new ArrayList<>();
        tracer.crossingLog = (depth, object, n1, n2, point, direction) -> log.add(new Crossing(depth, object, n1, n2, point, direction));
        tracer.tracePrimary(ray, new TraceContext(scene.settings().maxDepth()));
        return log;
    }

    private static Scene scene(RenderSettings settings, List<SceneObject> objects) {
        return TestScenes.scene(TestScenes.camera(new Vec3(0, 0, 6), Vec3.ZERO), settings, objects, List.of());
    }

    /** Sixteen emissive squares of different colours on the wall z = -3: a pattern that shows where refracted rays land. */
    private static List<Object> wall() {
        List<Object> pairs = new ArrayList<>();
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++) {
                pairs.add(new AxisSquare(2, -3, -3 + 2 * i, -3 + 2 * j, 1));
                pairs.add(TestScenes.emissive(new Color(0.2 + 0.2 * i, 0.2 + 0.2 * j, 0.9 - 0.2 * i)));
            }
        }
        return pairs;
    }

    @Test
    void aSphereInsideASphereOfTheSameIndexIsInvisible() {
        Material glass = dielectric("glass", 1.5);
        List<Object> without = wall();
        without.addAll(List.of(new Sphere(Vec3.ZERO, 1.5, SphereIntersector.GEOMETRIC), glass));
        List<Object> with = new ArrayList<>(without);
        with.addAll(List.of(new Sphere(new Vec3(0.3, 0.2, 0.1), 0.8, SphereIntersector.GEOMETRIC), dielectric("glass too", 1.5)));
        RenderSettings s = RenderSettings.builder().size(64, 64).set(RenderKey.MAX_DEPTH, 8).build();
        Film a = TestScenes.render(scene(s, TestScenes.objects(without.toArray()))).film();
        Film b = TestScenes.render(scene(s, TestScenes.objects(with.toArray()))).film();
        int differing = 0, worst = 0;
        for (int y = 0; y < 64; y++) {
            for (int x = 0; x < 64; x++) {
                Color ca = a.get(x, y), cb = b.get(x, y);
                double[] pa = {ca.r(), ca.g(), ca.b()}, pb = {cb.r(), cb.g(), cb.b()};
                for (int k = 0; k < 3; k++) {
                    int d = Math.abs(Math.round(255 * (float) pa[k]) - Math.round(255 * (float) pb[k]));
                    worst = Math.max(worst, d);
                    if (d > 1) differing++;
                }
            }
        }
        assertEquals(0, differing, "pixel channels that differ by more than rounding (worst " + worst + " of 255)");
    }

    @Test
    void glassOnWaterOnAirBendsAsSnellsLawSaysForEachPairAndTouchingSurfacesNeedNoGap() {
        // Glass 1 < y < 2 resting on water 0 < y < 1: the glass's bottom and the water's top are the same plane y = 1.
        Scene scene = scene(TestScenes.settings(1, 1), TestScenes.objects(new Slab(1, 2), refractOnly("glass", 1.5), new Slab(0, 1),
                refractOnly("water", 1.333), new AxisPlane(1, -5), TestScenes.emissive(Color.WHITE)));
        double angle = Math.toRadians(40);
        List<Crossing> log = crossings(scene, new Ray(new Vec3(0, 3, 0), new Vec3(Math.sin(angle), -Math.cos(angle), 0)));
        assertEquals(3, log.size(), "air to glass, glass to water (one crossing, no air between), water to air: " + log);
        double[][] pairs = {{1, 1.5}, {1.5, 1.333}, {1.333, 1}};
        for (int i = 0; i < 3; i++) {
            assertEquals(pairs[i][0], log.get(i).n1(), 0, "n1 at crossing " + i);
            assertEquals(pairs[i][1], log.get(i).n2(), 0, "n2 at crossing " + i);
            Vec3 in = log.get(i).direction();
            Vec3 out = i < 2 ? log.get(i + 1).direction() : null;
            if (out != null) {
                assertEquals(pairs[i][0] * Math.abs(in.x()), pairs[i][1] * Math.abs(out.x()), 1e-12,
                        "n1 sin(theta1) = n2 sin(theta2) at crossing " + i + " (the normal is y: sin is |x|)");
            }
        }
        assertEquals(1, log.get(1).point().y(), 1e-12, "the glass-to-water crossing is on the shared plane");
    }

    @Test
    void theIndicesAtEachOfSixHitsThroughThreeNestedSpheresAreExact() {
        Scene scene = scene(RenderSettings.builder().size(1, 1).set(RenderKey.MAX_DEPTH, 10).build(),
                TestScenes.objects(new Sphere(Vec3.ZERO, 3, SphereIntersector.GEOMETRIC), refractOnly("outer", 1.2),
                        new Sphere(Vec3.ZERO, 2, SphereIntersector.GEOMETRIC), refractOnly("middle", 1.4),
                        new Sphere(Vec3.ZERO, 1, SphereIntersector.GEOMETRIC), refractOnly("inner", 1.6), new AxisPlane(2, -10),
                        TestScenes.emissive(Color.WHITE)));
        List<Crossing> log = crossings(scene, new Ray(new Vec3(0.3, 0.1, 6), new Vec3(0, 0, -1)));
        double[][] expected = {{1, 1.2}, {1.2, 1.4}, {1.4, 1.6}, {1.6, 1.4}, {1.4, 1.2}, {1.2, 1}};
        assertEquals(6, log.size(), "in through three surfaces and out through three: " + log);
        for (int i = 0; i < 6; i++) {
            assertEquals(expected[i][0], log.get(i).n1(), 0, "n1 at hit " + (i + 1));
            assertEquals(expected[i][1], log.get(i).n2(), 0, "n2 at hit " + (i + 1));
            assertEquals(i, log.get(i).depth(), "one recursion level a hit");
        }
    }

    @Test
    void inTheGlassOfWaterSceneARayPassesFromGlassStraightIntoWater() throws Exception {
        // scenes/glass-of-water.yaml: the water's side is the glass's inner wall (radius 0.9), the same triangles.
        Path file = Path.of("scenes/glass-of-water.yaml");
        Scene scene = SceneReader.read(file);
        List<Crossing> log = crossings(scene, new Ray(new Vec3(-3, 1.0, 0.2), new Vec3(1, 0, 0)));
        List<Crossing> atInnerWall = log.stream().filter(c -> Math.abs(Math.hypot(c.point().x(), c.point().z()) - 0.9) < 0.005).toList(); // facets: within 0.002
        assertTrue(!atInnerWall.isEmpty(), "the ray reaches the inner wall: " + log);
        Crossing first = atInnerWall.get(0);
        assertEquals(List.of(1.5, 1.333), List.of(first.n1(), first.n2()), "glass to water, no air between: " + log);
        for (Crossing c : atInnerWall) {
            assertTrue(c.n1() != 1 && c.n2() != 1, "no crossing at the inner wall involves air: " + c);
        }
    }

    @Test
    void theSingleIndexCaseIsUnchanged() {
        // One glass sphere in air: 1 to n going in, n to 1 coming out, as the lecture's raytrace(v, d) has it.
        Scene scene = scene(TestScenes.settings(1, 1), TestScenes.objects(new Sphere(Vec3.ZERO, 1, SphereIntersector.GEOMETRIC),
                refractOnly("glass", 1.5), new AxisPlane(2, -10), TestScenes.emissive(Color.WHITE)));
        List<Crossing> log = crossings(scene, new Ray(new Vec3(0.2, 0, 6), new Vec3(0, 0, -1)));
        assertEquals(2, log.size(), log.toString());
        assertEquals(List.of(1.0, 1.5, 1.5, 1.0), List.of(log.get(0).n1(), log.get(0).n2(), log.get(1).n1(), log.get(1).n2()));
    }

    @Test
    void beerLambertAbsorbsAlongThePathInsideTheMedium() {
        // Half of the red and a quarter of the green are left after 1 unit; the ray travels 2 units of it, head on.
        Material ink = Material.builder("ink").transparent(Color.WHITE).ior(RefractiveIndex.constant(1.4))
                .absorption(new Color(0.5, 0.25, 1), 1).build();
        Scene scene = scene(TestScenes.settings(1, 1),
                TestScenes.objects(new Slab(0, 2), ink, new AxisPlane(1, -1), TestScenes.emissive(Color.WHITE)));
        RayTracer tracer = new RayTracer(scene, Accelerators.build(AcceleratorKind.NONE, scene.shapes()));
        Color c = tracer.tracePrimary(new Ray(new Vec3(0, 3, 0), new Vec3(0, -1, 0)), new TraceContext(5));
        assertEquals(0.25, c.r(), 1e-12, "0.5^2");
        assertEquals(0.0625, c.g(), 1e-12, "0.25^2");
        assertEquals(1, c.b(), 1e-12, "blue passes");
        assertTrue(Material.builder("clear").transparent(Color.WHITE).build().isOnlyTransparent());
    }

    @Test
    void aMediumOfIndexOneInAirIsNoSurfaceButStillAbsorbs() {
        // Index-matched with the air: passed without spending a recursion level (max depth 0 would stop a refracted ray).
        Material tinted = Material.builder("tinted air").transparent(Color.WHITE).absorption(new Color(0.5, 0.5, 0.5), 2).build();
        Scene scene = scene(RenderSettings.builder().size(1, 1).set(RenderKey.MAX_DEPTH, 0).build(),
                TestScenes.objects(new Slab(0, 2), tinted, new AxisPlane(1, -1), TestScenes.emissive(Color.WHITE)));
        RayTracer tracer = new RayTracer(scene, Accelerators.build(AcceleratorKind.NONE, scene.shapes()));
        Color c = tracer.tracePrimary(new Ray(new Vec3(0, 3, 0), new Vec3(0, -1, 0)), new TraceContext(0));
        assertEquals(0.5, c.r(), 1e-12, "2 units where half is left after 2");
    }
}
