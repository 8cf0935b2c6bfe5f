package viscomp.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.opengl.GL3;

import java.io.File;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

import viscomp.KebabCase;
import viscomp.testing.Images;
import viscomp.texture.Labs;
import viscomp.texture.TextureGenerator;

@ExtendWith(GlExtension.class)
class GlHarnessTest {

    @Test
    void aShaderThatDoesNotCompileNamesItsFileAndLine(GlThread gl) {
        String source = "#version 330 core\nout vec4 fColor;\nvoid main() {\n  fColor = vec4(1.0) * undefinedThing;\n}\n";
        ShaderException e = assertThrows(ShaderException.class,
                () -> gl.call(g -> Shaders.compile(g, GL3.GL_FRAGMENT_SHADER, "shaders/broken/broken.frag", source)));
        assertEquals("shaders/broken/broken.frag", e.source());
        assertEquals(4, e.line(), "the line of undefinedThing; message was: " + e.getMessage());
        assertTrue(e.getMessage().contains("undefinedThing"), "the driver's log is in the message: " + e.getMessage());
    }

    @Test
    void aProgramThatDoesNotLinkSaysSo(GlThread gl) {
        String vert = "#version 330 core\nout vec3 missing;\nvoid main() { gl_Position = vec4(0); missing = vec3(0); }\n";
        String frag = "#version 330 core\nout vec4 fColor;\nvoid notMain() { fColor = vec4(1); }\n"; // no main()
        ShaderException e = assertThrows(ShaderException.class, () -> gl.call(g -> Shaders.link(g, "a.vert + a.frag",
                Shaders.compile(g, GL3.GL_VERTEX_SHADER, "a.vert", vert),
                Shaders.compile(g, GL3.GL_FRAGMENT_SHADER, "a.frag", frag))));
        assertTrue(e.getMessage().contains("does not link"), e.getMessage());
    }

    @Test
    void glErrorsAfterALabStepAreReportedWithTheStep(GlThread gl) {
        GlError e = assertThrows(GlError.class, () -> gl.call(g -> {
            g.glEnable(0x0DE1); // GL_TEXTURE_2D: not a capability in a core profile
            GlCheck.check(g, "step under test");
            return null;
        }));
        assertTrue(e.getMessage().contains("GL_INVALID_ENUM") && e.getMessage().contains("step under test"), e.getMessage());
    }

    @Test
    void initAndDisposeFiftyTimesLeavesNoGlObjectsBehind(GlThread gl, @TempDir Path dir) {
        // A small image where the lab takes one, so 50 cycles measure GL objects, not JPEG decoding.
        File small = Images.write(TextureGenerator.uvGrid(64, 32, 4, 2, false), dir.resolve("small.png"), "png");
        for (GlLab<?> prototype : Labs.all()) {
            String name = prototype.name();
            int[] counts = gl.call(g -> {
                RenderTarget target = RenderTarget.create(g, 32, 32);
                // One cycle first: JOGL and the driver may keep one-time state (counted once, not per cycle).
                GlLab<?> first = withSmallTexture(Labs.byName(name), small);
                first.init(g);
                first.dispose(g);
                LiveObjects.Count start = LiveObjects.count(g);
                int before = start.total();
                for (int i = 0; i < 50; i++) {
                    GlLab<?> lab = withSmallTexture(Labs.byName(name), small);
                    lab.stepMode(i); // from the first mode: every mode in turn, round and round
                    lab.init(g);
                    lab.display(g, new Frame(32, 32, target.framebuffer(), 0, 0));
                    lab.dispose(g);
                }
                LiveObjects.Count end = LiveObjects.count(g);
                int after = end.total();
                if (after != before) System.err.println(name + ": " + start + " -> " + end);
                target.delete(g);
                return new int[] {before, after};
            }, Duration.ofMinutes(3));
            assertEquals(counts[0], counts[1], name + ": live GL objects before and after 50 init/dispose cycles");
        }
    }

    private static GlLab<?> withSmallTexture(GlLab<?> lab, File small) {
        if (lab.acceptsTextureFile()) lab.setTextureFile(small);
        return lab;
    }

    @Test
    void liveObjectCountSeesAnUndeletedTexture(GlThread gl) {
        // The leak test above would prove nothing if the count could not see a leak.
        int[] counts = gl.call(GlHarnessTest::texturesCountedAroundOneLiveTexture);
        assertEquals(counts[0] + 1, counts[1]);
    }

    @Test
    void liveObjectCountSeesAnUndeletedTextureWhoseNameIsBeyondTheFirstFewThousand(GlThread gl) {
        // A long-lived context (the test suite's, bench soak's) hands out names far above the first thousands:
        // Mesa does not reuse deleted names. A leak there must still be seen.
        int[] counts = gl.call(g -> {
            int[] many = new int[LiveObjects.NAME_LIMIT + 100];
            g.glGenTextures(many.length, many, 0);
            g.glDeleteTextures(many.length, many, 0);
            return texturesCountedAroundOneLiveTexture(g);
        });
        org.junit.jupiter.api.Assumptions.assumeTrue(counts[2] > LiveObjects.NAME_LIMIT,
                "this driver reused a deleted name (" + counts[2] + "): nothing beyond the first names to see");
        assertEquals(counts[0] + 1, counts[1], "texture " + counts[2] + " is alive");
    }

    /** The textures counted before and while one texture is alive (made and bound), and that texture's name. */
    private static int[] texturesCountedAroundOneLiveTexture(GL3 g) {
        int before = LiveObjects.count(g).textures();
        int[] id = new int[1];
        g.glGenTextures(1, id, 0);
        g.glBindTexture(GL3.GL_TEXTURE_2D, id[0]);
        int during = LiveObjects.count(g).textures();
        g.glDeleteTextures(1, id, 0);
        return new int[] {before, during, id[0]};
    }

    @Test
    void everyLabHasModesWithKebabCaseNames() {
        for (GlLab<?> lab : Labs.all()) {
            List<? extends LabMode> modes = lab.modes();
            assertTrue(!modes.isEmpty(), lab.name() + " has modes");
            assertTrue(lab.name().matches("[a-z0-9]+(-[a-z0-9]+)*"), lab.name());
            for (LabMode m : modes) assertTrue(m.id().matches("[a-z0-9]+(-[a-z0-9]+)*"), lab.name() + " mode " + m.id());
            String simple = lab.getClass().getSimpleName().replaceAll("Lab$", "");
            assertEquals(KebabCase.of(simple.replaceAll("([a-z])([A-Z])", "$1_$2")), lab.name(), "name from the class name");
        }
    }
}
