package viscomp.raytrace.io;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * A mesh as read from a file, before it is placed in a scene: shared vertex arrays and the triangles, in parts
 * by material name (OBJ's {@code usemtl}; other formats have one part with no name).
 *
 * @param positions 3 per vertex
 * @param normals 3 per vertex, or null
 * @param uvs 2 per vertex, or null
 */
public record MeshData(String source, double[] positions, double[] normals, double[] uvs, List<Part> parts) {
    /** Triangles (3 vertex indices each) that share a material. */
    public record Part(String materialName, int[] triangles) {
        public int triangleCount() { return triangles.length / 3; }
    }

    public int vertexCount() { return positions.length / 3; }

    /**
     * Vertices at the same position whose normals differ by less than this many degrees share one normal (see
     * {@link #withComputedNormals}): a seam of repeated vertices in a smooth surface disappears, a box's 90-degree
     * edges stay sharp.
     */
    public static final double CREASE_ANGLE_DEGREES = 60;

    /**
     * Vertex normals for smooth shading when the file has none: at each vertex the sum of the normals of the
     * triangles around it, each weighted by its area (the unnormalised cross product does both). A file may repeat a
     * vertex where two parts of one smooth surface meet (the Utah teapot's Bezier patches: 393 positions stored two to
     * four times); each copy would then see only its own side's triangles and the normal would jump across the seam
     * (6 to 10 degrees down the teapot's front, twice that in a mirror's reflection). So copies at the same position whose
     * sums are less than {@link #CREASE_ANGLE_DEGREES} apart add each other's sums; copies farther apart (a box's
     * corners, which a file repeats per face) stay flat.
     */
    public MeshData withComputedNormals() {
        if (normals != null) return this;
        double[] n = new double[positions.length];
        for (Part part : parts) {
            int[] t = part.triangles();
            for (int k = 0; k < t.length; k += 3) {
                int a = 3 * t[k], b = 3 * t[k + 1], c = 3 * t[k + 2];
                double e1x = positions[b] - positions[a], e1y = positions[b + 1] - positions[a + 1];
                double e1z = positions[b + 2] - positions[a + 2];
                double e2x = positions[c] - positions[a], e2y = positions[c + 1] - positions[a + 1];
                double e2z = positions[c + 2] - positions[a + 2];
                double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
                for (int v : new int[] {a, b, c}) {
                    n[v] += nx;
                    n[v + 1] += ny;
                    n[v + 2] += nz;
                }
            }
        }
        n = acrossSeams(n);
        for (int v = 0; v < n.length; v += 3) {
            double len = Math.sqrt(n[v] * n[v] + n[v + 1] * n[v + 1] + n[v + 2] * n[v + 2]);
            if (len > 0 && Double.isFinite(len)) {
                n[v] /= len;
                n[v + 1] /= len;
                n[v + 2] /= len;
            }
        }
        return new MeshData(source, positions, n, uvs, parts);
    }

    /** The normal sums {@code n} with each vertex's sum plus those of its copies (same position) within the crease angle. */
    private double[] acrossSeams(double[] n) {
        Map<Position, List<Integer>> copies = new HashMap<>();
        for (int v = 0; v < vertexCount(); v++) {
            // + 0.0 makes -0.0 and 0.0 one key.
            Position p = new Position(positions[3 * v] + 0.0, positions[3 * v + 1] + 0.0, positions[3 * v + 2] + 0.0);
            copies.computeIfAbsent(p, k -> new ArrayList<>()).add(v);
        }
        double[] out = n.clone();
        double cosCrease = Math.cos(Math.toRadians(CREASE_ANGLE_DEGREES));
        for (List<Integer> same : copies.values()) {
            if (same.size() < 2) continue;
            for (int i : same) {
                for (int j : same) {
                    if (i == j || cosine(n, i, j) <= cosCrease) continue;
                    for (int c = 0; c < 3; c++) out[3 * i + c] += n[3 * j + c];
                }
            }
        }
        return out;
    }

    /** The cosine of the angle between the sums of vertices i and j (0 when either is zero). */
    private static double cosine(double[] n, int i, int j) {
        double dot = 0, li = 0, lj = 0;
        for (int c = 0; c < 3; c++) {
            dot += n[3 * i + c] * n[3 * j + c];
            li += n[3 * i + c] * n[3 * i + c];
            lj += n[3 * j + c] * n[3 * j + c];
        }
        return li > 0 && lj > 0 ? dot / Math.sqrt(li * lj) : 0;
    }

    private record Position(double x, double y, double z) {}

    public int triangleCount() { return parts.stream().mapToInt(Part::triangleCount).sum(); }
}
