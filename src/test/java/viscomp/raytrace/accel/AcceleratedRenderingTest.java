package viscomp.raytrace.accel;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import viscomp.cli.Main;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.light.Attenuation;
import viscomp.raytrace.light.PointLight;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.render.RenderOptions;
import viscomp.raytrace.render.RenderResult;
import viscomp.raytrace.render.RenderStats;
import viscomp.raytrace.render.Renderer;
import viscomp.raytrace.scene.CameraSpec;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;
import viscomp.raytrace.scene.SceneObject;

/** {@code --accel bvh|kdtree|none}: the same image, the same rays; and exact counts whatever the number of threads. */
@Tag("raytrace-bvh")
class AcceleratedRenderingTest {
    @TempDir
    Path dir;

    static Path sceneFile(String name) {
        return Path.of(System.getProperty("viscomp.project.dir", ".")).resolve("scenes").resolve(name);
    }

    static int[] pixels(RenderResult r) {
        BufferedImage image = r.image();
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    @Test
    void theThreeStructuresRenderTheSameImageWithTheSameRays() {
        // The teapot (a mesh, a plane, a mirror, two lights, jittered supersampling) and the Cornell box (an area light).
        List<Scene> scenes = List.of(
                SceneReader.read(sceneFile("teapot.yaml"))
                        .withSettings(SceneReader.read(sceneFile("teapot.yaml")).settings().toBuilder().size(72, 54).build()),
                SceneReader.read(sceneFile("cornell-box.yaml"))
                        .withSettings(SceneReader.read(sceneFile("cornell-box.yaml")).settings().toBuilder().size(48, 48).build()));
        for (Scene scene : scenes) {
            RenderResult none = Renderer.render(scene, new RenderOptions(2, AcceleratorKind.NONE), null);
            for (AcceleratorKind kind : List.of(AcceleratorKind.BVH, AcceleratorKind.KDTREE)) {
                RenderResult r = Renderer.render(scene, new RenderOptions(2, kind), null);
                assertArrayEquals(pixels(none), pixels(r),
                        scene.name() + ": --accel " + kind.id() + " must give brute force's image, byte for byte");
                RayCounters a = none.stats().counts(), b = r.stats().counts();
                String where = scene.name() + ", --accel " + kind.id() + ": ";
                assertEquals(a.rays.primary, b.rays.primary, where + "primary rays");
                assertEquals(a.rays.shadow, b.rays.shadow, where + "shadow rays");
                assertEquals(a.rays.reflection, b.rays.reflection, where + "reflection rays");
                assertEquals(a.rays.refraction, b.rays.refraction, where + "refraction rays");
                assertTrue(b.tests.primitive * 2 < a.tests.primitive,
                        where + "fewer primitive tests than brute force: " + b.tests.primitive + " against " + a.tests.primitive);
            }
        }
    }

    @Test
    void testCountsAreExactWhateverTheNumberOfThreads() {
        var bunny = AccelScenes.mesh("bunny.off");
        Material clay = Material.builder("clay").ambient(Color.gray(0.1)).diffuse(Color.gray(0.8)).build();
        Scene scene = new Scene("bunny",
                new CameraSpec(new Vec3(0, 0, 2.435), bunny.get(0).bounds().centre(), Vec3.Y, 30, FovAxis.HORIZONTAL),
                RenderSettings.builder().size(64, 64).set(RenderKey.MAX_DEPTH, 0).build(),
                List.of(new SceneObject("bunny", bunny.get(0), clay)),
                List.of(new PointLight(new Vec3(1.5, 2.5, 3), Color.WHITE, Attenuation.NONE)), null, 0);
        for (AcceleratorKind kind : List.of(AcceleratorKind.BVH, AcceleratorKind.KDTREE)) {
            RenderStats one = Renderer.render(scene, new RenderOptions(1, kind), null).stats();
            RenderStats three = Renderer.render(scene, new RenderOptions(3, kind), null).stats();
            assertEquals(one.counts().tests.primitive, three.counts().tests.primitive,
                    kind.id() + ": primitive tests on 1 and on 3 threads");
            assertEquals(one.counts().tests.box, three.counts().tests.box, kind.id() + ": box tests on 1 and on 3 threads");
            assertEquals(one.counts().rays.shadow, three.counts().rays.shadow, kind.id() + ": shadow rays");
            assertTrue(one.counts().rays.shadow > 1000, "the light casts shadow rays: " + one.counts().rays.shadow);
        }
    }

    @Test
    void theRenderCommandSwitchesStructuresWithAccelAndTheStatsNameIt() throws IOException {
        String yaml = """
                camera: {eye: [0, 1.2, 4], lookAt: [0, 0.4, 0], fov: 45}
                render: {width: 40, height: 30}
                materials:
                  matte: {ambient: 0.1, diffuse: [0.8, 0.6, 0.4]}
                lights:
                  - point: {position: [2, 4, 3], color: 1}
                shapes:
                  - plane: {normal: [0, 1, 0], material: matte}
                  - mesh: {file: %s, material: matte, transform: [{scale: 0.02}, {translate: [0, 0, 0]}]}
                """.formatted(sceneFile("meshes/teapot.obj").toAbsolutePath().toString().replace("\\", "/"));
        Path scene = dir.resolve("teapot.yaml");
        Files.writeString(scene, yaml);
        int[] reference = null;
        for (String accel : new String[] {"none", "bvh", "kdtree"}) {
            Path png = dir.resolve(accel + ".png"), json = dir.resolve(accel + ".json");
            StringWriter out = new StringWriter(), err = new StringWriter();
            int code = Main.run(
                    new String[] {"render", scene.toString(), "--accel", accel, "--out", png.toString(), "--stats", json.toString()},
                    new PrintWriter(out), new PrintWriter(err));
            assertEquals(0, code, "--accel " + accel + ": " + err);
            JsonNode stats = new ObjectMapper().readTree(json.toFile());
            assertEquals(accel, stats.get("accelerator").asText(), "the stats name the structure");
            BufferedImage image = ImageIO.read(png.toFile());
            int[] px = image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
            if (reference == null) reference = px;
            else assertArrayEquals(reference, px, "--accel " + accel + " must write brute force's image");
        }
    }
}
