package viscomp.raytrace.camera;

/** Which way the field of view is measured. */
public enum FovAxis {
    /** Across the image's width: the slides' "width / (2 tan(fov/2))". */
    HORIZONTAL,
    /** Across the height: gluPerspective's fovy, and the CSE167 scene format's. */
    VERTICAL;

    public String id() { return name().toLowerCase(java.util.Locale.ROOT); }
}
