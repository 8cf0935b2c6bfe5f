package viscomp.raytrace.io;

import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

import viscomp.raytrace.scene.Scene;

/** The Whitted-style default scene, embedded in the jar (a copy of scenes/whitted.yaml) so the main job needs no files. */
public final class DefaultScene {
    private DefaultScene() {}

    public static final String RESOURCE = "/scenes/whitted.yaml";

    public static Scene read() {
        try (InputStream in = DefaultScene.class.getResourceAsStream(RESOURCE)) {
            if (in == null) throw new IllegalStateException("the default scene " + RESOURCE + " is missing from the classpath");
            return SceneReader.readYaml("whitted.yaml (embedded)", new InputStreamReader(in, StandardCharsets.UTF_8), Path.of("."));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
