package viscomp.raytrace.scene;

/** Supersampling, "the most successful approach": compute the picture at a higher resolution and average. */
public enum Antialiasing {
    /** k x k samples on a regular grid in each pixel (k = 1: the pixel centre). */
    REGULAR,
    /** k x k stratified samples: one at a random place in each cell of the grid. */
    JITTERED,
    /** One sample at each pixel centre; k x k jittered samples only where a pixel differs from a neighbour. */
    ADAPTIVE;

    public String id() { return name().toLowerCase(java.util.Locale.ROOT); }
}
