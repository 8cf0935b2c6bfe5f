package viscomp.raytrace.io;

import java.nio.file.Path;

import viscomp.raytrace.io.YamlNode.YamlMap;
import viscomp.raytrace.material.HeightField;
import viscomp.raytrace.material.Texture;

/** Image textures and height maps from files, through viscomp.sampling (its MIP pyramids, wrap and filter modes). */
final class ImageTextures {
    private ImageTextures() {}

    static Texture texture(YamlMap image, Path baseDir) {
        throw image.error("image textures read images through viscomp.sampling, which is not merged into this branch yet");
    }

    static HeightField heights(YamlMap image, Path baseDir) {
        throw image.error("height maps read images through viscomp.sampling, which is not merged into this branch yet");
    }
}
