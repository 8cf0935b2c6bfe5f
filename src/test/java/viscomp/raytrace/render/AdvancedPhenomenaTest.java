package viscomp.raytrace.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.StringReader;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;

import viscomp.raytrace.TestScenes;
import viscomp.raytrace.TestScenes.AxisPlane;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.material.BumpMap;
import viscomp.raytrace.material.WaveHeights;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.CameraSpec;
import viscomp.raytrace.scene.Fog;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;

/** The slides' "Advanced phenomena" (soft shadows, fog, frequency-dependent refraction), bump mapping and adaptive supersampling. */
class AdvancedPhenomenaTest {
    private static Scene yaml(String text) { return SceneReader.readYaml("t.yaml", new StringReader(text), Path.of(".")); }

    @Test
    void fogBlendsTowardsItsColourByTheExtinctionOverTheDistance() {
        // Looking straight down at a white glowing floor 2 below: c = e^(-2 density) white + (1 - e^(-2 density)) fog.
        CameraSpec cam = new CameraSpec(new Vec3(0, 2, 0), Vec3.ZERO, Vec3.Z, 1, FovAxis.HORIZONTAL);
        Fog fog = new Fog(new Color(0.5, 0, 0), 0.3);
        Scene scene = new Scene("fog", cam, RenderSettings.builder().size(1, 1).build(),
                TestScenes.objects(new AxisPlane(1, 0), TestScenes.emissive(Color.WHITE)), List.of(), fog, 0);
        Color c = TestScenes.render(scene).film().get(0, 0);
        double f = Math.exp(-0.3 * 2);
        // The film keeps floats: within 2^-24 (relative) of the double the ray tracer computed.
        assertEquals(f + (1 - f) * 0.5, c.r(), 1e-7, "red: the floor's 1 and the fog's 0.5");
        assertEquals(f, c.g(), 1e-7, "green: the floor's 1, the fog's 0");
        Scene sky = new Scene("fog", new CameraSpec(new Vec3(0, 2, 0), new Vec3(0, 4, 0), Vec3.Z, 1, FovAxis.HORIZONTAL),
                RenderSettings.builder().size(1, 1).build(), TestScenes.objects(new AxisPlane(1, 0), TestScenes.emissive(Color.WHITE)),
                List.of(), fog, 0);
        assertEquals(fog.color(), TestScenes.render(sky).film().get(0, 0), "a ray that hits nothing sees the fog");
    }

    @Test
    void anAreaLightCastsAPenumbraBetweenFullShadowAndFullLight() {
        // A square occluder over a floor, a 2 x 2 area light above: points under the middle are dark, far away lit, the edge in between.
        Scene scene = yaml("""
                camera: {eye: [0, 6, 0.01], lookAt: [0, 0, 0], fov: 90}
                render: {width: 60, height: 60}
                materials: {floor: {diffuse: 1}, roof: {diffuse: 0}}
                lights: [{area: {corner: [-1, 4, -1], edgeU: [2, 0, 0], edgeV: [0, 0, 2], color: 1, samples: 4}}]
                shapes:
                  - plane: {normal: [0, 1, 0], material: floor}
                  - quad: {corners: [[-1, 2, -1], [1, 2, -1], [1, 2, 1], [-1, 2, 1]], material: roof}
                """);
        RenderResult r = TestScenes.render(scene);
        double centre = r.film().get(30, 30).r(), corner = r.film().get(2, 30).r();
        double min = 1, max = 0;
        int penumbra = 0;
        for (int x = 0; x < 60; x++) {
            double v = r.film().get(x, 30).r();
            min = Math.min(min, v);
            max = Math.max(max, v);
            if (v > 0.05 * corner && v < 0.95 * corner) penumbra++;
        }
        assertEquals(0, centre, 1e-12, "the point under the middle of the occluder sees none of the light");
        assertTrue(corner > 0, "the edge of the image is lit");
        assertTrue(penumbra >= 6, "a soft shadow has a penumbra of partly lit pixels along a row; found " + penumbra);
        // Every pixel sees the floor (16 shadow rays, one a light sample) or the black roof (16 samples skipped: it takes no light).
        assertEquals(16L * 60 * 60, r.stats().counts().rays.shadow + r.stats().counts().skipped.shadowRaysNoContribution,
                "4 x 4 light samples a pixel");
        assertTrue(r.stats().counts().skipped.shadowRaysNoContribution > 0 && r.stats().counts().rays.shadow % 16 == 0);
    }

    @Test
    void aDispersivePrismSplitsWhiteLightIntoBandsBentByTheirOwnIndex() {
        // A glass slab, tilted; behind it a white glowing wall: the wavelength bands refract apart.
        String prism = """
                camera: {eye: [0, 0, 4], lookAt: [0, 0, 0], fov: 30}
                render: {width: 40, height: 4, wavelengthBands: 7, maxDepth: 4}
                materials:
                  flint: {transparent: 1, ior: {cauchy: [1.6, 0.08]}}
                  screen: {emission: 1}
                shapes:
                  - polygon: {vertices: [[-2, -2, 0.5], [2, -2, 0.5], [2, 2, 0.5], [-2, 2, 0.5]], material: flint, transform: [{rotate: {axis: [0, 1, 0], degrees: 50}}]}
                  - quad: {corners: [[-0.05, -5, -3], [5, -5, -3], [5, 5, -3], [-0.05, 5, -3]], material: screen}
                """;
        RenderResult r = TestScenes.render(yaml(prism));
        assertEquals(40 * 4 * 7, r.stats().counts().rays.refraction,
                "each primary ray entering the dispersive glass splits into 7 band rays");
        // Near the edge of the glowing screen some bands land on it and some miss: coloured pixels.
        boolean coloured = false;
        for (int x = 0; x < 40; x++) {
            Color c = r.film().get(x, 2);
            if (Math.abs(c.r() - c.b()) > 0.2) coloured = true;
        }
        assertTrue(coloured, "at the screen's edge the bands separate into colours");
        RenderResult white = TestScenes.render(yaml(prism.replace("cauchy: [1.6, 0.08]", "cauchy: [1.6, 0]")));
        for (int x = 0; x < 40; x++) {
            Color c = white.film().get(x, 2);
            assertEquals(c.r(), c.b(), 1e-9, "without dispersion (B = 0) no colour appears, pixel " + x);
        }
        assertEquals(40 * 4, white.stats().counts().rays.refraction, "without dispersion there is no split: one refraction ray a pixel");
    }

    @Test
    void aBumpMapBendsTheNormalByTheHeightsSlopeAndAFlatOneLeavesIt() {
        SurfacePoint sp = new SurfacePoint();
        // h = 0.5 sin(2 pi s) sin(2 pi t) with f = 1: at (s, t) = (0, 0.25) dh/ds = pi, dh/dt = 0.
        sp.set(Vec3.ZERO, Vec3.Z, 0, 0.25, Vec3.X, Vec3.Y);
        new BumpMap(new WaveHeights(1), 0.1).apply(sp);
        Vec3 expected = new Vec3(-0.1 * Math.PI, 0, 1).normalized();
        assertEquals(0, sp.shadingNormal.minus(expected).length(), 1e-4,
                "N' = N - scale dh/ds dP/ds: expected " + expected + ", saw " + sp.shadingNormal);
        SurfacePoint flat = new SurfacePoint();
        flat.set(Vec3.ZERO, Vec3.Z, 0.3, 0.7, Vec3.X, Vec3.Y);
        new BumpMap(new WaveHeights(1), 0).apply(flat);
        assertEquals(Vec3.Z, flat.shadingNormal, "a bump scale of 0 leaves the normal alone");
    }

    @Test
    void adaptiveSupersamplingRefinesOnlyAtEdgesAndCountsItsRays() {
        String text = """
                camera: {eye: [0, 0, 5], lookAt: [0, 0, 0], fov: 40}
                render: {width: 40, height: 30, samplesPerPixel: 16, antialiasing: adaptive, adaptiveThreshold: 0.1}
                materials: {glow: {emission: 1}}
                shapes:
                  - sphere: {radius: 1, material: glow}
                """;
        RenderResult r = TestScenes.render(yaml(text));
        long refined = r.stats().adaptiveRefinedPixels();
        assertTrue(refined > 0 && refined < 40 * 30 / 4, "only pixels along the sphere's outline are refined: " + refined);
        assertEquals(40 * 30 + refined * 16, r.stats().counts().rays.primary, "one centre ray a pixel, 16 more where refined");
        RenderResult flat = TestScenes.render(yaml(text.replace("radius: 1,", "radius: 100,")));
        assertEquals(0, flat.stats().adaptiveRefinedPixels(), "an image of one flat colour needs no refinement");
    }
}
