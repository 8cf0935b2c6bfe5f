package viscomp.raytrace.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.image.BufferedImage;
import java.io.StringReader;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;

import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.scene.Scene;

class DeterminismTest {
    /** Jittered supersampling and an area light: both draw random numbers. */
    static final String SCENE = """
            camera: {eye: [0, 2, 5], lookAt: [0, 0.5, 0], fov: 50}
            render: {width: 40, height: 30, samplesPerPixel: 4, antialiasing: jittered, maxDepth: 3}
            materials:
              floor: {ambient: 0.1, diffuse: 0.8, texture: {checker: {even: [1, 1, 1], odd: [0.2, 0.2, 0.2], size: 0.5}}}
              chrome: {diffuse: 0.1, specular: 0.8, shininess: 50, reflective: 0.7}
              glass: {transparent: 0.9, ior: 1.5, fresnel: true}
            lights:
              - area: {corner: [-1, 4, -1], edgeU: [2, 0, 0], edgeV: [0, 0, 2], color: 1, samples: 3}
            shapes:
              - plane: {normal: [0, 1, 0], material: floor}
              - sphere: {center: [-0.7, 0.5, 0], radius: 0.5, material: chrome}
              - sphere: {center: [0.7, 0.5, 0.3], radius: 0.5, material: glass}
            """;

    private static int[] pixels(BufferedImage image) {
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    @Test
    void oneThreadAndThreeThreadsGiveTheSameBytesAndTheSameCounts() {
        Scene scene = SceneReader.readYaml("determinism.yaml", new StringReader(SCENE), Path.of("."));
        RenderResult one = Renderer.render(scene, new RenderOptions(1, AcceleratorKind.NONE), null);
        RenderResult three = Renderer.render(scene, new RenderOptions(3, AcceleratorKind.NONE), null);
        RenderResult again = Renderer.render(scene, new RenderOptions(3, AcceleratorKind.NONE), null);
        assertArrayEquals(pixels(one.image()), pixels(three.image()), "1 thread and 3 threads must give identical bytes");
        assertArrayEquals(pixels(three.image()), pixels(again.image()), "two runs must give identical bytes");
        assertEquals(one.stats().counts().rays.shadow, three.stats().counts().rays.shadow, "shadow ray counts agree");
        assertEquals(one.stats().counts().rays.reflection, three.stats().counts().rays.reflection);
        assertEquals(one.stats().counts().rays.refraction, three.stats().counts().rays.refraction);
        assertEquals(one.stats().counts().tests.primitive, three.stats().counts().tests.primitive);
        assertEquals(40 * 30 * 4, one.stats().counts().rays.primary);
    }

    @Test
    void rowsAreHandedOutOnceEachSpreadOverTheImageFromTheStart() {
        for (int rows : new int[] {1, 2, 3, 5, 30, 512, 1000}) {
            int[] order = Renderer.rowOrder(rows);
            boolean[] seen = new boolean[rows];
            for (int row : order) {
                assertEquals(false, seen[row], rows + " rows: row " + row + " twice");
                seen[row] = true;
            }
            assertEquals(rows, order.length, rows + " rows");
        }
        int[] order = Renderer.rowOrder(512);
        assertArrayEquals(new int[] {0, 256, 128, 384, 64, 320, 192, 448}, java.util.Arrays.copyOf(order, 8),
                "the first rows come from all over the image (bit-reversed order)");
    }
}
