package viscomp.raytrace.render;

import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Vec3;

/**
 * The slide's point t, where a ray met the nearest object n, as the shading needs it: n's material and texel, the
 * point and how far it may be off its surface ({@link SecondaryRays#pointError}), the ray's direction d, and both
 * normals turned to face the ray. One per recursion level in each thread's {@link TraceContext}, reused.
 */
final class ShadingPoint {
    Material material;
    /** The material's texture colour here (white without a texture). */
    Color texel;
    Vec3 point;
    double pointError;
    /** The direction d of the ray that arrived. */
    Vec3 direction;
    /** The shading normal, facing the ray. */
    Vec3 normal;
    /** The surface's own normal, facing the ray: secondary rays leave along it. */
    Vec3 geometricNormal;
    /** Whether the ray arrived on the side the surface's normal points to (for a closed shape: from outside). */
    boolean fromOutside;
    /** At a transparent surface: the index of the medium the ray is in, and of the one beyond the surface ({@link Media}). */
    double n1, n2;

    /**
     * Takes the normals of {@code surface} turned to face the incoming ray d: surfaces are lit from whichever side they
     * are seen (pbrt's FaceForward). A bent shading normal that still faces away would light the back: the geometric one
     * replaces it.
     */
    void faceForward(Vec3 d, SurfacePoint surface) {
        direction = d;
        fromOutside = d.dot(surface.normal) < 0;
        geometricNormal = fromOutside ? surface.normal : surface.normal.negated();
        normal = fromOutside ? surface.shadingNormal : surface.shadingNormal.negated();
        if (normal.dot(d) > 0) normal = geometricNormal;
    }
}
