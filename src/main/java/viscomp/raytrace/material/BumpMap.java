package viscomp.raytrace.material;

import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.math.Vec3;

/**
 * Bump mapping (Blinn 1978), as the texture lecture puts it: "changes in texture (partial derivatives) tell
 * how to change the height of the normals". The surface is not moved; the normal is the one the displaced
 * surface P' = P + scale h(s, t) N would have:
 * N' = dP'/ds x dP'/dt, with dP'/ds = dP/ds + scale dh/ds N and dP'/dt = dP/dt + scale dh/dt N
 * (the small h dN terms dropped). dh/ds and dh/dt are central differences of the height field.
 */
public record BumpMap(HeightField heights, double scale) {
    public BumpMap {
        if (!Double.isFinite(scale)) throw new IllegalArgumentException("the bump scale must be finite, not " + scale);
    }

    /** Bends {@code surface.shadingNormal}; leaves it when the surface has no usable tangents (a sphere's pole). */
    public void apply(SurfacePoint surface) {
        Vec3 n = surface.shadingNormal, dpds = surface.dpdu, dpdt = surface.dpdv;
        Vec3 base = dpds.cross(dpdt);
        if (!(base.lengthSquared() > 0) || !base.isFinite()) return;
        double h = heights.differenceStep(), s = surface.u, t = surface.v;
        double dhds = scale * (heights.height(s + h, t) - heights.height(s - h, t)) / (2 * h);
        double dhdt = scale * (heights.height(s, t + h) - heights.height(s, t - h)) / (2 * h);
        // dP'/ds x dP'/dt = dP/ds x dP/dt + dh/ds (N x dP/dt) + dh/dt (dP/ds x N)
        Vec3 bent = base.plus(n.cross(dpdt).times(dhds)).plus(dpds.cross(n).times(dhdt));
        // Texture axes may be left-handed on the surface; keep the normal on the side it was.
        if (base.dot(n) < 0) bent = bent.negated();
        if (bent.lengthSquared() > 0 && bent.isFinite()) surface.shadingNormal = bent.normalized();
    }
}
