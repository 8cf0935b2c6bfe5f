package viscomp.sampling;

import java.util.Arrays;
import java.util.Locale;
import java.util.stream.Collectors;

import viscomp.BadInputException;

/**
 * {@code GL_TEXTURE_MAG_FILTER}: how one level is read when a pixel covers less than a texel (λ <= 0).
 * The same two filters read a single level for the minification filters, so the sampler uses this enum
 * for "the filter within a level" too ({@link MinFilter#texelFilter()}).
 */
public enum MagFilter {
    /** The texel whose square contains (u, v): i = floor(u), j = floor(v). */
    NEAREST(0x2600),
    /** The four texels around (u, v), weighted by the fractions of u - 1/2 and v - 1/2 (bilinear). */
    LINEAR(0x2601);

    private final int glEnum;

    MagFilter(int glEnum) {
        this.glEnum = glEnum;
    }

    public int glEnum() {
        return glEnum;
    }

    public String id() {
        return name().toLowerCase(Locale.ROOT).replace('_', '-');
    }

    public static MagFilter fromId(String id) {
        for (MagFilter f : values()) if (f.id().equals(id)) return f;
        throw new BadInputException("unknown magnification filter '" + id + "': expected one of "
                + Arrays.stream(values()).map(MagFilter::id).collect(Collectors.joining(", ")));
    }
}
