package viscomp.raytrace.scene;

/** Rounding of 255 c (after clamping c to [0, 1]) to a byte. */
public enum Quantization {
    /** Nearest byte: (int) (255 c + 0.5). */
    ROUND,
    /** (int) (255 c): what the CSE167 course's renderer did, and its grader expects. */
    TRUNCATE;

    public String id() { return name().toLowerCase(java.util.Locale.ROOT); }
}
