package viscomp.raytrace.scene;

import viscomp.raytrace.material.ShadingModel;
import viscomp.raytrace.math.Color;

/**
 * How a scene is rendered: everything a scene file's {@code render:} block (or the CSE167 format) can set.
 * The command line overrides some of these ({@code with...}).
 *
 * @param maxDepth bounces after the primary ray: 0 is ray casting (no reflection or refraction rays)
 * @param minWeight a reflection or refraction ray is cast only if its path's weight (the product of k_r or
 *     k_t along the path, largest channel) is at least this: a contribution below 1/256 cannot change a byte
 * @param specularNeedsLitSide see {@link viscomp.raytrace.material.Phong#illuminate}
 * @param skipUnneeded the scene analysis: skip work the scene does not need (false casts every ray, to compare)
 * @param originOffset how secondary rays start off their surface (see {@link OriginOffset})
 * @param originEpsilon the distance of {@link OriginOffset#FIXED_EPSILON}, in scene units
 */
public record RenderSettings(int width, int height, int samplesPerPixel, Antialiasing antialiasing, double adaptiveThreshold,
                             int maxDepth, double minWeight, ShadingModel shadingModel, boolean specularNeedsLitSide,
                             boolean shadows, Color background, Color ambientLight, FilmEncoding encoding,
                             Quantization quantization, int wavelengthBands, long seed, boolean skipUnneeded,
                             OriginOffset originOffset, double originEpsilon) {
    public static final double DEFAULT_MIN_WEIGHT = 1.0 / 256;
    public static final int MAX_DEPTH_LIMIT = 64;
    public static final OriginOffset DEFAULT_ORIGIN_OFFSET = OriginOffset.ERROR_BOUND;
    public static final double DEFAULT_ORIGIN_EPSILON = 1e-6;

    /** The settings with the default origin offset (as before offsets were selectable). */
    public RenderSettings(int width, int height, int samplesPerPixel, Antialiasing antialiasing, double adaptiveThreshold,
                          int maxDepth, double minWeight, ShadingModel shadingModel, boolean specularNeedsLitSide,
                          boolean shadows, Color background, Color ambientLight, FilmEncoding encoding,
                          Quantization quantization, int wavelengthBands, long seed, boolean skipUnneeded) {
        this(width, height, samplesPerPixel, antialiasing, adaptiveThreshold, maxDepth, minWeight, shadingModel, specularNeedsLitSide,
                shadows, background, ambientLight, encoding, quantization, wavelengthBands, seed, skipUnneeded,
                DEFAULT_ORIGIN_OFFSET, DEFAULT_ORIGIN_EPSILON);
    }

    public static RenderSettings defaults() {
        return new RenderSettings(640, 480, 1, Antialiasing.REGULAR, 0.1, 5, DEFAULT_MIN_WEIGHT, ShadingModel.PHONG, true,
                true, Color.BLACK, Color.WHITE, FilmEncoding.LINEAR, Quantization.ROUND, 3, 1, true);
    }

    public RenderSettings {
        if (width < 1 || height < 1 || width > 16384 || height > 16384) throw new IllegalArgumentException("the image size must be 1 to 16384 on each side, not " + width + "x" + height);
        if (samplesPerPixel < 1 || samplesPerPixel > 4096) throw new IllegalArgumentException("samples per pixel must be 1 to 4096, not " + samplesPerPixel);
        int k = (int) Math.round(Math.sqrt(samplesPerPixel));
        if (k * k != samplesPerPixel) throw new IllegalArgumentException("samples per pixel must be a square number (1, 4, 9, 16, ...) for a k x k grid, not " + samplesPerPixel);
        if (maxDepth < 0 || maxDepth > MAX_DEPTH_LIMIT) throw new IllegalArgumentException("the maximum depth must be 0 to " + MAX_DEPTH_LIMIT + ", not " + maxDepth);
        if (!(minWeight >= 0 && minWeight < 1)) throw new IllegalArgumentException("the minimum path weight must be in [0, 1), not " + minWeight);
        if (!(adaptiveThreshold >= 0) || !Double.isFinite(adaptiveThreshold)) throw new IllegalArgumentException("the adaptive threshold must be a number >= 0, not " + adaptiveThreshold);
        if (wavelengthBands < 1 || wavelengthBands > 64) throw new IllegalArgumentException("wavelength bands must be 1 to 64, not " + wavelengthBands);
        if (!background.isFinite() || !ambientLight.isFinite()) throw new IllegalArgumentException("background and ambient light must be finite colours");
        if (originOffset == null) throw new IllegalArgumentException("an origin offset is needed (none, fixed-epsilon or error-bound)");
        if (!(originEpsilon >= 0) || !Double.isFinite(originEpsilon)) throw new IllegalArgumentException("the origin epsilon must be a number >= 0, not " + originEpsilon);
    }

    /** k of the k x k grid. */
    public int samplesPerSide() { return (int) Math.round(Math.sqrt(samplesPerPixel)); }

    public RenderSettings withSize(int w, int h) {
        return new RenderSettings(w, h, samplesPerPixel, antialiasing, adaptiveThreshold, maxDepth, minWeight, shadingModel, specularNeedsLitSide, shadows, background, ambientLight, encoding, quantization, wavelengthBands, seed, skipUnneeded, originOffset, originEpsilon);
    }

    public RenderSettings withSamples(int spp, Antialiasing aa) {
        return new RenderSettings(width, height, spp, aa, adaptiveThreshold, maxDepth, minWeight, shadingModel, specularNeedsLitSide, shadows, background, ambientLight, encoding, quantization, wavelengthBands, seed, skipUnneeded, originOffset, originEpsilon);
    }

    public RenderSettings withMaxDepth(int depth) {
        return new RenderSettings(width, height, samplesPerPixel, antialiasing, adaptiveThreshold, depth, minWeight, shadingModel, specularNeedsLitSide, shadows, background, ambientLight, encoding, quantization, wavelengthBands, seed, skipUnneeded, originOffset, originEpsilon);
    }

    public RenderSettings withMinWeight(double w) {
        return new RenderSettings(width, height, samplesPerPixel, antialiasing, adaptiveThreshold, maxDepth, w, shadingModel, specularNeedsLitSide, shadows, background, ambientLight, encoding, quantization, wavelengthBands, seed, skipUnneeded, originOffset, originEpsilon);
    }

    public RenderSettings withShadows(boolean on) {
        return new RenderSettings(width, height, samplesPerPixel, antialiasing, adaptiveThreshold, maxDepth, minWeight, shadingModel, specularNeedsLitSide, on, background, ambientLight, encoding, quantization, wavelengthBands, seed, skipUnneeded, originOffset, originEpsilon);
    }

    public RenderSettings withSkipUnneeded(boolean on) {
        return new RenderSettings(width, height, samplesPerPixel, antialiasing, adaptiveThreshold, maxDepth, minWeight, shadingModel, specularNeedsLitSide, shadows, background, ambientLight, encoding, quantization, wavelengthBands, seed, on, originOffset, originEpsilon);
    }

    public RenderSettings withOriginOffset(OriginOffset offset, double epsilon) {
        return new RenderSettings(width, height, samplesPerPixel, antialiasing, adaptiveThreshold, maxDepth, minWeight, shadingModel, specularNeedsLitSide, shadows, background, ambientLight, encoding, quantization, wavelengthBands, seed, skipUnneeded, offset, epsilon);
    }

    public RenderSettings withShadingModel(ShadingModel model) {
        return new RenderSettings(width, height, samplesPerPixel, antialiasing, adaptiveThreshold, maxDepth, minWeight, model, specularNeedsLitSide, shadows, background, ambientLight, encoding, quantization, wavelengthBands, seed, skipUnneeded, originOffset, originEpsilon);
    }
}
