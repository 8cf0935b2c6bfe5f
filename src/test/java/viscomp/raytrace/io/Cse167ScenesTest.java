package viscomp.raytrace.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.camera.Camera;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.render.Film;
import viscomp.raytrace.render.RayTracer;
import viscomp.raytrace.render.RenderOptions;
import viscomp.raytrace.render.RenderResult;
import viscomp.raytrace.render.Renderer;
import viscomp.raytrace.render.TraceContext;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;
import viscomp.testing.Images;
import viscomp.testing.Diagnostics;

/**
 * The CSE167 course's scenes against that course's own images, read in place from ../shared/data/cse167
 * (never copied into this repository; {@code -Dviscomp.cse167=DIR} points elsewhere). The seven graded
 * scenes must pass the course's grader: at most 1000 pixels more than 4/255 off, outside the watermark mask.
 */
class Cse167ScenesTest {
    /** The grader's budget. */
    static final int MAX_HOT_PIXELS = 1000;
    static final int HOT_THRESHOLD = 4;
    /** While only brute force exists, the 100,000-triangle dragon is checked on every n-th row (all rows with an accelerator). */
    static final int BRUTE_FORCE_ROW_STRIDE = 24;

    static Path dir;
    static BufferedImage mask;

    static Path cse167Dir() {
        String explicit = System.getProperty("viscomp.cse167");
        if (explicit != null) return Path.of(explicit);
        String project = System.getProperty("viscomp.project.dir", ".");
        return Path.of(project).toAbsolutePath().getParent().resolve("shared/data/cse167");
    }

    @BeforeAll
    static void findTheCourseFiles() throws IOException {
        dir = cse167Dir();
        if (present()) mask = ImageIO.read(dir.resolve("grader-ref/watermark_mask.png").toFile());
    }

    static boolean present() {
        return Files.isDirectory(dir.resolve("scenes")) && Files.isDirectory(dir.resolve("grader-ref"));
    }

    /** Per test, not per class: a class skipped in @BeforeAll shows as "0 tests" and its reason is lost. */
    @BeforeEach
    void skipWithoutTheCourseFiles() {
        Assumptions.assumeTrue(present(),
                "CSE167 check skipped: no course scenes at " + dir
                        + " (set -Dviscomp.cse167=DIR to the folder with scenes/ and grader-ref/)");
    }

    @ParameterizedTest(name = "{0}")
    @ValueSource(strings = {"scene4-ambient", "scene4-diffuse", "scene4-emission", "scene4-specular", "scene5", "scene6", "scene7"})
    void aGradedSceneComesWithinTheGradersBudget(String name) throws IOException {
        Scene scene = SceneReader.read(dir.resolve("scenes/" + name + ".test"));
        BufferedImage expected = ImageIO.read(dir.resolve("grader-ref/" + name + ".png").toFile());
        RenderSettings s = scene.settings();
        assertEquals(expected.getWidth(), s.width(), name + ": the size command");
        assertEquals(expected.getHeight(), s.height(), name + ": the size command");
        int threads = Runtime.getRuntime().availableProcessors();
        boolean bruteForceOnly = Accelerators.best() == AcceleratorKind.NONE;
        int stride = bruteForceOnly && scene.objects().stream().mapToLong(o -> o.shape().primitiveCount()).sum() > 10_000
                ? BRUTE_FORCE_ROW_STRIDE
                : 1;
        BufferedImage actual = stride == 1
                ? Renderer.render(scene, new RenderOptions(threads, Accelerators.best()), null).image()
                : everyNthRow(scene, stride);
        int hot = 0, checked = 0;
        BufferedImage diff = new BufferedImage(s.width(), s.height(), BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < s.height(); y += stride) {
            for (int x = 0; x < s.width(); x++) {
                if ((mask.getRGB(x, y) & 0xffffff) != 0) continue; // the grader's watermark
                checked++;
                int d = Images.channelDistance(expected.getRGB(x, y), actual.getRGB(x, y));
                if (d > HOT_THRESHOLD) hot++;
                diff.setRGB(x, y, d > HOT_THRESHOLD ? 0xff0000 : d * 40 << 8);
            }
        }
        // Scaled to the whole image when only every n-th row was rendered.
        long hotEstimate = (long) hot * stride;
        Diagnostics.out().printf("CSE167 %s: %d hot pixels (> %d/255) of %d checked%s%n", name, hot, HOT_THRESHOLD, checked,
                stride > 1 ? " on every " + stride + "th row (brute force; about " + hotEstimate + " for the whole image)" : "");
        if (hotEstimate > MAX_HOT_PIXELS) Images.writeFailure("cse167-" + name, expected, actual, diff);
        assertTrue(hotEstimate <= MAX_HOT_PIXELS, name + ": " + hot + " pixels differ from the course grader's image by more than "
                + HOT_THRESHOLD + "/255 outside the watermark" + (stride > 1 ? " on every " + stride + "th row" : "")
                + "; the grader allows " + MAX_HOT_PIXELS + " (images in " + Images.FAILURES.toAbsolutePath() + ")");
    }

    /** Renders only rows 0, n, 2n, ... exactly as the renderer would (one centre sample a pixel, no randomness). */
    private static BufferedImage everyNthRow(Scene scene, int n) {
        RenderSettings s = scene.settings();
        assertEquals(1, s.samplesPerPixel());
        Camera camera = scene.camera().camera(s.width(), s.height());
        RayTracer tracer = new RayTracer(scene, Accelerators.build(AcceleratorKind.NONE, scene.shapes()));
        Film film = new Film(s.width(), s.height());
        int rows = (s.height() + n - 1) / n;
        java.util.concurrent.atomic.AtomicInteger next = new java.util.concurrent.atomic.AtomicInteger();
        Runnable work = () -> {
            TraceContext ctx = new TraceContext(s.maxDepth());
            for (int r; (r = next.getAndIncrement()) < rows;) {
                int y = r * n;
                for (int x = 0; x < s.width(); x++) {
                    Color c = tracer.tracePrimary(camera.ray(x + 0.5, y + 0.5), ctx);
                    film.set(x, y, c);
                }
            }
        };
        Thread[] threads = new Thread[Runtime.getRuntime().availableProcessors()];
        for (int i = 0; i < threads.length; i++) (threads[i] = new Thread(work)).start();
        for (Thread t : threads) {
            try {
                t.join();
            } catch (InterruptedException e) {
                throw new IllegalStateException(e);
            }
        }
        return film.toImage(s.encoding(), s.quantization());
    }

    @ParameterizedTest(name = "{0}")
    @ValueSource(strings = {"scene1-camera1", "scene1-camera2", "scene1-camera3", "scene1-camera4",
            "scene2-camera1", "scene2-camera2", "scene2-camera3", "scene3"})
    void aHandoutSceneMatchesTheCoursesJpegWithinCompressionError(String name) throws IOException {
        Scene scene = SceneReader.read(dir.resolve("scenes/" + name + ".test"));
        BufferedImage expected = ImageIO.read(dir.resolve("handout-ref/" + name + ".jpg").toFile());
        RenderResult result = Renderer.render(scene, new RenderOptions(Runtime.getRuntime().availableProcessors(), Accelerators.best()),
                null);
        BufferedImage actual = result.image();
        long sum = 0;
        int far = 0;
        for (int y = 0; y < expected.getHeight(); y++) {
            for (int x = 0; x < expected.getWidth(); x++) {
                int d = Images.channelDistance(expected.getRGB(x, y), actual.getRGB(x, y));
                sum += d;
                if (d > 64) far++;
            }
        }
        double mean = sum / (double) (expected.getWidth() * expected.getHeight());
        int pixels = expected.getWidth() * expected.getHeight();
        Diagnostics.out().printf("CSE167 handout %s: mean difference %.2f/255, %d pixels more than 64/255 off (JPEG reference)%n", name,
                mean,
                far);
        if (mean >= 3 || far > pixels / 100) Images.writeFailure("cse167-" + name, expected, actual, null);
        assertTrue(mean < 3, name + ": the mean difference from the handout JPEG is " + mean + "/255 (JPEG error alone stays under 3)");
        assertTrue(far <= pixels / 100,
                name + ": " + far + " pixels are more than 64/255 off the handout JPEG (allowed 1%: edges under JPEG ringing)");
    }
}
