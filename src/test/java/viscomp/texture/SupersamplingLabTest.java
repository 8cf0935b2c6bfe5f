package viscomp.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.HashSet;
import java.util.Set;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;

import viscomp.gl.Counters;
import viscomp.gl.GlExtension;
import viscomp.gl.GlThread;
import viscomp.gl.Snapshots;
import viscomp.grading.junit.Graded;
import viscomp.testing.Images;
import viscomp.texture.SupersamplingLab.Mode;

/**
 * Supersampling against its definition: the picture at k x k the resolution, averaged in k x k blocks.
 * The scene only depends on the view's aspect ratio, so the one-sample picture at k times the size is
 * exactly the supersampled picture before averaging.
 */
@ExtendWith(GlExtension.class)
@Tag("supersampling")
class SupersamplingLabTest {
    static final int SIZE = 96;
    /** A block of the frame inside the star (centre about (46, 41), radius 15, in a 96 x 96 frame). */
    static final int STAR_X0 = 37, STAR_Y0 = 32, STAR_X1 = 56, STAR_Y1 = 51;
    /** A block of the far floor, left of the star, just below the horizon (row 46). */
    static final int FLOOR_X0 = 0, FLOOR_Y0 = 47, FLOOR_X1 = 28, FLOOR_Y1 = 56;

    private static BufferedImage snapshot(GlThread gl, Mode mode, int size) {
        return Snapshots.render(gl, new SupersamplingLab(), mode, size, size);
    }

    /** The k x k block average of an image k times the size, rounded as GL rounds to 8 bits. */
    private static BufferedImage blockAverage(BufferedImage big, int k) {
        int w = big.getWidth() / k, h = big.getHeight() / k;
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int r = 0, g = 0, b = 0;
                for (int j = 0; j < k; j++) {
                    for (int i = 0; i < k; i++) {
                        int rgb = big.getRGB(k * x + i, k * y + j);
                        r += Images.r(rgb);
                        g += Images.g(rgb);
                        b += Images.b(rgb);
                    }
                }
                float n = k * k;
                out.setRGB(x, y, Math.round(r / n) << 16 | Math.round(g / n) << 8 | Math.round(b / n));
            }
        }
        return out;
    }

    private static int distinctColours(BufferedImage image, int x0, int y0, int x1, int y1) {
        Set<Integer> colours = new HashSet<>();
        for (int y = y0; y < y1; y++) for (int x = x0; x < x1; x++) colours.add(image.getRGB(x, y) & 0xffffff);
        return colours.size();
    }

    @Test
    @Graded(lab = "supersampling", points = 2, hint = "Steps 1 and 2: draw at k x k the resolution, then average each k x k block")
    void aSupersampledPictureIsTheBlockAverageOfThePictureAtKTimesTheResolution(GlThread gl) {
        for (Mode mode : new Mode[] {Mode.SUPERSAMPLE_2X2, Mode.SUPERSAMPLE_4X4}) {
            BufferedImage expected = blockAverage(snapshot(gl, Mode.ONE_SAMPLE, SIZE * mode.k), mode.k);
            Images.assertSimilar(expected, snapshot(gl, mode, SIZE), 1, 0, "supersampling-" + mode.id() + "-block-average");
        }
    }

    @Test
    @Graded(lab = "supersampling", points = 1, hint = "Step 2: average the supersamples")
    void supersamplingBlursTheEdgesButLeavesCoherentAreasUnchanged(GlThread gl) {
        BufferedImage one = snapshot(gl, Mode.ONE_SAMPLE, SIZE);
        BufferedImage sixteen = snapshot(gl, Mode.SUPERSAMPLE_4X4, SIZE);
        int before = distinctColours(one, STAR_X0, STAR_Y0, STAR_X1, STAR_Y1);
        int after = distinctColours(sixteen, STAR_X0, STAR_Y0, STAR_X1, STAR_Y1);
        assertTrue(before <= 3, "one sample a pixel: the star is black and white only (and sky), saw " + before + " colours");
        assertTrue(after >= 12, "16 samples a pixel: the star's edges take in-between greys, expected at least 12 colours, saw " + after);
        // The sky above the star is one colour: averaging 16 equal samples leaves it as it was.
        for (int x = 0; x < SIZE; x += 5) {
            assertEquals(one.getRGB(x, 3), sixteen.getRGB(x, 3), "sky pixel (" + x + ", 3) with 1 and with 16 samples");
        }
    }

    @Test
    void msaaSmoothsPolygonEdgesButShadesTheFloorOnceAPixel(GlThread gl) {
        SupersamplingLab probe = new SupersamplingLab();
        int maxSamples = gl.call(g -> {
            probe.init(g);
            probe.dispose(g);
            return probe.maxSamples();
        });
        BufferedImage one = snapshot(gl, Mode.ONE_SAMPLE, SIZE);
        BufferedImage msaa = snapshot(gl, Mode.MSAA_4X, SIZE);
        if (maxSamples < 2) {
            Images.assertSimilar(one, msaa, 0, 0, "supersampling-no-msaa-falls-back-to-one-sample");
            return;
        }
        assertTrue(distinctColours(msaa, STAR_X0, STAR_Y0, STAR_X1, STAR_Y1) >= 4,
                "MSAA (" + Math.min(4, maxSamples) + " samples): the star's polygon edges take in-between greys");
        // Inside the floor polygon every sample is covered: MSAA runs the shader once, at the pixel's centre,
        // so the checkerboard is the one-sample picture exactly, aliasing and all.
        Images.assertSimilar(one.getSubimage(FLOOR_X0, FLOOR_Y0, FLOOR_X1 - FLOOR_X0, FLOOR_Y1 - FLOOR_Y0),
                msaa.getSubimage(FLOOR_X0, FLOOR_Y0, FLOOR_X1 - FLOOR_X0, FLOOR_Y1 - FLOOR_Y0), 1, 0, "supersampling-msaa-floor");
        BufferedImage sixteen = snapshot(gl, Mode.SUPERSAMPLE_4X4, SIZE);
        int differ = 0;
        for (int y = FLOOR_Y0; y < FLOOR_Y1; y++) {
            for (int x = FLOOR_X0; x < FLOOR_X1; x++) if (Images.channelDistance(one.getRGB(x, y), sixteen.getRGB(x, y)) > 40) differ++;
        }
        assertTrue(differ > 20, "supersampling does change the far floor (it averages 16 shaded samples): " + differ + " pixels differ");
    }

    @Test
    void oneSampleDrawsStraightIntoTheFrameAndSupersamplingKeepsItsFramebuffer(GlThread gl) {
        SupersamplingLab lab = new SupersamplingLab();
        try (var run = OffscreenLab.open(gl, lab, Mode.ONE_SAMPLE, 32, 32)) {
            run.draw(4);
            assertEquals(0, lab.counters().get(SupersamplingLab.FRAMEBUFFER_ALLOCATIONS), "framebuffers made for one sample a pixel");
            assertEquals(4, lab.counters().get(Counters.PASSES_DRAWN), "passes for 4 frames of one sample: the scene only");

            lab.counters().reset();
            run.selectMode(Mode.SUPERSAMPLE_4X4);
            run.draw(5);
            assertEquals(1, lab.counters().get(SupersamplingLab.FRAMEBUFFER_ALLOCATIONS), "framebuffers made for 5 frames at 4 x 4");
            assertEquals(10, lab.counters().get(Counters.PASSES_DRAWN), "passes for 5 frames at 4 x 4: scene and average");

            run.selectMode(Mode.SUPERSAMPLE_2X2);
            run.draw(2);
            assertEquals(2, lab.counters().get(SupersamplingLab.FRAMEBUFFER_ALLOCATIONS), "a new size for 2 x 2, made once");
        }
    }

    @Test
    void zoomDrawsEachPixelAsASquare(GlThread gl) {
        SupersamplingLab lab = new SupersamplingLab();
        lab.setZoom(4);
        BufferedImage zoomed = Snapshots.render(gl, lab, Mode.ONE_SAMPLE, SIZE, SIZE);
        BufferedImage small = snapshot(gl, Mode.ONE_SAMPLE, SIZE / 4);
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                Images.assertPixel(zoomed, x, y, small.getRGB(x / 4, y / 4) & 0xffffff, 0,
                        "zoom 4: pixel (" + x + ", " + y + ") repeats pixel (" + x / 4 + ", " + y / 4
                                + ") of the picture at a quarter size");
            }
        }
    }
}
