package viscomp.raytrace.render;

import java.util.Locale;

import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.scene.Antialiasing;
import viscomp.raytrace.scene.MemoryBudget;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;
import viscomp.raytrace.scene.SceneObject;

/**
 * What a render will allocate, estimated before it starts: the {@link Film} (three floats a pixel), adaptive
 * supersampling's refine flags (a bit a pixel), the 8-bit image the film becomes (an int a pixel, made while the film is
 * still held), the acceleration structure while it is built (bytes a primitive, measured), the structures that find
 * coincident surfaces of transparent meshes, and each thread's traversal memory. The scene itself (meshes,
 * textures) is already in the heap: its readers checked it before reading ({@link MemoryBudget}).
 *
 * <p>The same estimate serves every entry point that renders ({@code render}, {@code bench}, {@code view}): {@link Renderer}
 * checks it first; a caller that allocates more of its own (a window's frame buffer) adds that with {@link #plus}.
 */
public record RenderMemory(long film, long flags, long image, long structures, long threads) {
    /**
     * Peak bytes a primitive while the BVH is built (its references, boxes and centroids, the build's order, the nodes;
     * measured at 199 on a million-triangle height field with 64 MiB of young garbage included, see docs/robustness.md).
     */
    static final long BVH_BYTES_PER_PRIMITIVE = 200;
    /** The same for the kd-tree, whose references are duplicated where planes cut primitives (measured: 357). */
    static final long KDTREE_BYTES_PER_PRIMITIVE = 400;
    /** A thread's kd-tree mailbox: an int a reference. */
    static final long MAILBOX_BYTES_PER_PRIMITIVE = 4;
    /** A thread's own records (hit records, surfaces, shading points per recursion level, the sample offsets), generously. */
    static final long BYTES_PER_THREAD = 1L << 20;

    /** The estimate for rendering {@code scene} with {@code options}. */
    public static RenderMemory of(Scene scene, RenderOptions options) {
        RenderSettings s = scene.settings();
        long pixels = (long) s.width() * s.height();
        boolean adaptive = s.antialiasing() == Antialiasing.ADAPTIVE && s.samplesPerPixel() > 1;
        long primitives = 0, mediaPrimitives = 0;
        java.util.Set<viscomp.raytrace.material.Material> transparentMaterials = java.util.Collections
                .newSetFromMap(new java.util.IdentityHashMap<>());
        for (SceneObject o : scene.objects()) {
            long n = o.shape().primitiveCount();
            primitives += n;
            if (o.material().isTransparent()) transparentMaterials.add(o.material());
            if (o.material().isTransparent() && n > 1) mediaPrimitives += n;
        }
        if (transparentMaterials.size() < 2) mediaPrimitives = 0; // Media searches for coincident surfaces only between media
        long perPrimitive = switch (options.accelerator()) {
            case NONE -> 0;
            case BVH -> BVH_BYTES_PER_PRIMITIVE;
            case KDTREE -> KDTREE_BYTES_PER_PRIMITIVE;
        };
        int threads = Math.max(1, Math.min(options.threads(), s.height()));
        long mailbox = options.accelerator() == AcceleratorKind.KDTREE ? MAILBOX_BYTES_PER_PRIMITIVE * primitives : 0;
        return new RenderMemory(pixels * Film.BYTES_PER_PIXEL, adaptive ? (pixels + 7) / 8 : 0, pixels * Integer.BYTES,
                perPrimitive * primitives + KDTREE_BYTES_PER_PRIMITIVE * mediaPrimitives, threads * (BYTES_PER_THREAD + mailbox));
    }

    /** This estimate with {@code bytes} more of the caller's own in {@link #structures}. */
    public RenderMemory plus(long bytes) {
        return new RenderMemory(film, flags, image, structures + bytes, threads);
    }

    public long total() { return film + flags + image + structures + threads; }

    /** "film 3.0 GiB, image 1.0 GiB, structures 12 MiB" (the parts of a mebibyte or more; the film always). */
    public String parts() {
        StringBuilder b = new StringBuilder("film ").append(MemoryBudget.size(film));
        part(b, "refine flags", flags);
        part(b, "image", image);
        part(b, "structures", structures);
        part(b, "threads", threads);
        return b.toString();
    }

    private static void part(StringBuilder b, String name, long bytes) {
        if (bytes >= 1L << 20) b.append(", ").append(name).append(' ').append(MemoryBudget.size(bytes));
    }

    /**
     * Refuses the render of {@code scene} (bad input naming its file, exit 2 on the command line) if this estimate does not
     * fit in the heap.
     */
    public void require(Scene scene) {
        RenderSettings s = scene.settings();
        MemoryBudget.require(scene.name(), String.format(Locale.ROOT, "a %dx%d render", s.width(), s.height()), total(), parts(),
                "render a smaller image (--width, --height)");
    }
}
