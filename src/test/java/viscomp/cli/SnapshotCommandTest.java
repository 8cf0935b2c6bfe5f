package viscomp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

import viscomp.gl.GlExtension;
import viscomp.gl.Shaders;
import viscomp.grading.SolutionRegions;
import viscomp.testing.Cli;

/** The snapshot command end to end (it makes its own GL context, as the jar does). */
@ExtendWith(GlExtension.class)
class SnapshotCommandTest {
    @TempDir
    Path dir;

    @AfterEach
    void noOverride() {
        Shaders.setOverrideDir(null);
    }

    @Test
    void snapshotWritesAPngOfTheRequestedSize() throws Exception {
        Path png = dir.resolve("q.png");
        Cli.Result r = Cli.run("snapshot", "textured-quad", "--size", "200x100", "--out", png.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage image = ImageIO.read(png.toFile());
        assertEquals(200, image.getWidth());
        assertEquals(100, image.getHeight());
    }

    @Test
    void aShaderThatDoesNotCompileIsBadInputNamingTheFileAndLeavesNoOutput() throws Exception {
        Path shaders = dir.resolve("shaders");
        Files.createDirectories(shaders.resolve("textured-quad"));
        Files.writeString(shaders.resolve("textured-quad/quad.frag"),
                "#version 330 core\nout vec4 fColor;\nvoid main()\n{\n    fColor = nonsense;\n}\n");
        Path png = dir.resolve("q.png");
        Cli.Result r = Cli.run("snapshot", "textured-quad", "--shaders", shaders.toString(), "--out", png.toString());
        assertEquals(2, r.code(), r.err());
        assertTrue(r.err().contains("shaders/textured-quad/quad.frag:5"), "file and line: " + r.err());
        assertFalse(Files.exists(png));
    }

    @Test
    void aGlslPlaceholderIsNotDoneYetNamingTheStepWithExitCodeOneAndNoImage() throws Exception {
        // The student's version of lab 5's fragment shader: its solution region replaced by the magenta stub.
        String solution = Shaders.read("shaders/texture-shading/quad.frag");
        String student = SolutionRegions.skeleton("quad.frag", solution, region -> true);
        Path shaders = dir.resolve("shaders");
        Files.createDirectories(shaders.resolve("texture-shading"));
        Files.writeString(shaders.resolve("texture-shading/quad.frag"), student);
        Files.copy(Path.of("src/main/resources/shaders/texture-shading/quad.vert"), shaders.resolve("texture-shading/quad.vert"));
        Path png = dir.resolve("replace.png");
        Cli.Result r = Cli.run("snapshot", "texture-shading", "--mode", "replace", "--shaders", shaders.toString(), "--out",
                png.toString());
        assertEquals(1, r.code(), r.err());
        assertTrue(r.err().startsWith("not done yet: Lab 5 (texture-shading) step 2"), r.err());
        assertFalse(Files.exists(png), "no picture of the placeholder");
    }

    @Test
    void anImageThatCannotBeDecodedIsBadInputForEveryLabThatTakesATexture() throws Exception {
        Path bad = Files.writeString(dir.resolve("broken.png"), "not a png");
        for (viscomp.gl.GlLab<?> lab : viscomp.texture.Labs.all()) {
            if (!lab.acceptsTextureFile()) continue;
            Path png = dir.resolve(lab.name() + ".png");
            Cli.Result r = Cli.run("snapshot", lab.name(), "--texture", bad.toString(), "--out", png.toString());
            assertEquals(2, r.code(), lab.name() + ": " + r.err());
            assertTrue(r.err().contains("broken.png"), lab.name() + " names the file: " + r.err());
            assertFalse(Files.exists(png), lab.name() + " leaves no output");
        }
    }
}
