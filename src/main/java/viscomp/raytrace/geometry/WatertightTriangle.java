package viscomp.raytrace.geometry;

import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Rounding;

/**
 * The watertight ray-triangle test of Woop, Benthin and Wald ("Watertight Ray/Triangle Intersection", JCGT
 * 2(1), 2013), beside {@link MollerTrumbore}. Moller-Trumbore decides "inside" from barycentrics that each
 * triangle computes its own way, so along an edge two neighbours can both say "outside" and a ray slips
 * through the mesh. Here the test is done in a frame fixed by the ray alone:
 * <ol>
 * <li>translate the corners so the ray starts at the origin, and name the axes so that z is the ray's
 *     dominant axis (x and y swapped when V_z < 0, so the winding is kept);</li>
 * <li>shear x and y so the ray runs along +z: a corner A goes to (A_x - S_x A_z, A_y - S_y A_z), with
 *     S_x = V_x / V_z, S_y = V_y / V_z. The ray is now the point (0, 0) of the sheared plane;</li>
 * <li>the 2D edge functions U = C_x B_y - C_y B_x, V = A_x C_y - A_y C_x, W = B_x A_y - B_y A_x say on which
 *     side of each edge (0, 0) lies. An edge shared by two triangles gives both the same numbers with
 *     opposite sign (the same products of the same sheared corners), so a ray is never outside both;</li>
 * <li>where an edge function is exactly 0 (the ray through an edge or a corner, as computed), it is
 *     recomputed without rounding the products (the paper's fallback to higher precision), so 0 means on the
 *     edge and the tie goes to both triangles;</li>
 * <li>inside when U, V, W have one sign; det = U + V + W, t = (U A_z + V B_z + W C_z) S_z / det.</li>
 * </ol>
 * And as pbrt does, a t within its own rounding error of 0 is not trusted (a ray leaving a surface does not
 * hit it again). Scalar code over the mesh's flat array: it allocates nothing.
 */
public final class WatertightTriangle {
    private WatertightTriangle() {}

    /**
     * Tests the triangle whose corners are {@code corners[offset .. offset + 8]}; as {@link MollerTrumbore#intersect}:
     * if it is hit at t with tMin < t < hit.t, sets hit.t = t, hit.u = b1, hit.v = b2 (the weights of the second
     * and third corner) and returns true.
     */
    public static boolean intersect(double[] corners, int offset, Ray ray, double tMin, Hit hit) {
        double dx = ray.direction().x(), dy = ray.direction().y(), dz = ray.direction().z();
        // Step 1: kz is the dominant axis of V; kx, ky follow it cyclically, swapped when V_kz < 0 (keeps the winding).
        double ax = Math.abs(dx), ay = Math.abs(dy), az = Math.abs(dz);
        int kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
        int kx = kz == 2 ? 0 : kz + 1;
        int ky = kx == 2 ? 0 : kx + 1;
        double vz = component(dx, dy, dz, kz);
        if (vz < 0) {
            int swap = kx;
            kx = ky;
            ky = swap;
        }
        if (!(vz != 0) || !Double.isFinite(1 / vz)) return false; // a direction of length 0 (or NaN) hits nothing
        // Step 2: the shear that makes the ray the +z axis; corners relative to the ray's origin, axes renamed.
        double sx = component(dx, dy, dz, kx) / vz, sy = component(dx, dy, dz, ky) / vz, sz = 1 / vz;
        double ox = ray.origin().x(), oy = ray.origin().y(), oz = ray.origin().z();
        double oKx = component(ox, oy, oz, kx), oKy = component(ox, oy, oz, ky), oKz = component(ox, oy, oz, kz);
        int a = offset, b = offset + 3, c = offset + 6;
        double az0 = corners[a + kz] - oKz, bz0 = corners[b + kz] - oKz, cz0 = corners[c + kz] - oKz;
        double ax1 = corners[a + kx] - oKx - sx * az0, ay1 = corners[a + ky] - oKy - sy * az0;
        double bx1 = corners[b + kx] - oKx - sx * bz0, by1 = corners[b + ky] - oKy - sy * bz0;
        double cx1 = corners[c + kx] - oKx - sx * cz0, cy1 = corners[c + ky] - oKy - sy * cz0;
        // Step 3: the edge functions (twice the signed areas of the sub-triangles seen from the ray).
        double u = cx1 * by1 - cy1 * bx1;
        double v = ax1 * cy1 - ay1 * cx1;
        double w = bx1 * ay1 - by1 * ax1;
        // Step 4: at an exact 0, recompute without rounding the products: only a true 0 may count as "on the edge".
        if (u == 0 || v == 0 || w == 0) {
            u = differenceOfProducts(cx1, by1, cy1, bx1);
            v = differenceOfProducts(ax1, cy1, ay1, cx1);
            w = differenceOfProducts(bx1, ay1, by1, ax1);
        }
        // Step 5: inside when the three have one sign (zeros count for either).
        if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return false;
        if (Double.isNaN(u + v + w)) return false;
        double det = u + v + w;
        if (det == 0) return false; // the ray runs in the triangle's plane
        double az2 = sz * az0, bz2 = sz * bz0, cz2 = sz * cz0;
        double scaledT = u * az2 + v * bz2 + w * cz2;
        double invDet = 1 / det;
        double t = scaledT * invDet;
        if (!(t > tMin && t < hit.t)) return false;
        // A t within its rounding error of 0 could be the surface the ray starts on (pbrt-v3's bound on t's error); a
        // caller that asks for t < 0 too (tMin < 0) wants it anyway.
        if (tMin >= 0 && t <= errorOfT(ax1, ay1, bx1, by1, cx1, cy1, az2, bz2, cz2, u, v, w, invDet)) return false;
        hit.t = t;
        hit.u = v * invDet;
        hit.v = w * invDet;
        return true;
    }

    /** Coordinate {@code axis} of (x, y, z). */
    private static double component(double x, double y, double z, int axis) {
        return axis == 0 ? x : axis == 1 ? y : z;
    }

    /**
     * a b - c d with one rounding at the end (Kahan's algorithm with fused multiply-adds): within 2 ulps of
     * the exact value, so its sign is the exact sign and it is 0 only when a b = c d exactly.
     */
    static double differenceOfProducts(double a, double b, double c, double d) {
        double cd = c * d;
        double roundingOfCd = Math.fma(-c, d, cd); // cd - c d, exactly
        double abMinusCd = Math.fma(a, b, -cd);
        return abMinusCd + roundingOfCd;
    }

    /** A bound on the rounding error of t, from the magnitudes that went into it (pbrt-v3, section 3.9.6). */
    private static double errorOfT(double ax, double ay, double bx, double by, double cx, double cy,
            double az, double bz, double cz, double u, double v, double w, double invDet) {
        double maxZ = Math.max(Math.abs(az), Math.max(Math.abs(bz), Math.abs(cz)));
        double maxX = Math.max(Math.abs(ax), Math.max(Math.abs(bx), Math.abs(cx)));
        double maxY = Math.max(Math.abs(ay), Math.max(Math.abs(by), Math.abs(cy)));
        double deltaZ = Rounding.gamma(3) * maxZ;
        double deltaX = Rounding.gamma(5) * (maxX + maxZ);
        double deltaY = Rounding.gamma(5) * (maxY + maxZ);
        double deltaE = 2 * (Rounding.gamma(2) * maxX * maxY + deltaY * maxX + deltaX * maxY);
        double maxE = Math.max(Math.abs(u), Math.max(Math.abs(v), Math.abs(w)));
        return 3 * (Rounding.gamma(3) * maxE * maxZ + deltaE * maxZ + deltaZ * maxE) * Math.abs(invDet);
    }
}
