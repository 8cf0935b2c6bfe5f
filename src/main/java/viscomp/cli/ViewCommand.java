package viscomp.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import javax.imageio.ImageIO;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

import viscomp.AtomicFiles;
import viscomp.BadInputException;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.scene.Scene;
import viscomp.view.ViewSession;
import viscomp.view.ViewWindow;

@Command(name = "view", description = {"Ray trace a scene file in a window, refining coarse to fine while it is shown.",
        "Keys: 0-9 maximum depth, S shadows, R reflection, T refraction, A antialiasing, B accelerator, drag orbits, wheel zooms, "
                + "Home the scene's camera, C caption, P screenshot, H keys, Esc quit. The render flags set where it starts."}, modelTransformer = RenderCommand.SettingFlags.class)
final class ViewCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SCENE", description = "the scene file (.yaml or .test)")
    Path scenePath;

    @Option(names = "--threads", description = "rendering threads (default: all cores)")
    Integer threads;

    @Option(names = "--accel", description = "the accelerator to start with: bvh, kdtree or none (default: the fastest that exists)")
    String accel;

    @Option(names = "--screenshots", defaultValue = "out/screenshots", description = "where P writes (default: ${DEFAULT-VALUE})")
    Path screenshots;

    @Option(names = "--fullscreen", description = "fill the screen (the picture and the caption scaled up), for a projector")
    boolean fullscreen;

    @Override
    public Integer call() throws InterruptedException {
        AcceleratorKind kind = accel == null ? Accelerators.best() : Accelerators.parse(accel);
        int threadCount = threads == null ? Runtime.getRuntime().availableProcessors() : threads;
        if (threadCount < 1 || threadCount > 1024) throw new BadInputException("--threads " + threadCount + ": expected 1 to 1024");
        // Bad input is refused as render refuses it (exit 2, file and line), before any window opens.
        Scene scene = SceneReader.read(scenePath);
        scene = scene.withSettings(RenderCommand.overrides(spec.commandLine().getParseResult(), scene.settings()));
        String why = ViewWindow.whyUnavailable();
        if (why != null) {
            spec.commandLine().getErr().println("error: " + why);
            return Main.FAILED;
        }
        PrintStream out = new PrintStream(System.out, true);
        String title = scenePath.getFileName().toString();
        int[] shot = {0};
        try (ViewSession session = new ViewSession(scene, title, kind, threadCount)) {
            new ViewWindow(session, fullscreen, out, image -> {
                Path file = ViewWindow.screenshotFile(screenshots, title, ++shot[0]);
                AtomicFiles.write(file, o -> ImageIO.write(image, "png", o));
                out.println("wrote " + file + (session.render() != null && session.render().isComplete() ? "" : " (still refining)"));
            }).run();
        }
        return Main.OK;
    }
}
