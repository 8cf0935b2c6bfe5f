package viscomp.raytrace.scene;

/** How a linear colour becomes a byte. */
public enum FilmEncoding {
    /** The number is written as it is (the lecture's model, and the CSE167 course's). */
    LINEAR,
    /** The sRGB transfer curve, for scenes whose colours are physical (linear) light. */
    SRGB;

    public String id() { return name().toLowerCase(java.util.Locale.ROOT); }
}
