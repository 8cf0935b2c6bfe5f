package viscomp.raytrace.geometry;

import viscomp.raytrace.math.Vec3;

/** What shading needs to know about the closest hit: where, which way the surface faces, and its texture coordinates. */
public final class SurfacePoint {
    /** The hit point. */
    public Vec3 point = Vec3.ZERO;
    /** Unit geometric normal on the shape's outside (a sphere's outward normal, a triangle's winding side). */
    public Vec3 normal = Vec3.Z;
    /** Unit normal for shading: interpolated vertex normals or a bump map bend it; on the same side as {@link #normal}. */
    public Vec3 shadingNormal = Vec3.Z;
    /** Texture coordinates (s, t) at the hit. */
    public double u, v;
    /** dP/du and dP/dv: how the point moves with the texture coordinates (bump mapping needs them); may be zero. */
    public Vec3 dpdu = Vec3.ZERO, dpdv = Vec3.ZERO;
    /** The width, in scene units, of one pixel's footprint at this point (a ray cone's width); 0 when unknown. */
    public double footprint;
    /**
     * How far {@link #point} may lie from the true surface in any coordinate (scene units), as the shape knows
     * from how it computed the point; 0 when it knows nothing better than the ray's own rounding. The robust
     * origin offset of secondary rays ({@code render.SecondaryRays}) clears this.
     */
    public double error;

    public void set(Vec3 point, Vec3 normal, double u, double v, Vec3 dpdu, Vec3 dpdv) {
        this.point = point;
        this.normal = normal;
        this.shadingNormal = normal;
        this.u = u;
        this.v = v;
        this.dpdu = dpdu;
        this.dpdv = dpdv;
        this.footprint = 0;
        this.error = 0;
    }
}
