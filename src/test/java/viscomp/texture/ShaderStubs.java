package viscomp.texture;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;

import viscomp.gl.Shaders;

/**
 * A lab's shader as a student gets it: a {@code BEGIN SOLUTION ... END SOLUTION} region replaced by its
 * {@code STUB:} lines (prefix removed, indentation kept), as the grading conventions say. Tests use it to
 * show that every stubbed GLSL region still compiles and shows the placeholder colour.
 */
final class ShaderStubs {
    private ShaderStubs() {}

    static final int MAGENTA = 0xff00ff;

    /** The number of solution regions in a lab's shader file (markers must pair and never nest). */
    static int regions(String lab, String file) {
        return solve(Shaders.read("shaders/" + lab + "/" + file), -1).regions;
    }

    /**
     * Writes {@code dir/<lab>/<file>} with region {@code index} (0-based) stubbed and the rest kept, and
     * runs {@code body} with the shaders read from {@code dir}.
     */
    static <T> T withStub(Path dir, String lab, String file, int index, Supplier<T> body) {
        String stubbed = solve(Shaders.read("shaders/" + lab + "/" + file), index).text;
        try {
            Files.createDirectories(dir.resolve(lab));
            Files.writeString(dir.resolve(lab).resolve(file), stubbed, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        Shaders.setOverrideDir(dir);
        try {
            return body.get();
        } finally {
            Shaders.setOverrideDir(null);
        }
    }

    private record Result(String text, int regions) {}

    private static Result solve(String source, int stubIndex) {
        List<String> out = new ArrayList<>();
        int region = -1;
        boolean inside = false;
        String[] lines = source.split("\n", -1);
        for (int i = 0; i < lines.length; i++) {
            String line = lines[i];
            String trimmed = line.trim();
            if (trimmed.equals("// BEGIN SOLUTION")) {
                if (inside) throw new IllegalStateException("nested BEGIN SOLUTION at line " + (i + 1));
                inside = true;
                region++;
                continue;
            }
            if (trimmed.equals("// END SOLUTION")) {
                if (!inside) throw new IllegalStateException("END SOLUTION without BEGIN at line " + (i + 1));
                inside = false;
                continue;
            }
            if (inside && region == stubIndex) {
                int at = line.indexOf("// STUB: ");
                if (at >= 0) out.add(line.substring(0, at) + line.substring(at + "// STUB: ".length()));
                continue;
            }
            if (inside && trimmed.startsWith("// STUB:")) continue;
            out.add(line);
        }
        if (inside) throw new IllegalStateException("BEGIN SOLUTION without END");
        return new Result(String.join("\n", out), region + 1);
    }
}
