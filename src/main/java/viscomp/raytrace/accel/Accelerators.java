package viscomp.raytrace.accel;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Function;

import viscomp.BadInputException;
import viscomp.raytrace.geometry.Shape;

/**
 * Which accelerators exist and how to build them. A new structure registers here by returning its builder
 * from {@link #builder}; it then becomes selectable with {@code --accel} and, if it is listed earlier in
 * {@link #PREFERENCE}, the default.
 */
public final class Accelerators {
    private Accelerators() {}

    /** The default is the first of these that exists. */
    private static final AcceleratorKind[] PREFERENCE = {AcceleratorKind.BVH, AcceleratorKind.KDTREE, AcceleratorKind.NONE};

    /** The builder for {@code kind}, or null while that structure is not built yet. */
    static Function<List<Shape>, Accelerator> builder(AcceleratorKind kind) {
        return switch (kind) {
            case NONE -> BruteForce::new;
            case BVH -> Bvh::new;
            case KDTREE -> KdTree::new;
        };
    }

    public static boolean isAvailable(AcceleratorKind kind) { return builder(kind) != null; }

    /** The kinds that can be built now. */
    public static List<AcceleratorKind> available() {
        List<AcceleratorKind> kinds = new ArrayList<>();
        for (AcceleratorKind k : AcceleratorKind.values()) if (isAvailable(k)) kinds.add(k);
        return kinds;
    }

    /**
     * The fastest kind that exists and can run: in the student skeleton the BVH's two lab steps (the slab test,
     * the SAH cost) are stubs until written, and until then the default is the kd-tree, so that rendering works
     * as soon as the lecture's other steps do. ({@code --accel bvh} still chooses the BVH, and names the step.)
     */
    public static AcceleratorKind best() {
        for (AcceleratorKind k : PREFERENCE) if (isAvailable(k) && (k != AcceleratorKind.BVH || Bvh.labStepsWritten())) return k;
        return AcceleratorKind.NONE;
    }

    /** Parses a {@code --accel} value; unknown or not-yet-built kinds are bad input (exit code 2). */
    public static AcceleratorKind parse(String id) {
        AcceleratorKind kind = AcceleratorKind.byId(id);
        List<String> names = available().stream().map(AcceleratorKind::id).toList();
        if (kind == null) throw new BadInputException("--accel " + id + ": unknown accelerator; expected one of " + names);
        if (!isAvailable(kind)) {
            throw new BadInputException("--accel " + id + ": this accelerator is not built yet; available: " + names);
        }
        return kind;
    }

    public static Accelerator build(AcceleratorKind kind, List<Shape> shapes) {
        Function<List<Shape>, Accelerator> b = builder(kind);
        if (b == null) throw new BadInputException("accelerator '" + kind.id() + "' is not built yet; available: "
                + available().stream().map(AcceleratorKind::id).toList());
        return b.apply(shapes);
    }
}
