package viscomp.cli;

import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.function.IntConsumer;

import javax.imageio.ImageIO;

import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

import viscomp.AtomicFiles;
import viscomp.BadInputException;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.geometry.TriangleIntersector;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.render.RenderOptions;
import viscomp.raytrace.render.RenderResult;
import viscomp.raytrace.render.Renderer;
import viscomp.raytrace.scene.Antialiasing;
import viscomp.raytrace.scene.OriginOffset;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;

@Command(name = "render", description = "Ray trace a scene file (YAML, or a CSE167 .test file) and write a PNG.")
final class RenderCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SCENE", description = "the scene file (.yaml or .test)")
    Path scenePath;

    @Option(names = "--width", description = "image width (default: the scene's)")
    Integer width;

    @Option(names = "--height", description = "image height (default: the scene's)")
    Integer height;

    @Option(names = "--spp", description = "samples per pixel, a square number (default: the scene's)")
    Integer spp;

    @Option(names = "--antialias", description = "regular, jittered or adaptive (default: the scene's)")
    String antialias;

    @Option(names = "--threads", description = "rendering threads (default: all cores)")
    Integer threads;

    @Option(names = "--accel", description = "accelerator: bvh, kdtree or none (default: the fastest that exists)")
    String accel;

    @Option(names = "--max-depth", description = "bounces after the primary ray; 0 is ray casting (default: the scene's)")
    Integer maxDepth;

    @Option(names = "--no-skip", description = "switch the scene analysis off: cast every ray, to compare counts and images")
    boolean noSkip;

    @Option(names = "--sphere-intersector", paramLabel = "FORM", description = "algebraic, geometric or precision-improved (default: the scene's)")
    String sphereIntersector;

    @Option(names = "--triangle-intersector", paramLabel = "TEST", description = "moller-trumbore or watertight (default: the scene's)")
    String triangleIntersector;

    @Option(names = "--origin-offset", paramLabel = "OFFSET", description = "where secondary rays start: none, fixed-epsilon or error-bound (default: the scene's)")
    String originOffset;

    @Option(names = "--origin-epsilon", paramLabel = "E", description = "the distance of fixed-epsilon, in scene units (default: the scene's, 1e-6)")
    Double originEpsilon;

    @Option(names = "--out", required = true, description = "the PNG to write")
    Path out;

    @Option(names = "--stats", description = "write the render's statistics (rays, tests, times) as JSON")
    Path stats;

    @Override
    public Integer call() {
        PrintWriter err = spec.commandLine().getErr();
        AcceleratorKind kind = accel == null ? Accelerators.best() : Accelerators.parse(accel);
        int threadCount = threads == null ? Runtime.getRuntime().availableProcessors() : threads;
        if (threadCount < 1 || threadCount > 1024) throw new BadInputException("--threads " + threadCount + ": expected 1 to 1024");
        Scene scene = SceneReader.read(scenePath);
        scene = scene.withSettings(overrides(scene.settings()));
        if (sphereIntersector != null || triangleIntersector != null) {
            scene = scene.withIntersectors(sphereIntersector == null ? null : sphereForm(sphereIntersector),
                    triangleIntersector == null ? null : triangleTest(triangleIntersector));
        }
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

    private RenderSettings overrides(RenderSettings s) {
        try {
            if (width != null || height != null) s = s.withSize(width != null ? width : s.width(), height != null ? height : s.height());
            if (spp != null || antialias != null) s = s.withSamples(spp != null ? spp : s.samplesPerPixel(), antialias != null ? antialiasing(antialias) : s.antialiasing());
            if (maxDepth != null) s = s.withMaxDepth(maxDepth);
            if (noSkip) s = s.withSkipUnneeded(false);
            if (originOffset != null || originEpsilon != null) {
                s = s.withOriginOffset(originOffset != null ? offset(originOffset) : s.originOffset(),
                        originEpsilon != null ? originEpsilon : s.originEpsilon());
            }
        } catch (IllegalArgumentException e) {
            throw new BadInputException(e.getMessage());
        }
        return s;
    }

    private static SphereIntersector sphereForm(String id) {
        SphereIntersector form = SphereIntersector.byId(id);
        if (form == null) throw new BadInputException("--sphere-intersector " + id + ": expected algebraic, geometric or precision-improved");
        return form;
    }

    private static TriangleIntersector triangleTest(String id) {
        TriangleIntersector test = TriangleIntersector.byId(id);
        if (test == null) throw new BadInputException("--triangle-intersector " + id + ": expected moller-trumbore or watertight");
        return test;
    }

    private static OriginOffset offset(String id) {
        OriginOffset o = OriginOffset.byId(id);
        if (o == null) throw new BadInputException("--origin-offset " + id + ": expected none, fixed-epsilon or error-bound");
        return o;
    }

    private static Antialiasing antialiasing(String id) {
        for (Antialiasing a : Antialiasing.values()) if (a.id().equals(id)) return a;
        throw new BadInputException("--antialias " + id + ": expected regular, jittered or adaptive");
    }
}
