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
    void theBunnyAndTheTeapotAndTheCornellBoxAreRead() {
        Path meshes = Path.of(System.getProperty("viscomp.project.dir", ".")).resolve("scenes/meshes");
        assertEquals(75408, MeshReaders.read(meshes.resolve("bunny.off")).triangleCount());
        assertEquals(6320, MeshReaders.read(meshes.resolve("teapot.obj")).triangleCount());
        MeshData box = MeshReaders.read(meshes.resolve("cornell_box.obj"));
        assertEquals(34, box.triangleCount(), "17 quads (the light and the front wall are commented out), each two triangles");
        assertTrue(box.parts().stream().anyMatch(p -> "red".equals(p.materialName())));
    }
}
