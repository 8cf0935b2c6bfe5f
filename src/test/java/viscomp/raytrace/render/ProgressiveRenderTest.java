package viscomp.raytrace.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.StringReader;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;

import org.junit.jupiter.api.Test;

import viscomp.raytrace.accel.Accelerator;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.scene.Antialiasing;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.Scene;

/** The coarse-to-fine render of {@code view}: its last stage must leave the renderer's image and counts, exactly. */
class ProgressiveRenderTest {
    private static final Duration WAIT = Duration.ofSeconds(60);

    private static Scene scene() {
        return SceneReader.readYaml("determinism.yaml", new StringReader(DeterminismTest.SCENE), Path.of("."));
    }

    private static Scene with(Scene scene, int spp, Antialiasing pattern) {
        return scene.withSettings(scene.settings().toBuilder().set(RenderKey.SAMPLES_PER_PIXEL, spp).set(RenderKey.ANTIALIASING, pattern)
                .set(RenderKey.WIDTH, 37).set(RenderKey.HEIGHT, 29).build());
    }

    @Test
    void theLastStageLeavesTheRenderersImageAndCountsForEverySamplingPattern() throws InterruptedException {
        Scene base = scene();
        Accelerator accelerator = Accelerators.build(AcceleratorKind.BVH, base.shapes());
        Object[][] cases = {{1, Antialiasing.REGULAR}, {1, Antialiasing.JITTERED}, {4, Antialiasing.JITTERED}, {9, Antialiasing.REGULAR},
                {4, Antialiasing.ADAPTIVE}};
        for (Object[] c : cases) {
            Scene scene = with(base, (Integer) c[0], (Antialiasing) c[1]);
            String what = c[0] + " spp " + ((Antialiasing) c[1]).id();
            RenderResult expected = Renderer.render(scene, new RenderOptions(2, AcceleratorKind.BVH), null);
            ProgressiveRender progressive = ProgressiveRender.start(scene, accelerator, 0, 2, null);
            assertTrue(progressive.await(WAIT), what + ": finished");
            assertNull(progressive.failure(), what + ": no failure");
            assertTrue(progressive.isComplete(), what + ": complete");
            assertEquals(progressive.stages().size(), progressive.stagesDone(), what + ": every stage done");
            Film a = expected.film(), b = progressive.film();
            for (int y = 0; y < a.height(); y++) {
                for (int x = 0; x < a.width(); x++) {
                    assertEquals(a.get(x, y), b.get(x, y), what + ": pixel (" + x + ", " + y + ") as the renderer's");
                }
            }
            RayCounters want = expected.stats().counts(), got = progressive.stats().counts();
            assertEquals(want.rays.primary, got.rays.primary, what + ": primary rays as render --stats counts them");
            assertEquals(want.rays.shadow, got.rays.shadow, what + ": shadow rays");
            assertEquals(want.rays.reflection, got.rays.reflection, what + ": reflection rays");
            assertEquals(want.rays.refraction, got.rays.refraction, what + ": refraction rays");
            assertEquals(want.tests.primitive, got.tests.primitive, what + ": primitive tests");
            assertEquals(expected.stats().adaptiveRefinedPixels(), progressive.stats().adaptiveRefinedPixels(), what + ": refined pixels");
        }
    }

    @Test
    void theFirstStagePaintsOneRayOverEachBlockOfSixteenPixels() throws InterruptedException {
        Scene scene = with(scene(), 1, Antialiasing.REGULAR);
        List<ProgressiveRender.Stage> stages = ProgressiveRender.stages(scene.settings());
        assertEquals(16, stages.get(0).block(), "coarsest first: " + stages);
        assertEquals(1, stages.get(stages.size() - 1).block(), "full resolution last");
        assertEquals(List.of(16, 8, 4, 2, 1), stages.stream().map(ProgressiveRender.Stage::block).toList(),
                "1 spp: no supersampling stage");
        assertEquals(6, ProgressiveRender.stages(with(scene, 4, Antialiasing.JITTERED).settings()).size(), "4 spp: a sixth stage");
    }

    @Test
    void cancellingStopsTheWorkBeforeThePictureIsComplete() throws InterruptedException {
        Scene big = scene().withSettings(scene().settings().toBuilder().size(400, 300).set(RenderKey.SAMPLES_PER_PIXEL, 16).build());
        ProgressiveRender r = ProgressiveRender.start(big, Accelerators.build(AcceleratorKind.NONE, big.shapes()), 0, 2, null);
        assertTrue(r.cancelAndWait(Duration.ofSeconds(5)), "the threads stop within seconds of cancel()");
        assertFalse(r.isComplete(), "a cancelled render is not complete");
        assertNull(r.stats(), "and has no stats");
        assertTrue(Double.isNaN(r.millis()));
    }
}
