package viscomp.raytrace.geometry;

import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.math.Bounds;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Rounding;
import viscomp.raytrace.math.Transform;
import viscomp.raytrace.math.Vec3;

/**
 * Triangles in flat arrays, ready for an acceleration structure: {@code corners} holds 9 doubles per triangle
 * (its three corners in world space, transforms already applied), so testing triangle k touches one
 * contiguous run of memory and there is no object per triangle. Vertex normals (smooth shading) and
 * texture coordinates are optional; without texture coordinates a triangle's (s, t) are its barycentrics.
 * Degenerate triangles (zero area, or a corner that is not finite) are dropped when the mesh is made and
 * counted in {@link #droppedTriangles()}. Each mesh tests its triangles with one {@link TriangleIntersector}
 * (Moller-Trumbore unless {@link #withIntersector} chose the watertight test).
 */
public final class TriangleMesh implements Shape {
    private final double[] corners; // 9 per triangle: P0' P1' P2'
    private final int[] vertexOfCorner; // 3 per triangle: the vertex index of each corner (normals, uvs)
    private final double[] normals; // 3 per vertex, unit, world space; null for flat shading
    private final double[] uvs; // 2 per vertex; null when the mesh has none
    private final int triangleCount;
    private final int dropped;
    private final Bounds bounds;
    private final TriangleIntersector intersector;

    /**
     * @param positions 3 per vertex (object space)
     * @param triangles 3 vertex indices per triangle (checked by the mesh readers)
     * @param normals 3 per vertex, or null
     * @param uvs 2 per vertex, or null
     * @param objectToWorld applied to the positions (and by its inverse transpose to the normals)
     */
    public TriangleMesh(double[] positions, int[] triangles, double[] normals, double[] uvs, Transform objectToWorld) {
        int vertexCount = positions.length / 3;
        double[] world = new double[positions.length];
        for (int v = 0; v < vertexCount; v++) {
            Vec3 p = objectToWorld.point(new Vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]));
            world[3 * v] = p.x();
            world[3 * v + 1] = p.y();
            world[3 * v + 2] = p.z();
        }
        double[] worldNormals = null;
        if (normals != null) {
            worldNormals = new double[normals.length];
            for (int v = 0; v < vertexCount; v++) {
                Vec3 n = objectToWorld.normal(new Vec3(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2])).normalized();
                worldNormals[3 * v] = n.x();
                worldNormals[3 * v + 1] = n.y();
                worldNormals[3 * v + 2] = n.z();
            }
        }
        int n = triangles.length / 3;
        double[] c = new double[9 * n];
        int[] corner = new int[3 * n];
        int kept = 0;
        double minX = Double.POSITIVE_INFINITY, minY = minX, minZ = minX, maxX = Double.NEGATIVE_INFINITY, maxY = maxX, maxZ = maxX;
        for (int k = 0; k < n; k++) {
            int i0 = triangles[3 * k], i1 = triangles[3 * k + 1], i2 = triangles[3 * k + 2];
            if (isDegenerate(world, i0, i1, i2)) continue;
            int[] idx = {i0, i1, i2};
            for (int j = 0; j < 3; j++) {
                double x = world[3 * idx[j]], y = world[3 * idx[j] + 1], z = world[3 * idx[j] + 2];
                c[9 * kept + 3 * j] = x;
                c[9 * kept + 3 * j + 1] = y;
                c[9 * kept + 3 * j + 2] = z;
                corner[3 * kept + j] = idx[j];
                minX = Math.min(minX, x);
                minY = Math.min(minY, y);
                minZ = Math.min(minZ, z);
                maxX = Math.max(maxX, x);
                maxY = Math.max(maxY, y);
                maxZ = Math.max(maxZ, z);
            }
            kept++;
        }
        this.corners = java.util.Arrays.copyOf(c, 9 * kept);
        this.vertexOfCorner = java.util.Arrays.copyOf(corner, 3 * kept);
        this.normals = worldNormals;
        this.uvs = uvs;
        this.triangleCount = kept;
        this.dropped = n - kept;
        this.bounds = kept == 0 ? Bounds.EMPTY : new Bounds(new Vec3(minX, minY, minZ), new Vec3(maxX, maxY, maxZ));
        this.intersector = TriangleIntersector.MOLLER_TRUMBORE;
    }

    /** The same triangles (sharing the arrays) tested with {@code test}. */
    private TriangleMesh(TriangleMesh mesh, TriangleIntersector test) {
        this.corners = mesh.corners;
        this.vertexOfCorner = mesh.vertexOfCorner;
        this.normals = mesh.normals;
        this.uvs = mesh.uvs;
        this.triangleCount = mesh.triangleCount;
        this.dropped = mesh.dropped;
        this.bounds = mesh.bounds;
        this.intersector = test;
    }

    /** This mesh with its triangles tested by {@code test}. */
    public TriangleMesh withIntersector(TriangleIntersector test) {
        return test == intersector ? this : new TriangleMesh(this, test);
    }

    public TriangleIntersector intersector() { return intersector; }

    @Override
    public Shape withIntersectors(SphereIntersector sphereTest, TriangleIntersector triangleTest) {
        return triangleTest == null ? this : withIntersector(triangleTest);
    }

    private static boolean isDegenerate(double[] p, int i0, int i1, int i2) {
        double e1x = p[3 * i1] - p[3 * i0], e1y = p[3 * i1 + 1] - p[3 * i0 + 1], e1z = p[3 * i1 + 2] - p[3 * i0 + 2];
        double e2x = p[3 * i2] - p[3 * i0], e2y = p[3 * i2 + 1] - p[3 * i0 + 1], e2z = p[3 * i2 + 2] - p[3 * i0 + 2];
        double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
        double area2 = nx * nx + ny * ny + nz * nz;
        return !(area2 > 0) || !Double.isFinite(area2);
    }

    /** The flat corner array (9 doubles per triangle), for acceleration structures. Do not modify. */
    public double[] corners() {
        return corners;
    }

    public int triangleCount() { return triangleCount; }

    /** Triangles dropped when the mesh was made because they had no area. */
    public int droppedTriangles() { return dropped; }

    @Override
    public int primitiveCount() { return triangleCount; }

    @Override
    public Bounds bounds() { return bounds; }

    @Override
    public Bounds primitiveBounds(int k) {
        int o = 9 * k;
        Vec3 a = new Vec3(corners[o], corners[o + 1], corners[o + 2]);
        return Bounds.of(a, new Vec3(corners[o + 3], corners[o + 4], corners[o + 5]))
                .include(new Vec3(corners[o + 6], corners[o + 7], corners[o + 8]));
    }

    @Override
    public boolean intersect(int k, Ray ray, double tMin, Hit hit) {
        if (!intersector.intersect(corners, 9 * k, ray, tMin, hit)) return false;
        hit.primitive = k;
        return true;
    }

    @Override
    public boolean intersectAll(Ray ray, double tMin, Hit hit, RayCounters counters) {
        boolean found = false;
        // One loop per test, so the hot loop calls the test directly.
        if (intersector == TriangleIntersector.WATERTIGHT) {
            for (int k = 0; k < triangleCount; k++) {
                if (WatertightTriangle.intersect(corners, 9 * k, ray, tMin, hit)) {
                    hit.primitive = k;
                    found = true;
                }
            }
        } else {
            for (int k = 0; k < triangleCount; k++) {
                if (MollerTrumbore.intersect(corners, 9 * k, ray, tMin, hit)) {
                    hit.primitive = k;
                    found = true;
                }
            }
        }
        counters.tests.primitive += triangleCount;
        return found;
    }

    @Override
    public void surface(Ray ray, Hit hit, SurfacePoint out) {
        int k = hit.primitive, o = 9 * k;
        double b1 = hit.u, b2 = hit.v, b0 = 1 - b1 - b2;
        Vec3 p0 = new Vec3(corners[o], corners[o + 1], corners[o + 2]);
        Vec3 p1 = new Vec3(corners[o + 3], corners[o + 4], corners[o + 5]);
        Vec3 p2 = new Vec3(corners[o + 6], corners[o + 7], corners[o + 8]);
        Vec3 e1 = p1.minus(p0), e2 = p2.minus(p0);
        // The barycentric point is more accurate than P0 + tV far from the origin.
        Vec3 point = p0.times(b0).plus(p1.times(b1)).plus(p2.times(b2));
        Vec3 cross = e1.cross(e2);
        double crossLength = cross.length();
        // cross.normalized(), with its length kept for the error bound below
        Vec3 geometric = crossLength > 0 ? new Vec3(cross.x() / crossLength, cross.y() / crossLength, cross.z() / crossLength) : cross;
        int i0 = vertexOfCorner[3 * k], i1 = vertexOfCorner[3 * k + 1], i2 = vertexOfCorner[3 * k + 2];
        double s = b1, t = b2;
        Vec3 dpds = e1, dpdt = e2;
        if (uvs != null) {
            double s0 = uvs[2 * i0], t0 = uvs[2 * i0 + 1], s1 = uvs[2 * i1], t1 = uvs[2 * i1 + 1], s2 = uvs[2 * i2], t2 = uvs[2 * i2 + 1];
            s = b0 * s0 + b1 * s1 + b2 * s2;
            t = b0 * t0 + b1 * t1 + b2 * t2;
            // dP/ds and dP/dt from the two edges: [e1 e2] = [dP/ds dP/dt] [[ds1 ds2] [dt1 dt2]].
            double ds1 = s1 - s0, dt1 = t1 - t0, ds2 = s2 - s0, dt2 = t2 - t0;
            double det = ds1 * dt2 - ds2 * dt1;
            if (det != 0 && Double.isFinite(1 / det)) {
                double inv = 1 / det;
                dpds = e1.times(dt2 * inv).minus(e2.times(dt1 * inv));
                dpdt = e2.times(ds1 * inv).minus(e1.times(ds2 * inv));
            }
        }
        out.set(point, geometric, s, t, dpds, dpdt);
        // The barycentric point lies off the plane only by the rounding of b0 = 1 - b1 - b2, the products and the
        // sums: a few ulps of the largest corner coordinate (pbrt bounds it by gamma_7 sum |b_i P_i|; 16 for the b's too).
        double largest = 0;
        for (int i = 0; i < 9; i++) largest = Math.max(largest, Math.abs(corners[o + i]));
        out.error = Rounding.gamma(16) * largest;
        if (intersector == TriangleIntersector.MOLLER_TRUMBORE) {
            // Moller-Trumbore's t = T.(E1 x E2) / det errs by about gamma_3 |T| |E1| |E2| / |E1 x E2| (|T| <= the longer
            // edge): a ray leaving a sliver must start that far off for the test not to find the triangle again.
            double l1 = e1.length(), l2 = e2.length();
            out.error = Math.max(out.error, Rounding.gamma(8) * Math.max(l1, l2) * l1 * l2 / crossLength);
        }
        if (normals != null) {
            Vec3 n = new Vec3(
                    b0 * normals[3 * i0] + b1 * normals[3 * i1] + b2 * normals[3 * i2],
                    b0 * normals[3 * i0 + 1] + b1 * normals[3 * i1 + 1] + b2 * normals[3 * i2 + 1],
                    b0 * normals[3 * i0 + 2] + b1 * normals[3 * i1 + 2] + b2 * normals[3 * i2 + 2]);
            if (n.lengthSquared() > 0 && n.isFinite()) {
                n = n.normalized();
                // Vertex normals of a consistently wound mesh agree with the winding; if a file disagrees, follow the winding.
                out.shadingNormal = n.dot(geometric) >= 0 ? n : n.negated();
            }
        }
    }
}
