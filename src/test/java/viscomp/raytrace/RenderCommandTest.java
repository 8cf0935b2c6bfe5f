package viscomp.raytrace;

import static viscomp.testing.Cli.run;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opentest4j.TestAbortedException;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import viscomp.cli.Main;
import viscomp.testing.Cli;

/** {@code render SCENE ... --out F.png --stats S.json}: the command-line contract of DESIGN.md. */
class RenderCommandTest {
    @TempDir
    Path dir;

    private Path scene(String yaml) throws IOException {
        Path f = dir.resolve("scene.yaml");
        Files.writeString(f, yaml);
        return f;
    }

    private static final String SPHERES = """
            camera: {eye: [0, 1, 4], lookAt: [0, 0.5, 0], fov: 50}
            render: {width: 64, height: 48}
            materials:
              matte: {ambient: 0.1, diffuse: [0.8, 0.5, 0.3]}
            lights:
              - point: {position: [2, 4, 3], color: 1}
            shapes:
              - plane: {normal: [0, 1, 0], material: matte}
              - sphere: {center: [-0.6, 0.5, 0], radius: 0.5, material: matte}
              - sphere: {center: [0.6, 0.5, 0], radius: 0.5, material: matte}
            """;

    @Test
    void renderWritesThePngAndTheStatsWithEveryFieldDesignMdNames() throws IOException {
        Path png = dir.resolve("out/spheres.png"), json = dir.resolve("out/stats.json");
        Cli.Result r = run("render", scene(SPHERES).toString(), "--width", "32", "--height", "24", "--spp", "4", "--threads", "2",
                "--accel", "none", "--max-depth", "2", "--out", png.toString(), "--stats", json.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage image = ImageIO.read(png.toFile());
        assertEquals(32, image.getWidth(), "--width overrides the scene");
        assertEquals(24, image.getHeight());
        JsonNode s = new ObjectMapper().readTree(json.toFile());
        for (String field : new String[] {"scene", "width", "height", "samplesPerPixel", "threads", "accelerator", "primitives",
                "buildMillis", "renderMillis", "rays", "tests"}) {
            assertTrue(s.has(field), "--stats has '" + field + "': " + s);
        }
        for (String ray : new String[] {"primary", "shadow", "reflection", "refraction"}) assertTrue(s.get("rays").has(ray), "rays." + ray);
        assertTrue(s.get("tests").has("primitive") && s.get("tests").has("box"));
        assertEquals(32 * 24 * 4, s.get("rays").get("primary").asLong(), "primary rays: one per sample");
        assertEquals(0, s.get("rays").get("reflection").asLong(), "diffuse spheres: no reflection rays");
        assertEquals(0, s.get("rays").get("refraction").asLong(), "diffuse spheres: no refraction rays");
        assertEquals("none", s.get("accelerator").asText());
        assertEquals(3, s.get("primitives").asLong());
        assertEquals(2, s.get("threads").asInt());
        assertTrue(r.out().contains(png.toString()), r.out());
    }

    @Test
    void aBadSceneExitsWithTwoNamingTheFileAndLineAndLeavesNoOutput() throws IOException {
        Path png = dir.resolve("x.png"), json = dir.resolve("x.json");
        Path bad = scene(SPHERES.replace("radius: 0.5, material: matte}\n  - sphere", "radius: -0.5, material: matte}\n  - sphere"));
        Cli.Result r = run("render", bad.toString(), "--out", png.toString(), "--stats", json.toString());
        assertEquals(2, r.code(), r.out() + r.err());
        assertTrue(r.err().contains("scene.yaml:9:") && r.err().contains("radius"), "file, line and problem: " + r.err());
        assertFalse(Files.exists(png) || Files.exists(json), "no partial output");
        Cli.Result missing = run("render", dir.resolve("nowhere.yaml").toString(), "--out", png.toString());
        assertEquals(2, missing.code(), missing.err());
        assertTrue(missing.err().contains("nowhere.yaml"), missing.err());
    }

    @Test
    void anAcceleratorThatIsNotBuiltOrUnknownIsBadUsage() throws IOException {
        Path png = dir.resolve("x.png");
        for (String accel : new String[] {"bvh", "kdtree", "octree"}) {
            if (viscomp.raytrace.accel.AcceleratorKind.byId(accel) != null
                    && viscomp.raytrace.accel.Accelerators.isAvailable(viscomp.raytrace.accel.AcceleratorKind.byId(accel)))
                continue;
            Cli.Result r = run("render", scene(SPHERES).toString(), "--accel", accel, "--out", png.toString());
            assertEquals(2, r.code(), accel + ": " + r.err());
            assertTrue(r.err().contains("--accel " + accel) && r.err().contains("none"), "names the value and what exists: " + r.err());
            assertFalse(Files.exists(png));
        }
        Cli.Result spp = run("render", scene(SPHERES).toString(), "--spp", "3", "--out", png.toString());
        assertEquals(2, spp.code(), spp.err());
        assertTrue(spp.err().contains("square"), spp.err());
    }

    @Test
    void theCse167FormatRendersFromTheCommandLine() throws IOException {
        Path test = dir.resolve("tiny.test");
        Files.writeString(test, "size 20 10\ncamera 0 0 4 0 0 0 0 1 0 30\nambient .5 0 0\nsphere 0 0 0 1\n");
        Path png = dir.resolve("tiny.png");
        Cli.Result r = run("render", test.toString(), "--out", png.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage image = ImageIO.read(png.toFile());
        assertEquals(127 << 16, image.getRGB(10, 5) & 0xffffff, "ambient 0.5 truncated to 127, as the course's renderer did");
        assertEquals(0, image.getRGB(0, 0) & 0xffffff, "black background");
    }

    /** A mirror and a glass sphere over a lit floor: every kind of ray, and the floor under the spheres in their shadow. */
    private static final String MIRROR_AND_GLASS = """
            camera: {eye: [0, 1.2, 4], lookAt: [0, 0.5, 0], fov: 50}
            render: {width: 40, height: 30, maxDepth: 3}
            materials:
              floor: {ambient: 0.1, diffuse: 0.8}
              mirror: {diffuse: 0.1, reflective: 0.8}
              glass: {transparent: 0.9, ior: 1.5}
            lights:
              - point: {position: [0, 6, 0.5], color: 1}
            shapes:
              - plane: {normal: [0, 1, 0], material: floor}
              - sphere: {center: [-0.6, 0.5, 0], radius: 0.5, material: mirror}
              - sphere: {center: [0.6, 0.5, 0], radius: 0.5, material: glass}
            """;

    /** Renders with {@code flags} into NAME.png and NAME.json and returns the stats. */
    private JsonNode stats(Path scene, String name, String... flags) throws IOException {
        List<String> args = new ArrayList<>(
                List.of("render", scene.toString(), "--threads", "2", "--out", dir.resolve(name + ".png").toString(),
                        "--stats", dir.resolve(name + ".json").toString()));
        args.addAll(List.of(flags));
        Cli.Result r = run(args.toArray(new String[0]));
        // In the student's skeleton the render stops at an unwritten step: this test then waits for it (skipped as not done yet).
        int notDone = r.err().indexOf(Main.NOT_DONE_YET);
        if (r.code() != 0 && notDone >= 0) throw new TestAbortedException(r.err().substring(notDone).strip());
        assertEquals(0, r.code(), args + ": " + r.err());
        return new ObjectMapper().readTree(dir.resolve(name + ".json").toFile());
    }

    @Test
    void noShadowsNoReflectionAndNoRefractionCastNoneOfThoseRaysAndLeaveTheOthers() throws IOException {
        Path scene = scene(MIRROR_AND_GLASS);
        JsonNode all = stats(scene, "all").get("rays");
        for (String kind : new String[] {"shadow", "reflection", "refraction"}) {
            assertTrue(all.get(kind).asLong() > 0, "the scene casts " + kind + " rays: " + all);
        }
        String[][] cases = {{"--no-shadows", "shadow"}, {"--no-reflection", "reflection"}, {"--no-refraction", "refraction"}};
        for (String[] c : cases) {
            JsonNode rays = stats(scene, c[1], c[0]).get("rays");
            assertEquals(0, rays.get(c[1]).asLong(), c[0] + ": no " + c[1] + " rays: " + rays);
            assertEquals(all.get("primary").asLong(), rays.get("primary").asLong(), c[0] + ": primary rays as before");
            if (!c[1].equals("shadow")) assertTrue(rays.get("shadow").asLong() > 0, c[0] + ": shadow rays still cast: " + rays);
        }
        JsonNode none = stats(scene, "none", "--no-shadows", "--no-reflection", "--no-refraction").get("rays");
        assertEquals(all.get("primary").asLong(), none.get("primary").asLong(), "all three off: primary rays as before");
        assertEquals(0, none.get("shadow").asLong() + none.get("reflection").asLong() + none.get("refraction").asLong(),
                "all three off: primary rays only: " + none);
    }

    @Test
    void noShadowsLightsTheFloorUnderTheSphere() throws IOException {
        Path scene = scene(MIRROR_AND_GLASS);
        stats(scene, "shadowed");
        stats(scene, "unshadowed", "--no-shadows");
        BufferedImage shadowed = ImageIO.read(dir.resolve("shadowed.png").toFile());
        BufferedImage unshadowed = ImageIO.read(dir.resolve("unshadowed.png").toFile());
        // The floor around each sphere's foot is in its shadow from the light above: without shadow rays it is lit.
        int brighter = 0, darker = 0;
        for (int y = 0; y < shadowed.getHeight(); y++) {
            for (int x = 0; x < shadowed.getWidth(); x++) {
                int before = shadowed.getRGB(x, y) & 0xff, after = unshadowed.getRGB(x, y) & 0xff;
                if (after > before + 60) brighter++;
                if (after < before) darker++;
            }
        }
        assertTrue(brighter >= 10,
                "--no-shadows: at least 10 shadowed floor pixels lit (blue up by more than 60 of 255), found " + brighter);
        assertEquals(0, darker, "--no-shadows darkens no pixel");
    }
}
