package viscomp.raytrace.io;

import java.util.List;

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

    public int triangleCount() { return parts.stream().mapToInt(Part::triangleCount).sum(); }
}
