package viscomp.raytrace.io;

import java.nio.file.Path;
import java.util.Set;

import viscomp.BadInputException;
import viscomp.raytrace.io.YamlNode.YamlMap;
import viscomp.raytrace.material.HeightField;
import viscomp.raytrace.material.ImageHeights;
import viscomp.raytrace.material.ImageTexture;
import viscomp.raytrace.material.Texture;
import viscomp.raytrace.scene.FilmEncoding;
import viscomp.sampling.ColorSpace;
import viscomp.sampling.Image;
import viscomp.sampling.MagFilter;
import viscomp.sampling.MinFilter;
import viscomp.sampling.MipPyramid;
import viscomp.sampling.Sampler;
import viscomp.sampling.WrapMode;

/**
 * Image textures and height maps from files, through {@code viscomp.sampling}: {@code file} (relative to the
 * scene), {@code wrapS}, {@code wrapT} (default repeat), {@code minFilter} (default linear-mipmap-linear) and
 * {@code magFilter} (default linear), named as in GL.
 */
final class ImageTextures {
    private ImageTextures() {}

    private static final Set<String> KEYS = Set.of("file", "wrapS", "wrapT", "minFilter", "magFilter");

    static Texture texture(YamlMap image, Path baseDir, FilmEncoding encoding) {
        String file = image.get("file").asString("file");
        // The numbers in the file are the numbers the film writes: decoded only if the film encodes sRGB.
        Sampler sampler = sampler(image, baseDir, encoding == FilmEncoding.SRGB ? ColorSpace.SRGB : ColorSpace.LINEAR);
        return new ImageTexture(sampler, file);
    }

    static HeightField heights(YamlMap image, Path baseDir) {
        return new ImageHeights(sampler(image, baseDir, ColorSpace.LINEAR));
    }

    private static Sampler sampler(YamlMap image, Path baseDir, ColorSpace space) {
        YamlNode fileNode = image.get("file");
        Path path = baseDir.resolve(fileNode.asString("file"));
        Image picture;
        try {
            picture = Image.read(path, space);
        } catch (BadInputException e) {
            throw fileNode.error("image " + path + ": " + e.getMessage());
        }
        WrapMode s = image.getEnum("wrapS", WrapMode.class, WrapMode.REPEAT);
        WrapMode t = image.getEnum("wrapT", WrapMode.class, WrapMode.REPEAT);
        MinFilter min = image.getEnum("minFilter", MinFilter.class, MinFilter.LINEAR_MIPMAP_LINEAR);
        MagFilter mag = image.getEnum("magFilter", MagFilter.class, MagFilter.LINEAR);
        image.finish("image", KEYS);
        return new Sampler(min.usesMipmaps() ? MipPyramid.build(picture) : MipPyramid.single(picture), s, t, min, mag);
    }
}
