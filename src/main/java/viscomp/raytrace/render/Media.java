package viscomp.raytrace.render;

import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Set;

import viscomp.raytrace.accel.Accelerator;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.scene.SceneObject;

/**
 * Media that nest: which refractive indices meet at a transparent surface. The lecture's single-index case takes n1 = 1
 * and n2 = the material's index entering, the reverse leaving; that is wrong for glass in water, water in a glass, or a
 * sphere inside a sphere. Here each ray carries the media it is inside, a small stack of transparent objects, innermost
 * last (the classic "containers" list): a ray entering object o (arriving on the side its normal points to) goes from
 * the innermost medium (air when there is none) into o's material, and o is pushed; a ray leaving o goes from o's
 * material into the innermost medium that remains once the last entry of that material is taken off. A medium is a
 * material, not an object, so a solid made of several surfaces (a prism of quads, a group) is one medium, and two
 * overlapping objects of one material are one blob. Where volumes of different materials overlap, the one entered last
 * is the medium of the overlap.
 *
 * <p>Coincident surfaces (a liquid whose outside is its glass's inside) need no gap: at a transparent hit, the other
 * transparent objects with a surface at the same point (within how far a secondary ray starts off the surface) are
 * crossed there too, so a ray passes from glass straight into water instead of into a sliver of air. The search runs
 * only in scenes with two or more transparent materials; its tests are not counted as the render's.
 *
 * <p>A ray that leaves an object it never entered (an open surface seen from behind, a camera inside glass) goes from
 * that object's index into the innermost medium, as in the single-index case.
 */
final class Media {
    /** Media a ray can be inside at once; deeper nesting is not recorded (the innermost eight count). */
    static final int MAX_NESTING = 8;

    private final SceneObject[] objects;
    /** The transparent objects, when there are two or more transparent materials (else null: nothing can coincide). */
    private final int[] transparent;
    /** Per object index, a structure over that object's shape alone, to find its surface near a point. */
    private final Accelerator[] alone;

    Media(SceneObject[] objects) {
        this.objects = objects;
        List<Integer> ids = new ArrayList<>();
        Set<Material> materials = Collections.newSetFromMap(new IdentityHashMap<>());
        for (int i = 0; i < objects.length; i++) {
            if (!objects[i].material().isTransparent()) continue;
            ids.add(i);
            materials.add(objects[i].material());
        }
        if (materials.size() < 2) { // surfaces of one medium do not separate media where they meet
            transparent = null;
            alone = null;
            return;
        }
        transparent = ids.stream().mapToInt(Integer::intValue).toArray();
        alone = new Accelerator[objects.length];
        for (int i : transparent) {
            var shape = objects[i].shape();
            // The kd-tree has no student steps, so this works in the skeleton as soon as the shapes do.
            alone[i] = Accelerators.build(shape.primitiveCount() > 1 ? AcceleratorKind.KDTREE : AcceleratorKind.NONE, List.of(shape));
        }
    }

    /** The transparent objects whose surfaces could coincide with another's, or 0 when the search is off. */
    int coincidenceCandidates() {
        return transparent == null ? 0 : transparent.length;
    }

    /** The index of {@code m} for the ray's band (-1: all wavelengths, the nominal index). */
    static double index(Material m, int band, WavelengthBands bands) {
        return band < 0 ? m.ior().nominal() : m.ior().at(bands.wavelength(band));
    }

    /** The index of the innermost of {@code count} media in {@code stack}, or 1 (air) when there is none. */
    double innermost(int[] stack, int count, int band, WavelengthBands bands) {
        return count == 0 ? 1 : index(objects[stack[count - 1]].material(), band, bands);
    }

    /** The material the ray travels through: the innermost medium's, or null in air. */
    Material innermostMaterial(int[] stack, int count) {
        return count == 0 ? null : objects[stack[count - 1]].material();
    }

    /** Pushes object {@code o} as the innermost medium; returns the new count. */
    static int enter(int[] stack, int count, int o) {
        if (count == stack.length) return count; // nested deeper than recorded
        stack[count] = o;
        return count + 1;
    }

    /**
     * Takes the innermost entry of object {@code o}'s material out of the media (wherever it is: overlapping volumes need
     * not be left in order); returns the new count.
     */
    int leave(int[] stack, int count, int o) {
        Material m = objects[o].material();
        for (int i = count - 1; i >= 0; i--) {
            if (objects[stack[i]].material() != m) continue;
            System.arraycopy(stack, i + 1, stack, i, count - i - 1);
            return count - 1;
        }
        return count;
    }

    static int copy(int[] from, int count, int[] to) {
        System.arraycopy(from, 0, to, 0, count);
        return count;
    }

    /**
     * Crosses, in {@code stack}, the surfaces of other transparent objects that {@code ray} meets within {@code tolerance}
     * of distance {@code t} where it hit object {@code hitObject}; returns the new count.
     */
    int crossCoincident(Ray ray, double t, double tolerance, int hitObject, int[] stack, int count, TraceContext ctx) {
        if (transparent == null) return count;
        for (int j : transparent) {
            if (objects[j].material() == objects[hitObject].material()) continue; // one medium's own seams
            Hit h = ctx.coincidentHit.reset(t + tolerance);
            if (!alone[j].closestHit(ray, t - tolerance, h, ctx.uncounted, ctx.traversal)) continue;
            h.shape = 0;
            objects[j].shape().surface(ray, h, ctx.coincidentSurface);
            boolean entering = ray.direction().dot(ctx.coincidentSurface.normal) < 0;
            count = entering ? enter(stack, count, j) : leave(stack, count, j);
        }
        return count;
    }
}
