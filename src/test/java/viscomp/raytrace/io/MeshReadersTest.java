package viscomp.raytrace.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.BadInputException;

class MeshReadersTest {
    @TempDir
    Path dir;

    private MeshData read(String name, String text) throws IOException {
        Path f = dir.resolve(name);
        Files.writeString(f, text);
        return MeshReaders.read(f);
    }

    private void assertBad(String name, String text, int line, String words) throws IOException {
        Path f = dir.resolve(name);
        Files.writeString(f, text);
        BadInputException e = assertThrows(BadInputException.class, () -> MeshReaders.read(f));
        assertTrue(e.getMessage().contains(name), "names the file: " + e.getMessage());
        assertEquals(line, e.line(), "the line in: " + e.getMessage());
        assertTrue(e.getMessage().contains(words), "says '" + words + "': " + e.getMessage());
    }

    @Test
    void objWithTextureCoordinatesNormalsNegativeIndicesAndAQuad() throws IOException {
        MeshData m = read("m.obj", """
                # a unit quad
                v 0 0 0
                v 1 0 0
                v 1 1 0
                v 0 1 0
                vt 0 0
                vt 1 0
                vt 1 1
                vt 0 1
                vn 0 0 1
                f 1/1/1 2/2/1 3/3/1 -1/-1/-1
                """);
        assertEquals(1, m.parts().size());
        assertArrayEquals(new int[] {0, 1, 2, 0, 2, 3}, m.parts().get(0).triangles(), "the quad as a fan from its first corner");
        assertEquals(4, m.vertexCount());
        assertNotNull(m.uvs());
        assertNotNull(m.normals());
        assertEquals(1, m.uvs()[5], 1e-12, "vt of corner 3 (1, 1)");
    }

    @Test
    void objFacesWithoutTextureCoordinatesKeepNone() throws IOException {
        MeshData m = read("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2 3\nvn 0 0 1\n".replace("1//1", "1"));
        assertNull(m.uvs());
        assertNull(m.normals());
    }

    @Test
    void objMistakesNameTheLine() throws IOException {
        assertBad("a.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n", 3, "out of range");
        assertBad("b.obj", "v 0 0 0\nv 1 inf 0\n", 2, "finite");
        assertBad("c.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2\n", 4, "at least 3");
        assertBad("d.obj", "v 0 0 0\nbogus 1 2\n", 2, "unknown OBJ statement");
    }

    @Test
    void offPolygonsAreTriangulatedAndMistakesNameTheLine() throws IOException {
        MeshData m = read("m.off", "OFF\n# comment\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
        assertArrayEquals(new int[] {0, 1, 2, 0, 2, 3}, m.parts().get(0).triangles());
        assertBad("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", 6, "out of range");
        assertBad("nan.off", "OFF\n3 1 0\n0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n", 4, "finite");
        assertBad("head.off", "PLY\n", 1, "OFF header");
    }

    @Test
    void plyAsciiAndBinaryOfBothByteOrdersGiveTheSameMesh() throws IOException {
        MeshData ascii = read("a.ply", """
                ply
                format ascii 1.0
                comment a quad
                element vertex 4
                property float x
                property float y
                property float z
                property float nx
                property float ny
                property float nz
                element face 1
                property list uchar int vertex_indices
                end_header
                0 0 0 0 0 1
                1 0 0 0 0 1
                1 1 0 0 0 1
                0 1 0 0 0 1
                4 0 1 2 3
                """);
        for (ByteOrder order : new ByteOrder[] {ByteOrder.LITTLE_ENDIAN, ByteOrder.BIG_ENDIAN}) {
            String header = "ply\nformat " + (order == ByteOrder.LITTLE_ENDIAN ? "binary_little_endian" : "binary_big_endian")
                    + " 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\nproperty float nx\nproperty float ny\nproperty float nz\n"
                    + "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            out.write(header.getBytes(StandardCharsets.US_ASCII));
            ByteBuffer b = ByteBuffer.allocate(4 * (24 + 12) + 1 + 16).order(order);
            double[][] v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
            for (double[] p : v) { b.putDouble(p[0]); b.putDouble(p[1]); b.putDouble(p[2]); b.putFloat(0); b.putFloat(0); b.putFloat(1); }
            b.put((byte) 4).putInt(0).putInt(1).putInt(2).putInt(3);
            out.write(b.array());
            Path f = dir.resolve("b.ply");
            Files.write(f, out.toByteArray());
            MeshData binary = MeshReaders.read(f);
            assertArrayEquals(ascii.positions(), binary.positions(), 1e-7, order + ": positions");
            assertArrayEquals(ascii.normals(), binary.normals(), 1e-7, order + ": normals");
            assertArrayEquals(ascii.parts().get(0).triangles(), binary.parts().get(0).triangles(), order + ": faces");
        }
        assertBad("r.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n", 13, "out of range");
    }

    @Test
    void smoothNormalsAreAveragedFromTheFacesAroundASharedVertexOnly() throws IOException {
        // Two triangles folded along the shared edge (1)-(2): the shared vertices get the average, the others their face's normal.
        MeshData m = read("fold.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nf 1 2 3\nf 2 4 3\n").withComputedNormals();
        double[] n = m.normals();
        assertEquals(1, n[2], 1e-12, "vertex 0 belongs only to the first face (normal +z)");
        double[] shared = {n[3], n[4], n[5]};
        double len = Math.sqrt(shared[0] * shared[0] + shared[1] * shared[1] + shared[2] * shared[2]);
        assertEquals(1, len, 1e-12, "normalised");
        assertTrue(shared[0] < 0 && shared[2] > 0 && shared[2] < 1, "the shared vertex leans between the two faces");
    }

    @Test
    void aSeamOfRepeatedVerticesInASmoothSurfaceGetsOneNormalAndAHardEdgeStaysHard() throws IOException {
        // The fold above, but each face has its own copies of the edge's vertices (as the teapot's patches do):
        // the copies must get the shared normal, not each its own face's (which would jump 55 degrees at the edge).
        MeshData joined = read("fold.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nf 1 2 3\nf 2 4 3\n").withComputedNormals();
        MeshData seam = read("seam.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nv 1 1 1\nv 0 1 0\nf 1 2 3\nf 4 5 6\n")
                .withComputedNormals();
        for (int c = 0; c < 3; c++) {
            assertEquals(joined.normals()[3 + c], seam.normals()[3 + c], 1e-12, "copy on the first face, component " + c);
            assertEquals(joined.normals()[3 + c], seam.normals()[9 + c], 1e-12, "copy on the second face, component " + c);
        }
        // A cube's corner, repeated per face as files store a box: 90 degrees is a crease, each face stays flat.
        MeshData corner = read("corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 4 5 6\n")
                .withComputedNormals();
        assertArrayEquals(new double[] {0, 0, 1}, new double[] {corner.normals()[0], corner.normals()[1], corner.normals()[2]}, 1e-12);
        assertArrayEquals(new double[] {1, 0, 0}, new double[] {corner.normals()[9], corner.normals()[10], corner.normals()[11]}, 1e-12);
    }

    @Test
    void theTeapotsPatchSeamsHaveOneNormalOnEitherSide() {
        // teapot.obj stores 393 positions two to four times (its Bezier patches' borders); without the seam rule the
        // copies' normals differ by 6 to 10 degrees down the front of the body, a visible seam in the mirror.
        MeshData teapot = MeshReaders.read(Path.of(System.getProperty("viscomp.project.dir", ".")).resolve("scenes/meshes/teapot.obj"))
                .withComputedNormals();
        double[] p = teapot.positions(), n = teapot.normals();
        int pairs = 0;
        double worst = 0;
        for (int i = 0; i < teapot.vertexCount(); i++) {
            // The front of the body: the seam at x = 0, z > 0 that the teapot scene's camera looks at, 0.5 < y < 2.2.
            if (p[3 * i] != 0 || p[3 * i + 2] <= 0 || p[3 * i + 1] < 0.5 || p[3 * i + 1] > 2.2) continue;
            for (int j = i + 1; j < teapot.vertexCount(); j++) {
                if (p[3 * j] != p[3 * i] || p[3 * j + 1] != p[3 * i + 1] || p[3 * j + 2] != p[3 * i + 2]) continue;
                double dot = n[3 * i] * n[3 * j] + n[3 * i + 1] * n[3 * j + 1] + n[3 * i + 2] * n[3 * j + 2];
                worst = Math.max(worst, Math.toDegrees(Math.acos(Math.min(1, dot))));
                pairs++;
            }
        }
        assertTrue(pairs >= 10, "the front seam's repeated vertices were found: " + pairs);
        assertEquals(0, worst, 1e-6, "degrees between the normals of two copies of one seam vertex");
    }

    @Test
    void theBunnyAndTheTeapotAndTheCornellBoxAreRead() {
        Path meshes = Path.of(System.getProperty("viscomp.project.dir", ".")).resolve("scenes/meshes");
        assertEquals(75408, MeshReaders.read(meshes.resolve("bunny.off")).triangleCount());
        assertEquals(6320, MeshReaders.read(meshes.resolve("teapot.obj")).triangleCount());
        MeshData box = MeshReaders.read(meshes.resolve("cornell_box.obj"));
        assertEquals(34, box.triangleCount(), "17 quads (the light and the front wall are commented out), each two triangles");
        assertTrue(box.parts().stream().anyMatch(p -> "red".equals(p.materialName())));
    }
}
