package viscomp.raytrace.accel;

import java.util.Locale;

/** The acceleration structures {@code --accel} can choose. */
public enum AcceleratorKind {
    /** Test every primitive ({@link BruteForce}). */
    NONE,
    /** A bounding-volume hierarchy built by the surface area heuristic ({@link Bvh}). */
    BVH,
    /** A kd-tree, the slides' BSP tree, with SAH planes and mailboxing ({@link KdTree}). */
    KDTREE;

    public String id() { return name().toLowerCase(Locale.ROOT); }

    /** The kind for a command-line name, or null. */
    public static AcceleratorKind byId(String id) {
        for (AcceleratorKind k : values()) if (k.id().equals(id.toLowerCase(Locale.ROOT))) return k;
        return null;
    }
}
