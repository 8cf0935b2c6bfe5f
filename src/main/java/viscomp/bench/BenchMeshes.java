package viscomp.bench;

import java.nio.file.Path;

import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.io.MeshData;
import viscomp.raytrace.io.MeshReaders;
import viscomp.raytrace.math.Transform;

/** Meshes for the benchmarks (no plotting classes, so {@link ColdBuild}'s fresh JVM loads only what a build needs). */
final class BenchMeshes {
    private BenchMeshes() {}

    /** A mesh file's triangles, all its parts in one mesh, as read (no transform). */
    static TriangleMesh read(Path file) {
        MeshData data = MeshReaders.read(file);
        int[] all = new int[3 * data.triangleCount()];
        int k = 0;
        for (MeshData.Part part : data.parts()) {
            System.arraycopy(part.triangles(), 0, all, k, part.triangles().length);
            k += part.triangles().length;
        }
        return new TriangleMesh(data.positions(), all, null, null, Transform.IDENTITY);
    }
}
