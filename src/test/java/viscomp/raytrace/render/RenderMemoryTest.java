package viscomp.raytrace.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.BadInputException;
import viscomp.raytrace.TestScenes;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.geometry.Sphere;
import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.Antialiasing;
import viscomp.raytrace.scene.MemoryBudget;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;

/**
 * Memory known before it is spent: a render that would not fit in the heap is refused before anything is allocated, in
 * one line (exit 2, no output file), and one whose estimate is close to the limit renders. The command-line cases run
 * in a JVM of their own with a fixed {@code -Xmx}, so they do not depend on the heap of the test run.
 */
@Tag("instructor") // its renders need the students' camera step in the skeleton
class RenderMemoryTest {
    @TempDir
    Path dir;

    private static Scene sphere(RenderSettings settings) {
        return TestScenes.scene(TestScenes.camera(new Vec3(0, 0, 3), Vec3.ZERO), settings,
                TestScenes.objects(new Sphere(Vec3.ZERO, 1, SphereIntersector.GEOMETRIC), TestScenes.diffuse(Color.WHITE)), List.of());
    }

    @Test
    void theEstimateCountsThreeFloatsAPixelForTheFilmAnIntForTheImageAndABitForAdaptiveFlags() {
        RenderMemory m = RenderMemory.of(sphere(TestScenes.settings(1000, 500)), new RenderOptions(2, AcceleratorKind.BVH));
        assertEquals(12L * 500_000, m.film(), "a float film: 12 bytes a pixel, half of the double film it replaced");
        assertEquals(4L * 500_000, m.image(), "the 8-bit image: an int a pixel");
        assertEquals(0, m.flags(), "regular sampling keeps no refine flags");
        assertEquals(RenderMemory.BVH_BYTES_PER_PRIMITIVE, m.structures(), "one sphere in the BVH");
        RenderSettings adaptive = RenderSettings.builder().size(1000, 500).set(RenderKey.SAMPLES_PER_PIXEL, 4)
                .set(RenderKey.ANTIALIASING, Antialiasing.ADAPTIVE).build();
        assertEquals(500_000 / 8, RenderMemory.of(sphere(adaptive), new RenderOptions(2, AcceleratorKind.NONE)).flags(),
                "adaptive supersampling: one bit a pixel");
        assertEquals(0, RenderMemory.of(sphere(adaptive), new RenderOptions(2, AcceleratorKind.NONE)).structures(),
                "brute force builds nothing");
    }

    @Test
    void aRenderThatDoesNotFitIsRefusedBeforeAnythingIsAllocated() {
        // The largest picture the settings allow, checked against a heap that is far too small for it: bad input naming the file.
        RenderMemory m = RenderMemory.of(sphere(TestScenes.settings(16384, 16384)), new RenderOptions(1, AcceleratorKind.BVH));
        assertTrue(m.total() > 4L << 30, "16384 x 16384 needs more than 4 GiB: " + m.parts());
        assertFalse(MemoryBudget.fits(m.total(), 100L << 20, 4L << 30), "it does not fit in a 4 GiB heap");
        assertTrue(MemoryBudget.fits(m.total(), 100L << 20, 6L << 30), "it fits in the 6.3 GB this machine's JVM takes by default");
        String line = MemoryBudget.refusal("a 16384x16384 render", m.total(), m.parts(), "render smaller", 100L << 20, 4L << 30);
        assertFalse(line.contains("\n"), "one line: " + line);
        assertTrue(line.startsWith("a 16384x16384 render needs about 4.5 GiB (film 3.0 GiB, image 1.0 GiB"), line);
        assertTrue(line.contains("the Java heap has 3.9 GiB free of its limit 4.0 GiB"), line);
        assertTrue(line.contains("java -Xmx5g -jar"), "the -Xmx that would do: " + line);
    }

    @Test
    void theRefusalOfTheSizeLimitIsOneLineWithExitCode2AndNoOutputFile() throws Exception {
        Path scene = write("whitted-like.yaml", """
                camera: {eye: [0, 1, 4], lookAt: [0, 0.5, 0]}
                shapes:
                  - sphere: {center: [0, 0.5, 0], radius: 0.5}
                """);
        Path png = dir.resolve("huge.png");
        Child r = runInOwnJvm("1g", "render", scene.toString(), "--width", "16384", "--height", "16384", "--out", png.toString());
        assertEquals(2, r.code, "bad input: " + r.err);
        List<String> lines = r.err.lines().filter(l -> !l.isBlank()).toList();
        assertEquals(1, lines.size(), "one line, no stack trace: " + r.err);
        assertTrue(lines.get(0).startsWith("error: " + scene + ": a 16384x16384 render needs about 4.5 GiB"), lines.get(0));
        assertTrue(lines.get(0).contains("-Xmx"), "says how to give more: " + lines.get(0));
        assertFalse(Files.exists(png), "no output file");
        try (var files = Files.list(dir)) {
            assertEquals(1, files.count(), "no partial file either: only the scene is in " + dir);
        }
    }

    @Test
    void aRenderWhoseEstimateComesCloseToTheLimitRendersAndOneJustOverItIsRefused() throws Exception {
        // A 128 MiB heap; the JVM, picocli and the reader hold a few tens of MiB. The sizes come from the estimate itself:
        // one whose estimate with its margin takes 80% of the heap, one that needs more than the whole heap.
        long heap = 128L << 20;
        Path scene = write("sky.yaml", "camera: {eye: [0, 0, 0], lookAt: [0, 0, -1]}\nrender: {background: [0.35, 0.55, 0.9]}\n");
        int fits = sideFor((long) (0.8 * heap)), over = sideFor(heap);
        Path ok = dir.resolve("near-the-limit.png"), no = dir.resolve("over-the-limit.png");
        Child rendered = runInOwnJvm("128m", "render", scene.toString(), "--width", "" + fits, "--height", "" + fits, "--threads", "2",
                "--out", ok.toString());
        assertEquals(0, rendered.code, fits + "x" + fits + " must render in 128 MiB: " + rendered.err);
        BufferedImage image = ImageIO.read(ok.toFile());
        assertEquals(fits, image.getWidth());
        assertEquals(0xff598ce6, image.getRGB(fits / 2, fits / 2), "the sky (0.35, 0.55, 0.9): 89, 140, 230");
        Child refused = runInOwnJvm("128m", "render", scene.toString(), "--width", "" + over, "--height", "" + over, "--out",
                no.toString());
        assertEquals(2, refused.code, over + "x" + over + " must not: " + refused.err);
        assertTrue(refused.err.contains("render needs about"), refused.err);
        assertFalse(Files.exists(no));
    }

    @Test
    void theRendererChecksTheEstimateItself() {
        // Every entry point that renders (render, bench, view) goes through Renderer.render, which refuses first.
        Scene huge = sphere(TestScenes.settings(16384, 16384));
        long need = MemoryBudget.withMargin(RenderMemory.of(huge, new RenderOptions(1, AcceleratorKind.BVH)).total());
        if (need <= MemoryBudget.maxHeap() - MemoryBudget.usedHeap()) return; // a test JVM with a heap this large renders it
        BadInputException e = assertThrows(BadInputException.class,
                () -> Renderer.render(huge, new RenderOptions(1, AcceleratorKind.BVH), null));
        assertTrue(e.getMessage().contains("a 16384x16384 render needs about"), e.getMessage());
    }

    @Test
    void aTextureWhoseHeaderDeclaresMoreThanTheHeapHoldsIsRefusedBeforeItIsDecoded() throws Exception {
        // A PNG header of 26000 x 26000 RGB pixels (and no pixel data): 17 GiB once decoded, filtered and MIP-mapped.
        java.io.ByteArrayOutputStream png = new java.io.ByteArrayOutputStream();
        png.write(new byte[] {(byte) 0x89, 'P', 'N', 'G', 13, 10, 26, 10});
        java.nio.ByteBuffer ihdr = java.nio.ByteBuffer.allocate(17).put("IHDR".getBytes(StandardCharsets.US_ASCII)).putInt(26000)
                .putInt(26000).put(new byte[] {8, 2, 0, 0, 0});
        java.util.zip.CRC32 crc = new java.util.zip.CRC32();
        crc.update(ihdr.array());
        png.write(java.nio.ByteBuffer.allocate(4).putInt(13).array());
        png.write(ihdr.array());
        png.write(java.nio.ByteBuffer.allocate(4).putInt((int) crc.getValue()).array());
        Files.write(dir.resolve("huge.png"), png.toByteArray());
        String yaml = """
                camera: {eye: [0, 0, 3], lookAt: [0, 0, 0]}
                materials:
                  painted:
                    texture:
                      image: {file: huge.png}
                """;
        BadInputException e = assertThrows(BadInputException.class,
                () -> viscomp.raytrace.io.SceneReader.readYaml("t.yaml", new java.io.StringReader(yaml), dir));
        assertTrue(e.getMessage().startsWith("t.yaml:5: image "), "the scene's line: " + e.getMessage());
        assertTrue(e.getMessage().contains("the 26000x26000 texture needs about 18.1 GiB") && e.getMessage().contains("-Xmx"),
                e.getMessage());
    }

    /** The side of the largest square background-only render whose estimate with its margin is at most {@code bytes}. */
    private static int sideFor(long bytes) {
        long perPixel = Film.BYTES_PER_PIXEL + Integer.BYTES;
        long pixels = (long) ((bytes - MemoryBudget.HEADROOM - 4 * RenderMemory.BYTES_PER_THREAD) / MemoryBudget.MARGIN) / perPixel;
        return (int) Math.sqrt(pixels);
    }

    private Path write(String name, String text) throws IOException {
        Path f = dir.resolve(name);
        Files.writeString(f, text);
        return f;
    }

    private record Child(int code, String out, String err) {}

    /** The command line in a JVM of its own with heap limit {@code xmx}. */
    private Child runInOwnJvm(String xmx, String... args) throws Exception {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-Xmx" + xmx,
                "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"), "viscomp.cli.Main"));
        command.addAll(List.of(args));
        Path out = Files.createTempFile("child", ".out"), err = Files.createTempFile("child", ".err");
        try {
            Process p = new ProcessBuilder(command).redirectOutput(out.toFile()).redirectError(err.toFile()).start();
            if (!p.waitFor(90, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new AssertionError("the child JVM did not finish in 90 s: " + command);
            }
            return new Child(p.exitValue(), Files.readString(out, StandardCharsets.UTF_8), Files.readString(err, StandardCharsets.UTF_8));
        } finally {
            Files.deleteIfExists(out);
            Files.deleteIfExists(err);
        }
    }
}
