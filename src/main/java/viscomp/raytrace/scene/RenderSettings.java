package viscomp.raytrace.scene;

import java.util.HashMap;
import java.util.Map;

import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.geometry.TriangleIntersector;
import viscomp.raytrace.material.ShadingModel;
import viscomp.raytrace.math.Color;

/**
 * How a scene is rendered: everything a scene file's {@code render:} block (or the CSE167 format) can set, one
 * component per {@link RenderKey} (whose table names them, gives their defaults and the command line's flags).
 * Made by a {@link Builder}: {@code RenderSettings.builder().size(64, 48).set(RenderKey.MAX_DEPTH, 0).build()}.
 *
 * @param maxDepth bounces after the primary ray: 0 is ray casting (no reflection or refraction rays)
 * @param minWeight a reflection or refraction ray is cast only if its path's weight (the product of k_r or
 *     k_t along the path, largest channel) is at least this: a contribution below 1/256 cannot change a byte
 * @param specularNeedsLitSide see {@link viscomp.raytrace.material.Phong#illuminate}
 * @param sphereIntersector how the scene's spheres are intersected ({@link Scene#withSettings} switches them)
 * @param triangleIntersector how its triangles are
 * @param originOffset how secondary rays start off their surface (see {@link OriginOffset})
 * @param originEpsilon the distance of {@link OriginOffset#FIXED_EPSILON}, in scene units
 * @param skipUnneeded the scene analysis: skip work the scene does not need (false casts every ray, to compare)
 * @param shadows whether shadow rays are cast (false: every light reaches every point it faces)
 * @param reflection whether reflection rays are cast (false: k_r c_r is left out, as at the maximum depth)
 * @param refraction whether refraction rays are cast (false: k_t c_t is left out)
 */
public record RenderSettings(int width, int height, int samplesPerPixel, Antialiasing antialiasing, double adaptiveThreshold,
        int maxDepth, double minWeight, ShadingModel shading, boolean specularNeedsLitSide, boolean shadows,
        boolean reflection, boolean refraction,
        Color background, Color ambientLight, FilmEncoding encoding, Quantization quantization, int wavelengthBands,
        SphereIntersector sphereIntersector, TriangleIntersector triangleIntersector, OriginOffset originOffset,
        double originEpsilon, long seed, boolean skipUnneeded) {
    public static final double DEFAULT_MIN_WEIGHT = 1.0 / 256;
    public static final int MAX_DEPTH_LIMIT = 64;
    public static final OriginOffset DEFAULT_ORIGIN_OFFSET = OriginOffset.ERROR_BOUND;
    public static final double DEFAULT_ORIGIN_EPSILON = 1e-6;

    public RenderSettings {
        if (width < 1 || height < 1 || width > 16384 || height > 16384) {
            throw new IllegalArgumentException("the image size must be 1 to 16384 on each side, not " + width + "x" + height);
        }
        if (samplesPerPixel < 1 || samplesPerPixel > 4096) {
            throw new IllegalArgumentException("samples per pixel must be 1 to 4096, not " + samplesPerPixel);
        }
        int k = (int) Math.round(Math.sqrt(samplesPerPixel));
        if (k * k != samplesPerPixel) {
            throw new IllegalArgumentException("samples per pixel must be a square number (1, 4, 9, 16, ...) for a k x k grid, not "
                    + samplesPerPixel);
        }
        if (maxDepth < 0 || maxDepth > MAX_DEPTH_LIMIT) {
            throw new IllegalArgumentException("the maximum depth must be 0 to " + MAX_DEPTH_LIMIT + ", not " + maxDepth);
        }
        if (!(minWeight >= 0 && minWeight < 1)) {
            throw new IllegalArgumentException("the minimum path weight must be in [0, 1), not " + minWeight);
        }
        if (!(adaptiveThreshold >= 0) || !Double.isFinite(adaptiveThreshold)) {
            throw new IllegalArgumentException("the adaptive threshold must be a number >= 0, not " + adaptiveThreshold);
        }
        if (wavelengthBands < 1 || wavelengthBands > 64) {
            throw new IllegalArgumentException("wavelength bands must be 1 to 64, not " + wavelengthBands);
        }
        if (!background.isFinite() || !ambientLight.isFinite()) {
            throw new IllegalArgumentException("background and ambient light must be finite colours");
        }
        if (originOffset == null) throw new IllegalArgumentException("an origin offset is needed (none, fixed-epsilon or error-bound)");
        if (!(originEpsilon >= 0) || !Double.isFinite(originEpsilon)) {
            throw new IllegalArgumentException("the origin epsilon must be a number >= 0, not " + originEpsilon);
        }
    }

    /** Every key at its default. */
    public static RenderSettings defaults() { return builder().build(); }

    /** A builder with every key at its default. */
    public static Builder builder() { return new Builder(); }

    /** A builder holding these settings, to change some. */
    public Builder toBuilder() {
        Builder b = new Builder();
        for (RenderKey<?> key : RenderKey.ALL) b.copy(key, this);
        return b;
    }

    /** k of the k x k grid. */
    public int samplesPerSide() { return (int) Math.round(Math.sqrt(samplesPerPixel)); }

    /** Settings under construction: a value per {@link RenderKey}, its default until set. */
    public static final class Builder {
        private final Map<RenderKey<?>, Object> values = new HashMap<>();

        private Builder() {
            for (RenderKey<?> key : RenderKey.ALL) values.put(key, key.defaultValue());
        }

        public <T> Builder set(RenderKey<T> key, T value) {
            values.put(key, value);
            return this;
        }

        public <T> T get(RenderKey<T> key) { return key.type().cast(values.get(key)); }

        /** The image size: {@link RenderKey#WIDTH} and {@link RenderKey#HEIGHT}. */
        public Builder size(int width, int height) {
            return set(RenderKey.WIDTH, width).set(RenderKey.HEIGHT, height);
        }

        private <T> void copy(RenderKey<T> key, RenderSettings from) { set(key, key.valueIn(from)); }

        /** @throws IllegalArgumentException naming the value that is out of range */
        public RenderSettings build() {
            return new RenderSettings(get(RenderKey.WIDTH), get(RenderKey.HEIGHT), get(RenderKey.SAMPLES_PER_PIXEL),
                    get(RenderKey.ANTIALIASING), get(RenderKey.ADAPTIVE_THRESHOLD), get(RenderKey.MAX_DEPTH), get(RenderKey.MIN_WEIGHT),
                    get(RenderKey.SHADING), get(RenderKey.SPECULAR_NEEDS_LIT_SIDE), get(RenderKey.SHADOWS), get(RenderKey.REFLECTION),
                    get(RenderKey.REFRACTION), get(RenderKey.BACKGROUND),
                    get(RenderKey.AMBIENT_LIGHT), get(RenderKey.ENCODING), get(RenderKey.QUANTIZATION), get(RenderKey.WAVELENGTH_BANDS),
                    get(RenderKey.SPHERE_INTERSECTOR), get(RenderKey.TRIANGLE_INTERSECTOR), get(RenderKey.ORIGIN_OFFSET),
                    get(RenderKey.ORIGIN_EPSILON), get(RenderKey.SEED), get(RenderKey.SKIP_UNNEEDED));
        }
    }
}
