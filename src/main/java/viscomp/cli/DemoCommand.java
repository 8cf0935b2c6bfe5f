package viscomp.cli;

import java.nio.file.Path;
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
import viscomp.texture.Labs;
import viscomp.texture.ShadowMapLab;
import viscomp.versus.VersusKey;

@Command(name = "demo", description = "Open a lab in a window; Space/arrows/1-9 change the mode, P saves a screenshot, H prints the keys, Esc quits.")
final class DemoCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "LAB", description = "the lab's name (see `labs`)")
    String labName;

    @Mixin
    LabOptions options;

    @Option(names = "--size", defaultValue = "800x600", description = "window size WIDTHxHEIGHT (default: ${DEFAULT-VALUE})")
    String size;

    @Option(names = "--debug", description = "check glGetError after every lab step")
    boolean debug;

    @Option(names = "--screenshots", defaultValue = "out/screenshots", description = "where P writes (default: ${DEFAULT-VALUE})")
    Path screenshots;

    @Override
    public Integer call() throws Exception {
        int[] wh = Sizes.parse(size);
        GlLab<?> lab = Labs.byName(labName);
        options.applyTo(lab);
        String why = GlThread.whyUnavailable();
        if (why != null) {
            spec.commandLine().getErr().println("error: " + why);
            return Main.FAILED;
        }
        var out = new java.io.PrintStream(System.out, true);
        if (lab instanceof ShadowMapLab shadowMap) shadowMap.addKey(VersusKey.forDemo(shadowMap, wh[0], wh[1], screenshots, out));
        int[] shot = {0};
        new WindowRunner(lab, wh[0], wh[1], debug, screenshots, out, image -> {
            Path file = screenshots.resolve(lab.name() + "-" + lab.mode().id() + "-" + (++shot[0]) + ".png");
            AtomicFiles.write(file, o -> ImageIO.write(image, "png", o));
            out.println("wrote " + file);
        }).run();
        return Main.OK;
    }
}
