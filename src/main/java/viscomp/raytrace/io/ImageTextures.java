package viscomp.raytrace.io;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Iterator;

import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import java.util.Set;

import viscomp.BadInputException;
import viscomp.raytrace.io.YamlNode.YamlMap;
import viscomp.raytrace.material.HeightField;
import viscomp.raytrace.material.ImageHeights;
import viscomp.raytrace.material.ImageTexture;
import viscomp.raytrace.material.Texture;
import viscomp.raytrace.scene.FilmEncoding;
import viscomp.raytrace.scene.MemoryBudget;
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

    /**
     * Bytes a texel takes while a texture is read: the decoded 8-bit image (4), the float image the sampler filters (16),
     * and its MIP levels (a third of that), rounded up.
     */
    static final long BYTES_PER_TEXEL = 4 + 16 + 6;

    /** The width and height an image file's header declares, or null when no reader knows the file (Image.read then says so). */
    static int[] headerSize(Path path) {
        try (ImageInputStream in = ImageIO.createImageInputStream(path.toFile())) {
            if (in == null) return null;
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) return null;
            ImageReader reader = readers.next();
            try {
                reader.setInput(in, true, true);
                return new int[] {reader.getWidth(0), reader.getHeight(0)};
            } finally {
                reader.dispose();
            }
        } catch (IOException | RuntimeException e) {
            return null; // a header that cannot be read: decoding it reports the problem
        }
    }

    private static Sampler sampler(YamlMap image, Path baseDir, ColorSpace space) {
        YamlNode fileNode = image.get("file");
        Path path = baseDir.resolve(fileNode.asString("file"));
        int[] size = headerSize(path);
        if (size != null) {
            long texels = (long) size[0] * size[1];
            String refusal = MemoryBudget.check("the " + size[0] + "x" + size[1] + " texture", BYTES_PER_TEXEL * texels, null,
                    "use a smaller image");
            if (refusal != null) throw fileNode.error("image " + path + ": " + refusal);
        }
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
