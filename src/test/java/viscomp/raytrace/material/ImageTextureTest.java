package viscomp.raytrace.material;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.BadInputException;
import viscomp.raytrace.TestScenes;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.render.RenderResult;
import viscomp.raytrace.scene.Scene;

/** Image textures through viscomp.sampling: the image appears the right way up, and the lookups are counted. */
@Tag("raytrace-textures")
class ImageTextureTest {
    @TempDir
    Path dir;

    private static final int RED = 0xff0000, GREEN = 0x00ff00, BLUE = 0x0000ff, WHITE = 0xffffff;

    @Test
    void aQuadShowsItsImageTheRightWayUpTexelForTexel() throws IOException {
        // A 2x2 image: top row red, green; bottom row blue, white (as the file stores it, top row first).
        BufferedImage img = new BufferedImage(2, 2, BufferedImage.TYPE_INT_RGB);
        img.setRGB(0, 0, RED);
        img.setRGB(1, 0, GREEN);
        img.setRGB(0, 1, BLUE);
        img.setRGB(1, 1, WHITE);
        ImageIO.write(img, "png", dir.resolve("four.png").toFile());
        // A quad filling a 4x4 image exactly, its corners (s, t) = (0,0) bottom left ... (1,1) top right.
        Path scene = dir.resolve("quad.yaml");
        Files.writeString(scene, """
                camera: {eye: [0, 0, 1], lookAt: [0, 0, 0], fov: 90}
                render: {width: 4, height: 4}
                materials:
                  picture: {emission: 0, ambient: 1, texture: {image: {file: four.png, minFilter: nearest, magFilter: nearest}}}
                shapes:
                  - quad: {corners: [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], material: picture}
                """);
        Scene s = SceneReader.read(scene);
        RenderResult r = TestScenes.render(s);
        BufferedImage out = r.image();
        assertEquals(RED, out.getRGB(0, 0) & 0xffffff, "top left of the render is the image's top left texel");
        assertEquals(GREEN, out.getRGB(3, 0) & 0xffffff, "top right");
        assertEquals(BLUE, out.getRGB(0, 3) & 0xffffff, "bottom left");
        assertEquals(WHITE, out.getRGB(3, 3) & 0xffffff, "bottom right");
        assertEquals(16, r.stats().counts().textureLookups, "one lookup per shaded point");
        assertTrue(r.stats().analysis().anyTextured());
    }

    @Test
    void aMissingImageIsBadInputNamingTheSceneLine() throws IOException {
        Path scene = dir.resolve("missing.yaml");
        Files.writeString(scene,
                "camera: {eye: [0, 0, 1], lookAt: [0, 0, 0]}\nmaterials:\n  m:\n    texture:\n      image:\n        file: nowhere.png\n");
        BadInputException e = assertThrows(BadInputException.class, () -> SceneReader.read(scene));
        assertEquals(6, e.line(), e.getMessage());
        assertTrue(e.getMessage().contains("nowhere.png"), e.getMessage());
    }
}
