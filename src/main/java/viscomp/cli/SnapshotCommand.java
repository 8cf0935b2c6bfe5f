package viscomp.cli;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.stream.Collectors;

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
import viscomp.gl.Caption;
import viscomp.gl.GlLab;
import viscomp.gl.GlThread;
import viscomp.gl.GlUnavailableException;
import viscomp.gl.Snapshots;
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

    @Option(names = "--size", description = "WIDTHxHEIGHT (default: 512x512; with --compare 1024x512, so each half is 512x512)")
    String size;

    @Option(names = "--caption", arity = "0..1", fallbackValue = "full", paramLabel = "full|brief", description = "draw the demo's caption over the picture: lab, mode, live parameters (full adds the mode's description); "
            + "with --compare the halves are labelled briefly without it")
    String caption;

    @Option(names = "--frames", defaultValue = "1", description = "frames to draw before reading back (default: ${DEFAULT-VALUE})")
    int frames;

    @Option(names = "--out", required = true, description = "the PNG to write")
    Path out;

    @Option(names = "--versus-ray-traced", description = "shadow-map only: the lab's picture beside the ray tracer's exact shadow of the same "
            + "scene, the pixels where the shadow tests disagree marked (the image is twice as wide)")
    boolean versusRayTraced;

    /** The caption asked for: none by default; a comparison's halves are always labelled (briefly, unless --caption). */
    private Caption.Detail detail() {
        if (caption == null) return options.comparing() ? Caption.Detail.BRIEF : Caption.Detail.OFF;
        return switch (caption) {
            case "full" -> Caption.Detail.FULL;
            case "brief" -> Caption.Detail.BRIEF;
            default -> throw new BadInputException("--caption takes full or brief, not '" + caption + "'");
        };
    }

    @Override
    public Integer call() throws Exception {
        int[] wh = Sizes.parse(size != null ? size : options.comparing() ? "1024x512" : "512x512");
        Caption.Detail detail = detail();
        List<GlLab<?>> labs = options.labs(labName);
        int n = Math.max(1, frames);
        Duration timeout = Duration.ofMinutes(2);
        BufferedImage image;
        Stubs.clearReached();
        GlLab<?> lab = labs.get(0);
        if (versusRayTraced && !(lab instanceof ShadowMapLab)) {
            throw new BadInputException("--versus-ray-traced: only the shadow-map lab has a ray-traced counterpart, not " + lab.name());
        }
        if (versusRayTraced && (labs.size() == 2 || detail != Caption.Detail.OFF)) {
            throw new BadInputException("--versus-ray-traced is a comparison of its own: not with --compare or --caption");
        }
        ShadowMapVersusRayTraced.Result versus = null;
        try (GlThread gl = GlThread.start()) {
            if (versusRayTraced) {
                versus = ShadowMapVersusRayTraced.render(gl, (ShadowMapLab) lab, wh[0], wh[1], timeout);
                image = versus.image();
            } else if (labs.size() == 2) {
                image = Snapshots.renderSideBySide(gl, labs.get(0), labs.get(1), wh[0], wh[1], n, timeout, detail);
            } else if (detail != Caption.Detail.OFF) {
                image = Snapshots.renderCaptioned(gl, lab, wh[0], wh[1], n, timeout, detail);
            } else {
                image = Snapshots.renderSelectedMode(gl, lab, wh[0], wh[1], n, timeout);
            }
        } catch (GlUnavailableException e) {
            spec.commandLine().getErr().println("error: " + e.getMessage());
            return Main.FAILED;
        }
        // A GLSL stub paints magenta instead of throwing: a picture of the placeholder is no result (`demo` shows it live).
        if (!Stubs.reached().isEmpty()) {
            spec.commandLine().getErr()
                    .println(Main.NOT_DONE_YET + Stubs.reached().get(0) + " (no image written; `demo " + labs.get(0).name()
                            + "` shows the placeholder)");
            return Main.FAILED;
        }
        AtomicFiles.write(out, o -> ImageIO.write(image, "png", o));
        String modes = labs.stream().map(l -> l.mode().id()).collect(Collectors.joining(" | "));
        spec.commandLine().getOut().println("wrote " + out + " (" + lab.name() + ", mode " + modes + ", " + image.getWidth() + "x"
                + image.getHeight() + (detail != Caption.Detail.OFF ? ", captioned" : "") + ")");
        if (versus != null) {
            spec.commandLine().getOut().printf(java.util.Locale.ROOT,
                    "shadow map against ray traced: %d pixels compared, %d shadowed that the light reaches (red), %d lit that are in shadow (yellow)%n",
                    versus.compared(), versus.falseShadows(), versus.missedShadows());
        }
        return Main.OK;
    }
}
