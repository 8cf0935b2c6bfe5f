package viscomp.cli;

import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;

import javax.imageio.ImageIO;

import viscomp.AtomicFiles;
import viscomp.Stubs;
import viscomp.gl.GlLab;
import viscomp.gl.GlThread;
import viscomp.gl.GlUnavailableException;
import viscomp.gl.LabMode;
import viscomp.gl.Snapshots;
import viscomp.raytrace.io.DefaultScene;
import viscomp.raytrace.render.RenderOptions;
import viscomp.raytrace.render.RenderResult;
import viscomp.raytrace.render.Renderer;
import viscomp.raytrace.scene.Scene;
import viscomp.texture.Labs;

/**
 * The main job (no command): the default ray-traced scene and a snapshot of every mode of every lab
 * that this machine can make, into {@code out/}, then a table of what was written and how long it took.
 */
final class MainJob {
    private final Path outDir;
    private final PrintWriter out;
    private final List<String[]> rows = new ArrayList<>();

    MainJob(Path outDir, PrintWriter out) {
        this.outDir = outDir;
        this.out = out;
    }

    int run() {
        boolean failed = false;
        failed |= renderDefaultScene();
        failed |= snapshotLabs();
        printTable();
        return failed ? Main.FAILED : Main.OK;
    }

    /** The embedded default scene (scenes/whitted.yaml), ray traced into out/whitted.png. @return true if something failed */
    private boolean renderDefaultScene() {
        Path file = outDir.resolve("whitted.png");
        long start = System.nanoTime();
        try {
            Scene scene = DefaultScene.read();
            RenderResult result = Renderer.render(scene, RenderOptions.defaults(), null);
            BufferedImage image = result.image();
            AtomicFiles.write(file, o -> ImageIO.write(image, "png", o));
            rows.add(new String[] {file.toString(), millis(start), String.format("ok (%d rays, %s)",
                    result.stats().totalRays(), result.stats().accelerator())});
            return false;
        } catch (RuntimeException e) {
            rows.add(new String[] {file.toString(), millis(start), failure(e)});
            return true;
        }
    }

    /** "NOT DONE YET: Lab N (...) step K: ..." for a student's unwritten step, else "FAILED: " and the message. */
    private static String failure(RuntimeException e) {
        return Stubs.stubMessage(e).map(stub -> "NOT DONE YET: " + stub).orElse("FAILED: " + e.getMessage());
    }

    /** @return true if something failed */
    private boolean snapshotLabs() {
        String why = GlThread.whyUnavailable();
        if (why != null) {
            rows.add(new String[] {"(labs)", "-", "skipped: " + why});
            return false;
        }
        boolean failed = false;
        try (GlThread gl = GlThread.start()) {
            for (GlLab<?> lab : Labs.all()) {
                for (LabMode mode : lab.modes()) {
                    GlLab<?> fresh = Labs.byName(lab.name());
                    fresh.selectMode(mode.id());
                    Path file = outDir.resolve("labs").resolve(fresh.name() + "-" + fresh.mode().id() + ".png");
                    long start = System.nanoTime();
                    Stubs.clearReached();
                    try {
                        BufferedImage image = Snapshots.renderSelectedMode(gl, fresh, 512, 512, 2, Duration.ofMinutes(2));
                        if (!Stubs.reached().isEmpty()) {
                            // A GLSL stub's magenta placeholder is no snapshot: not written, and the job fails.
                            rows.add(new String[] {file.toString(), millis(start), "NOT DONE YET: " + Stubs.reached().get(0)});
                            failed = true;
                            continue;
                        }
                        AtomicFiles.write(file, o -> ImageIO.write(image, "png", o));
                        rows.add(new String[] {file.toString(), millis(start), "ok"});
                    } catch (RuntimeException e) {
                        rows.add(new String[] {file.toString(), millis(start), failure(e)});
                        failed = true;
                    }
                }
            }
        } catch (GlUnavailableException e) {
            rows.add(new String[] {"(labs)", "-", "skipped: " + e.getMessage()});
        }
        return failed;
    }

    private static String millis(long start) {
        return String.format("%.0f ms", (System.nanoTime() - start) / 1e6);
    }

    private void printTable() {
        int w = "file".length();
        for (String[] r : rows) w = Math.max(w, r[0].length());
        out.printf("%-" + w + "s  %9s  %s%n", "file", "time", "status");
        for (String[] r : rows) out.printf("%-" + w + "s  %9s  %s%n", r[0], r[1], r[2]);
        out.flush();
    }
}
