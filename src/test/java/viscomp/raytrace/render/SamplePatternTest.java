package viscomp.raytrace.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.TestScenes;
import viscomp.raytrace.TestScenes.AxisSquare;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.RandomStream;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.Antialiasing;
import viscomp.raytrace.scene.CameraSpec;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;

@Tag("raytrace-antialias")
class SamplePatternTest {
    @Test
    @Graded(lab = "raytrace-antialias", points = 1, hint = "Step 1: a regular k x k grid over the pixel, one sample in the middle of each cell")
    void theRegularGridPutsOneSampleAtTheCentreOfEachCell() {
        double[] o = new double[2 * 9];
        SamplePattern.regular(3, o);
        for (int j = 0; j < 3; j++) {
            for (int i = 0; i < 3; i++) {
                int s = j * 3 + i;
                assertEquals((i + 0.5) / 3, o[2 * s], 1e-15, "x offset of sample " + s + " (cell " + i + ", " + j + ") of a 3 x 3 grid");
                assertEquals((j + 0.5) / 3, o[2 * s + 1], 1e-15,
                        "y offset of sample " + s + " (cell " + i + ", " + j + ") of a 3 x 3 grid");
            }
        }
        double[] one = new double[2];
        SamplePattern.regular(1, one);
        assertEquals(0.5, one[0], "one sample: the pixel centre");
        assertEquals(0.5, one[1], "one sample: the pixel centre");
    }

    @Test
    @Graded(lab = "raytrace-antialias", points = 1, hint = "Step 2: jittered sampling keeps one sample inside each cell, at a random place")
    void jitteredSamplesStayOneInEachCellButMoveWithinIt() {
        double[] o = new double[2 * 16];
        SamplePattern.jittered(4, new RandomStream(7), o);
        double spreadX = 0, spreadY = 0;
        for (int j = 0; j < 4; j++) {
            for (int i = 0; i < 4; i++) {
                int s = j * 4 + i;
                double x = o[2 * s], y = o[2 * s + 1];
                assertTrue(x >= i / 4.0 && x < (i + 1) / 4.0 && y >= j / 4.0 && y < (j + 1) / 4.0,
                        "sample " + s + " at (" + x + ", " + y + ") should lie in cell (" + i + ", " + j + ") of the 4 x 4 grid");
                spreadX += Math.abs(x - (i + 0.5) / 4);
                spreadY += Math.abs(y - (j + 0.5) / 4);
            }
        }
        // Each axis on its own: a sample may not keep the cell centre's x or its y.
        assertTrue(spreadX > 0.25,
                "jittered samples should move in x within their cells (total x distance from the cell centres " + spreadX + ")");
        assertTrue(spreadY > 0.25,
                "jittered samples should move in y within their cells (total y distance from the cell centres " + spreadY + ")");
    }

    @Test
    void aPixelHalfCoveredByAnEdgeGetsHalfTheColourWithSupersampling() {
        // A 2x1 image of a white glowing square whose edge x = 0 runs exactly through the middle of the image.
        CameraSpec cam = new CameraSpec(new Vec3(0, 0, 5), Vec3.ZERO, Vec3.Y, 20, FovAxis.HORIZONTAL);
        Scene base = TestScenes.scene(cam, RenderSettings.builder().size(3, 1).build(),
                TestScenes.objects(new AxisSquare(2, 0, 5, 0, 5), TestScenes.emissive(Color.WHITE)), List.of());
        // Pixel 1 of 3 is centred on x = 0: half its area shows the square.
        for (Antialiasing aa : new Antialiasing[] {Antialiasing.REGULAR, Antialiasing.JITTERED}) {
            Scene scene = base
                    .withSettings(base.settings().toBuilder().set(RenderKey.SAMPLES_PER_PIXEL, 16).set(RenderKey.ANTIALIASING, aa).build());
            Color c = TestScenes.render(scene).film().get(1, 0);
            assertEquals(0.5, c.r(), 1e-9, aa.id() + " 4 x 4: the middle pixel is half covered by the square, so it should be half white");
            assertEquals(1, TestScenes.render(scene).film().get(2, 0).r(), 1e-9, aa.id() + ": the right pixel is fully covered");
        }
        Color one = TestScenes.render(base).film().get(1, 0);
        assertTrue(one.r() == 0 || one.r() == 1, "with one sample the middle pixel is all or nothing, " + one.r());
    }
}
