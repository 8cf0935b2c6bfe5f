package viscomp.raytrace.scene;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.function.Function;

import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.geometry.TriangleIntersector;
import viscomp.raytrace.material.ShadingModel;
import viscomp.raytrace.math.Color;

/**
 * One key of a scene's {@code render:} block, in the one table ({@link #ALL}) that the scene reader, the
 * {@code render} command and {@code --stats} share: its name (in scene files and in {@code --stats}), its type and
 * default, the {@link RenderSettings} component it sets, and the command-line flag that overrides it, if any.
 *
 * <p>A new setting is a component of {@link RenderSettings} (with its place in {@link RenderSettings.Builder#build})
 * and a key here; the scene reader, the command line and the builder take it from the table.
 *
 * @param <T> the value's type: Integer, Long, Double, Boolean, {@link Color} or an enum
 */
public final class RenderKey<T> {
    /**
     * A command-line flag: its name, the label of its value and its help. The flag of a boolean key takes no value
     * and switches the setting off (so its name says "no").
     */
    public record Flag(String name, String label, String description) {}

    public static final RenderKey<Integer> WIDTH = key("width", Integer.class, 640, RenderSettings::width)
            .flag("--width", "<width>", "image width (default: the scene's)");
    public static final RenderKey<Integer> HEIGHT = key("height", Integer.class, 480, RenderSettings::height)
            .flag("--height", "<height>", "image height (default: the scene's)");
    public static final RenderKey<Integer> SAMPLES_PER_PIXEL = key("samplesPerPixel", Integer.class, 1, RenderSettings::samplesPerPixel)
            .flag("--spp", "<spp>", "samples per pixel, a square number (default: the scene's)");
    public static final RenderKey<Antialiasing> ANTIALIASING = choice("antialiasing", Antialiasing.class, Antialiasing.REGULAR,
            RenderSettings::antialiasing, Antialiasing::id)
            .flag("--antialias", "<antialias>", "regular, jittered or adaptive (default: the scene's)");
    public static final RenderKey<Double> ADAPTIVE_THRESHOLD = key("adaptiveThreshold", Double.class, 0.1,
            RenderSettings::adaptiveThreshold);
    public static final RenderKey<Integer> MAX_DEPTH = key("maxDepth", Integer.class, 5, RenderSettings::maxDepth)
            .flag("--max-depth", "<maxDepth>", "bounces after the primary ray; 0 is ray casting (default: the scene's)");
    public static final RenderKey<Double> MIN_WEIGHT = key("minWeight", Double.class, RenderSettings.DEFAULT_MIN_WEIGHT,
            RenderSettings::minWeight);
    public static final RenderKey<ShadingModel> SHADING = choice("shading", ShadingModel.class, ShadingModel.PHONG, RenderSettings::shading,
            ShadingModel::id);
    public static final RenderKey<Boolean> SPECULAR_NEEDS_LIT_SIDE = key("specularNeedsLitSide", Boolean.class, true,
            RenderSettings::specularNeedsLitSide);
    public static final RenderKey<Boolean> SHADOWS = key("shadows", Boolean.class, true, RenderSettings::shadows)
            .flag("--no-shadows", null, "cast no shadow rays: every light reaches every point that faces it");
    public static final RenderKey<Boolean> REFLECTION = key("reflection", Boolean.class, true, RenderSettings::reflection)
            .flag("--no-reflection", null, "cast no reflection rays (k_r c_r left out, as at the maximum depth)");
    public static final RenderKey<Boolean> REFRACTION = key("refraction", Boolean.class, true, RenderSettings::refraction)
            .flag("--no-refraction", null, "cast no refraction rays (k_t c_t left out)");
    public static final RenderKey<Color> BACKGROUND = key("background", Color.class, Color.BLACK, RenderSettings::background);
    public static final RenderKey<Color> AMBIENT_LIGHT = key("ambientLight", Color.class, Color.WHITE, RenderSettings::ambientLight);
    public static final RenderKey<FilmEncoding> ENCODING = choice("encoding", FilmEncoding.class, FilmEncoding.LINEAR,
            RenderSettings::encoding, FilmEncoding::id);
    public static final RenderKey<Quantization> QUANTIZATION = choice("quantization", Quantization.class, Quantization.ROUND,
            RenderSettings::quantization, Quantization::id);
    public static final RenderKey<Integer> WAVELENGTH_BANDS = key("wavelengthBands", Integer.class, 3, RenderSettings::wavelengthBands);
    public static final RenderKey<SphereIntersector> SPHERE_INTERSECTOR = choice("sphereIntersector", SphereIntersector.class,
            SphereIntersector.GEOMETRIC, RenderSettings::sphereIntersector, SphereIntersector::id)
            .flag("--sphere-intersector", "FORM", "algebraic, geometric or precision-improved (default: the scene's)");
    public static final RenderKey<TriangleIntersector> TRIANGLE_INTERSECTOR = choice("triangleIntersector", TriangleIntersector.class,
            TriangleIntersector.MOLLER_TRUMBORE, RenderSettings::triangleIntersector, TriangleIntersector::id)
            .flag("--triangle-intersector", "TEST", "moller-trumbore or watertight (default: the scene's)");
    public static final RenderKey<OriginOffset> ORIGIN_OFFSET = choice("originOffset", OriginOffset.class,
            RenderSettings.DEFAULT_ORIGIN_OFFSET, RenderSettings::originOffset, OriginOffset::id)
            .flag("--origin-offset", "OFFSET", "where secondary rays start: none, fixed-epsilon or error-bound (default: the scene's)");
    public static final RenderKey<Double> ORIGIN_EPSILON = key("originEpsilon", Double.class, RenderSettings.DEFAULT_ORIGIN_EPSILON,
            RenderSettings::originEpsilon)
            .flag("--origin-epsilon", "E", "the distance of fixed-epsilon, in scene units (default: the scene's, 1e-6)");
    public static final RenderKey<Long> SEED = key("seed", Long.class, 1L, RenderSettings::seed);
    public static final RenderKey<Boolean> SKIP_UNNEEDED = key("skipUnneeded", Boolean.class, true, RenderSettings::skipUnneeded)
            .flag("--no-skip", null, "switch the scene analysis off: cast every ray, to compare counts and images");

    /** Every key, in the order of {@link RenderSettings}' components. */
    public static final List<RenderKey<?>> ALL = List.of(WIDTH, HEIGHT, SAMPLES_PER_PIXEL, ANTIALIASING, ADAPTIVE_THRESHOLD, MAX_DEPTH,
            MIN_WEIGHT, SHADING, SPECULAR_NEEDS_LIT_SIDE, SHADOWS, REFLECTION, REFRACTION, BACKGROUND, AMBIENT_LIGHT, ENCODING,
            QUANTIZATION, WAVELENGTH_BANDS,
            SPHERE_INTERSECTOR, TRIANGLE_INTERSECTOR, ORIGIN_OFFSET, ORIGIN_EPSILON, SEED, SKIP_UNNEEDED);

    private final String name;
    private final Class<T> type;
    private final T defaultValue;
    private final Function<RenderSettings, T> value;
    /** An enum's name in scene files and on the command line; null for other types. */
    private final Function<T, String> id;
    private final Flag flag;

    private RenderKey(String name, Class<T> type, T defaultValue, Function<RenderSettings, T> value, Function<T, String> id, Flag flag) {
        this.name = name;
        this.type = type;
        this.defaultValue = defaultValue;
        this.value = value;
        this.id = id;
        this.flag = flag;
    }

    private static <T> RenderKey<T> key(String name, Class<T> type, T defaultValue, Function<RenderSettings, T> value) {
        return new RenderKey<>(name, type, defaultValue, value, null, null);
    }

    private static <E extends Enum<E>> RenderKey<E> choice(String name, Class<E> type, E defaultValue, Function<RenderSettings, E> value,
            Function<E, String> id) {
        return new RenderKey<>(name, type, defaultValue, value, id, null);
    }

    private RenderKey<T> flag(String flagName, String label, String description) {
        return new RenderKey<>(name, type, defaultValue, value, id, new Flag(flagName, label, description));
    }

    /** The key in scene files and in {@code --stats}. */
    public String name() { return name; }

    public Class<T> type() { return type; }

    public T defaultValue() { return defaultValue; }

    /** This key's value in {@code settings}. */
    public T valueIn(RenderSettings settings) { return value.apply(settings); }

    /** The command-line flag, or null when the command line does not override this key. */
    public Flag flag() { return flag; }

    /** The names of an enum key's values ({@code regular}, {@code jittered}, ...); empty for other types. */
    public List<String> ids() {
        List<String> ids = new ArrayList<>();
        if (id != null) for (T v : type.getEnumConstants()) ids.add(id.apply(v));
        return ids;
    }

    /** The enum value of that name, or null. */
    public T byId(String text) {
        if (id != null) for (T v : type.getEnumConstants()) if (id.apply(v).equals(text)) return v;
        return null;
    }

    /** Every key's name, in table order: what a {@code render:} block may hold. */
    public static Set<String> names() {
        Set<String> names = new LinkedHashSet<>();
        for (RenderKey<?> k : ALL) names.add(k.name);
        return names;
    }

    @Override
    public String toString() { return name; }
}
