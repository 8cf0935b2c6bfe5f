package viscomp.cli;

import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.function.IntConsumer;

import javax.imageio.ImageIO;

import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;
import picocli.CommandLine.Command;
import picocli.CommandLine.IModelTransformer;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParseResult;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

import viscomp.AtomicFiles;
import viscomp.BadInputException;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.render.RenderOptions;
import viscomp.raytrace.render.RenderResult;
import viscomp.raytrace.render.Renderer;
import viscomp.raytrace.scene.Antialiasing;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;

@Command(name = "render", description = "Ray trace a scene file (YAML, or a CSE167 .test file) and write a PNG.", modelTransformer = RenderCommand.SettingFlags.class)
final class RenderCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SCENE", description = "the scene file (.yaml or .test)")
    Path scenePath;

    @Option(names = "--threads", description = "rendering threads (default: all cores)")
    Integer threads;

    @Option(names = "--accel", description = "accelerator: bvh, kdtree or none (default: the fastest that exists)")
    String accel;

    @Option(names = "--out", required = true, description = "the PNG to write")
    Path out;

    @Option(names = "--stats", description = "write the render's statistics (rays, tests, times) as JSON")
    Path stats;

    /** The options that override the scene's settings: one per {@link RenderKey} with a flag, from that table. */
    static final class SettingFlags implements IModelTransformer {
        @Override
        public CommandSpec transform(CommandSpec command) {
            for (RenderKey<?> key : RenderKey.ALL) {
                RenderKey.Flag flag = key.flag();
                if (flag == null) continue;
                OptionSpec.Builder option = OptionSpec.builder(flag.name()).description(flag.description());
                if (key.type() == Boolean.class) option.arity("0").type(boolean.class);
                else option.paramLabel(flag.label()).type(key.type().isEnum() ? String.class : key.type());
                command.addOption(option.build());
            }
            return command;
        }
    }

    @Override
    public Integer call() {
        PrintWriter err = spec.commandLine().getErr();
        AcceleratorKind kind = accel == null ? Accelerators.best() : Accelerators.parse(accel);
        int threadCount = threads == null ? Runtime.getRuntime().availableProcessors() : threads;
        if (threadCount < 1 || threadCount > 1024) throw new BadInputException("--threads " + threadCount + ": expected 1 to 1024");
        Scene scene = SceneReader.read(scenePath);
        scene = scene.withSettings(overrides(scene.settings()));
        RenderSettings s = scene.settings();

        RenderResult result;
        boolean terminal = System.console() != null;
        if (terminal) {
            int rows = s.height() * (s.antialiasing() == Antialiasing.ADAPTIVE && s.samplesPerPixel() > 1 ? 2 : 1);
            try (ProgressBar bar = new ProgressBarBuilder().setTaskName("render").setInitialMax(rows)
                    .setStyle(ProgressBarStyle.ASCII).setUpdateIntervalMillis(200).continuousUpdate().build()) {
                IntConsumer progress = bar::stepTo;
                result = Renderer.render(scene, new RenderOptions(threadCount, kind), progress);
            }
        } else {
            result = Renderer.render(scene, new RenderOptions(threadCount, kind), null);
        }
        BufferedImage image = result.image();
        AtomicFiles.write(out, o -> {
            if (!ImageIO.write(image, "png", o)) throw new java.io.IOException("no PNG writer");
        });
        if (stats != null) AtomicFiles.writeString(stats, result.stats().toJson());
        spec.commandLine().getOut().printf("wrote %s (%dx%d, %d spp, %s, %d threads, accel %s): build %.0f ms, render %.0f ms, %d rays%n",
                out, s.width(), s.height(), s.samplesPerPixel(), s.antialiasing().id(), result.stats().threads(),
                result.stats().accelerator(), result.stats().buildMillis(), result.stats().renderMillis(), result.stats().totalRays());
        err.flush();
        return Main.OK;
    }

    /** The scene's settings with every flag given on the command line applied. */
    private RenderSettings overrides(RenderSettings s) {
        return overrides(spec.commandLine().getParseResult(), s);
    }

    /** {@code s} with every {@link SettingFlags} flag in {@code given} applied (also {@code view}'s). */
    static RenderSettings overrides(ParseResult given, RenderSettings s) {
        RenderSettings.Builder b = s.toBuilder();
        for (RenderKey<?> key : RenderKey.ALL) {
            if (key.flag() == null || !given.hasMatchedOption(key.flag().name())) continue;
            override(b, key, given.matchedOptionValue(key.flag().name(), null));
        }
        try {
            return b.build();
        } catch (IllegalArgumentException e) {
            throw new BadInputException(e.getMessage());
        }
    }

    /** Sets {@code key} from its flag's value: a boolean key's flag switches it off; an enum's value is one of its names. */
    private static <T> void override(RenderSettings.Builder b, RenderKey<T> key, Object value) {
        if (key.type() == Boolean.class) {
            b.set(key, key.type().cast(false));
        } else if (key.type().isEnum()) {
            T choice = key.byId((String) value);
            if (choice == null) throw new BadInputException(key.flag().name() + " " + value + ": expected " + oneOf(key.ids()));
            b.set(key, choice);
        } else {
            b.set(key, key.type().cast(value));
        }
    }

    /** "a, b or c". */
    private static String oneOf(List<String> ids) {
        return ids.size() == 1 ? ids.get(0) : String.join(", ", ids.subList(0, ids.size() - 1)) + " or " + ids.get(ids.size() - 1);
    }
}
