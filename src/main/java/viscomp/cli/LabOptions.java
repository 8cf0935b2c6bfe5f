package viscomp.cli;

import java.io.File;
import java.nio.file.Path;
import java.util.List;

import picocli.CommandLine.Option;

import viscomp.BadInputException;
import viscomp.gl.GlLab;
import viscomp.gl.Shaders;
import viscomp.texture.Labs;

/** Options shared by {@code demo} and {@code snapshot}. */
final class LabOptions {
    @Option(names = "--mode", description = "the mode to show (see `labs`)")
    String mode;

    @Option(names = "--compare", paramLabel = "A,B", description = "two modes of the lab side by side (A left, B right), "
            + "same camera and time, each half labelled")
    String compare;

    @Option(names = "--texture", description = "an image to use instead of the lab's main texture")
    File texture;

    @Option(names = "--shaders", description = "a folder with <lab>/<name>.vert|.frag that replaces the built-in shaders")
    Path shaders;

    /** Whether {@code --compare} was given. */
    boolean comparing() {
        return compare != null;
    }

    /**
     * The lab with these options applied; with {@code --compare A,B} two instances of it, the left one in mode A
     * and the right one in mode B (two instances, so each keeps its own state, as it would alone).
     */
    List<GlLab<?>> labs(String name) {
        if (compare == null) {
            GlLab<?> lab = Labs.byName(name);
            applyTo(lab);
            return List.of(lab);
        }
        if (mode != null) throw new BadInputException("--compare A,B sets the modes of both halves: give it without --mode");
        String[] modes = compare.split(",", -1);
        if (modes.length != 2 || modes[0].isBlank() || modes[1].isBlank()) {
            throw new BadInputException("--compare takes two modes as A,B (e.g. --compare nearest,linear), not '" + compare + "'");
        }
        GlLab<?> left = Labs.byName(name), right = Labs.byName(name);
        applyTo(left);
        applyTo(right);
        left.selectMode(modes[0].trim());
        right.selectMode(modes[1].trim());
        return List.of(left, right);
    }

    void applyTo(GlLab<?> lab) {
        if (mode != null) lab.selectMode(mode);
        if (texture != null) lab.setTextureFile(texture);
        if (shaders != null) {
            if (!java.nio.file.Files.isDirectory(shaders)) throw new BadInputException(shaders, "--shaders: not a folder");
            Shaders.setOverrideDir(shaders);
        }
    }
}
