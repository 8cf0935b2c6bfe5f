package viscomp.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;

import javax.imageio.ImageIO;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

import viscomp.AtomicFiles;
import viscomp.gl.GlLab;
import viscomp.gl.GlThread;
import viscomp.gl.WindowRunner;
import viscomp.texture.ShadowMapLab;
import viscomp.versus.VersusKey;

@Command(name = "demo", description = "Open a lab in a window with a caption; Space/arrows/1-9 change the mode, I the caption, "
        + "H shows the keys, P saves a screenshot, Esc quits.")
final class DemoCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "LAB", description = "the lab's name (see `labs`)")
    String labName;

    @Mixin
    LabOptions options;

    @Option(names = "--size", description = "window size WIDTHxHEIGHT (default: 800x600; with --compare 1280x480, halves of 640x480)")
    String size;

    @Option(names = "--fullscreen", description = "fill the screen (for the projector)")
    boolean fullscreen;

    @Option(names = "--budget", defaultValue = ""
            + WindowRunner.Settings.DEFAULT_BUDGET_MILLIS, paramLabel = "MS", description = "a frame over MS milliseconds makes the demo draw smaller, so keys act quickly (0: always full size; "
                    + "default: ${DEFAULT-VALUE})")
    int budgetMillis;

    @Option(names = "--debug", description = "check glGetError after every lab step")
    boolean debug;

    @Option(names = "--screenshots", defaultValue = "out/screenshots", description = "where P writes (default: ${DEFAULT-VALUE})")
    Path screenshots;

    @Override
    public Integer call() throws Exception {
        // NEWT needs no AWT; with AWT's toolkit up, JOGL's animator runs frames through AWT's event thread, and
        // closing the window waits on it. Headless AWT still draws the caption's text into images.
        System.setProperty("java.awt.headless", "true");
        int[] wh = Sizes.parse(size != null ? size : options.comparing() ? "1280x480" : "800x600");
        if (budgetMillis < 0) throw new viscomp.BadInputException("--budget must be 0 or more milliseconds, not " + budgetMillis);
        List<GlLab<?>> labs = options.labs(labName);
        String why = GlThread.whyUnavailable();
        if (why != null) {
            spec.commandLine().getErr().println("error: " + why);
            return Main.FAILED;
        }
        PrintStream out = new PrintStream(System.out, true);
        for (GlLab<?> lab : labs) {
            if (lab instanceof ShadowMapLab shadowMap) shadowMap.addKey(VersusKey.forDemo(shadowMap, wh[0], wh[1], screenshots, out));
        }
        int[] shot = {0};
        WindowRunner.Settings settings = WindowRunner.Settings.of(wh[0], wh[1]).withDebug(debug).withFullscreen(fullscreen)
                .withBudgetMillis(budgetMillis).withScreenshotDir(screenshots);
        WindowRunner.Demo demo = new WindowRunner(labs, settings, out, image -> {
            String modes = String.join("-vs-", labs.stream().map(l -> l.mode().id()).toList());
            Path file = screenshots.resolve(labs.get(0).name() + "-" + modes + "-" + (++shot[0]) + ".png");
            AtomicFiles.write(file, o -> ImageIO.write(image, "png", o));
            out.println("wrote " + file);
        }).open();
        demo.awaitClosed();
        // A frame still drawing (seconds, on a software renderer) is not waited for: the process ends without it.
        int code = demo.failure() == null ? Main.OK : Main.FAILED;
        if (!demo.awaitLabsReleased(java.time.Duration.ofMillis(100))) {
            // JOGL's exit hooks would wait for the context that frame holds (seconds on a software renderer):
            // the window is gone and the screenshots written, so the process ends without them.
            out.println(labName + ": quit while a frame was still drawing");
            out.flush();
            System.err.flush();
            Runtime.getRuntime().halt(code);
        }
        return code;
    }
}
