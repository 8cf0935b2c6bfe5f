package viscomp.texture;

import java.io.File;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

import viscomp.BadInputException;

/**
 * Finds the images the labs load by file name, as the slides do ({@code new File("textures/Day.png")}):
 * first in the folder named by {@code -Dviscomp.textures=DIR}, then in {@code ./textures}, and last in the
 * copy packed into the jar (extracted once to a temporary folder), so {@code java -jar} works from anywhere.
 */
public final class TextureFiles {
    private static Path extracted;

    private TextureFiles() {}

    public static File file(String name) {
        String dir = System.getProperty("viscomp.textures");
        if (dir != null) {
            Path p = Path.of(dir, name);
            if (Files.isRegularFile(p)) return p.toFile();
        }
        Path local = Path.of("textures", name);
        if (Files.isRegularFile(local)) return local.toFile();
        return extract(name).toFile();
    }

    private static synchronized Path extract(String name) {
        try (InputStream in = TextureFiles.class.getClassLoader().getResourceAsStream("textures/" + name)) {
            if (in == null) {
                throw new BadInputException("textures/" + name, 0, "texture not found in ./textures or in the jar");
            }
            if (extracted == null) {
                extracted = Files.createTempDirectory("viscomp-textures");
                extracted.toFile().deleteOnExit();
            }
            Path target = extracted.resolve(name);
            if (!Files.exists(target)) {
                Files.copy(in, target, StandardCopyOption.REPLACE_EXISTING);
                target.toFile().deleteOnExit();
            }
            return target;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Checks that a user-given image file exists and is a file, naming it otherwise. */
    public static File requireReadable(File file) {
        if (!file.isFile()) throw new BadInputException(file.toPath(), "texture file not found (expected a PNG, JPEG or BMP image)");
        if (!file.canRead()) throw new BadInputException(file.toPath(), "texture file is not readable");
        return file;
    }
}
