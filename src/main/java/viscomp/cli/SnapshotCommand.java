package viscomp.cli;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.Callable;

import javax.imageio.ImageIO;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

import viscomp.AtomicFiles;
import viscomp.BadInputException;
import viscomp.Stubs;
import viscomp.gl.GlLab;
import viscomp.gl.GlThread;
import viscomp.gl.GlUnavailableException;
import viscomp.gl.Snapshots;
import viscomp.texture.Labs;
import viscomp.texture.ShadowMapLab;
import viscomp.versus.ShadowMapVersusRayTraced;

@Command(name = "snapshot", description = "Render one frame of a lab offscreen and write it as PNG.")
final class SnapshotCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "LAB", description = "the lab's name (see `labs`)")
    String labName;

    @Mixin
    LabOptions options;

    @Option(names = "--size", defaultValue = "512x512", description = "WIDTHxHEIGHT (default: ${DEFAULT-VALUE})")
    String size;

    @Option(names = "--frames", defaultValue = "1", description = "frames to draw before reading back (default: ${DEFAULT-VALUE})")
    int frames;

    @Option(names = "--out", required = true, description = "the PNG to write")
    Path out;

    @Option(names = "--versus-ray-traced", description = "shadow-map only: the lab's picture beside the ray tracer's exact shadow of the same "
            + "scene, the pixels where the shadow tests disagree marked (the image is twice as wide)")
    boolean versusRayTraced;

    @Override
    public Integer call() throws Exception {
        int[] wh = Sizes.parse(size);
        GlLab<?> lab = Labs.byName(labName);
        options.applyTo(lab);
        BufferedImage image;
        Stubs.clearReached();
        if (versusRayTraced && !(lab instanceof ShadowMapLab)) {
            throw new BadInputException("--versus-ray-traced: only the shadow-map lab has a ray-traced counterpart, not " + lab.name());
        }
        ShadowMapVersusRayTraced.Result versus = null;
        try (GlThread gl = GlThread.start()) {
            if (versusRayTraced) {
                versus = ShadowMapVersusRayTraced.render(gl, (ShadowMapLab) lab, wh[0], wh[1], Duration.ofMinutes(2));
                image = versus.image();
            } else {
                image = Snapshots.renderSelectedMode(gl, lab, wh[0], wh[1], Math.max(1, frames), Duration.ofMinutes(2));
            }
        } catch (GlUnavailableException e) {
            spec.commandLine().getErr().println("error: " + e.getMessage());
            return Main.FAILED;
        }
        // A GLSL stub paints magenta instead of throwing: a picture of the placeholder is no result (`demo` shows it live).
        if (!Stubs.reached().isEmpty()) {
            spec.commandLine().getErr().println(Main.NOT_DONE_YET + Stubs.reached().get(0) + " (no image written; `demo " + lab.name()
                    + "` shows the placeholder)");
            return Main.FAILED;
        }
        AtomicFiles.write(out, o -> ImageIO.write(image, "png", o));
        spec.commandLine().getOut().println("wrote " + out + " (" + lab.name() + ", mode " + lab.mode().id()
                + ", " + image.getWidth() + "x" + image.getHeight() + ")");
        if (versus != null) {
            spec.commandLine().getOut().printf(java.util.Locale.ROOT,
                    "shadow map against ray traced: %d pixels compared, %d shadowed that the light reaches (red), %d lit that are in shadow (yellow)%n",
                    versus.compared(), versus.falseShadows(), versus.missedShadows());
        }
        return Main.OK;
    }
}
