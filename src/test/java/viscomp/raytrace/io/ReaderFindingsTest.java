package viscomp.raytrace.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.StringReader;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;

import viscomp.BadInputException;
import viscomp.raytrace.geometry.SphereIntersector;

/** What the readers' fuzz run found ({@code bench reader-fuzz}, docs/robustness.md), each kept as a regression test. */
class ReaderFindingsTest {
    private static final String PLY_HEADER = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";

    @Test
    void aPlyFaceListOfTwoBillionCornersIsBadInputNotAnOutOfMemoryError() {
        BadInputException e = assertThrows(BadInputException.class,
                () -> PlyReader.read("t.ply", (PLY_HEADER + "2147483648 0 1 2\n").getBytes(StandardCharsets.US_ASCII)));
        assertTrue(e.getMessage().startsWith("t.ply:13: ") && e.getMessage().contains("a list of"), e.getMessage());
    }

    @Test
    void aPlyElementCountLargerThanTheFileIsBadInputAtItsHeaderLine() {
        BadInputException e = assertThrows(BadInputException.class,
                () -> PlyReader.read("t.ply",
                        PLY_HEADER.replace("element vertex 3", "element vertex 2147483647").getBytes(StandardCharsets.US_ASCII)));
        assertTrue(e.getMessage().startsWith("t.ply:3: element vertex has 2147483647 records"), e.getMessage());
    }

    @Test
    void aTruncatedBinaryPlyNamesTheFilePositionAndWhereThatIsInTheData() {
        String header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                + "end_header\n";
        ByteBuffer b = ByteBuffer.allocate(header.length() + 8 * 4).order(ByteOrder.LITTLE_ENDIAN); // 8 of the 9 floats
        b.put(header.getBytes(StandardCharsets.US_ASCII));
        for (int i = 0; i < 8; i++) b.putFloat(i);
        BadInputException e = assertThrows(BadInputException.class, () -> PlyReader.read("t.ply", b.array()));
        int at = header.length() + 32;
        assertEquals("t.ply: at byte " + at + " of the file (byte 32 of the binary data, which starts after the " + header.length()
                + "-byte header): the file ends before all elements were read", e.getMessage());
    }

    @Test
    void anEmptyPlyFileIsBadInputAtLineOne() {
        BadInputException e = assertThrows(BadInputException.class, () -> PlyReader.read("t.ply", new byte[0]));
        assertTrue(e.getMessage().startsWith("t.ply:1: the file is empty"), e.getMessage());
    }

    @Test
    void anOffFaceOfTwoBillionCornersAndCountsBeyondTheFileAreBadInput() {
        String off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2147483647 0 1 2\n";
        BadInputException e = assertThrows(BadInputException.class, () -> OffReader.read("t.off", off.getBytes(StandardCharsets.US_ASCII)));
        assertTrue(e.getMessage().startsWith("t.off:6: the face lists 3 indices, expected 2147483647"), e.getMessage());
        e = assertThrows(BadInputException.class,
                () -> OffReader.read("t.off", off.replace("3 1 0", "900000000 1 0").getBytes(StandardCharsets.US_ASCII)));
        assertTrue(e.getMessage().startsWith("t.off:2: 900000000 vertices and 1 faces cannot be in a file of"), e.getMessage());
    }

    @Test
    void yamlNestedDeeperThanTheParserAllowsNamesTheLine() {
        String yaml = "camera: {eye: [0, 0, 3], lookAt: [0, 0, 0]}\nx: " + "[".repeat(2000) + "]".repeat(2000) + "\n";
        BadInputException e = assertThrows(BadInputException.class,
                () -> SceneReader.readYaml("t.yaml", new StringReader(yaml), Path.of(".")));
        assertTrue(e.getMessage().startsWith("t.yaml:2: not valid YAML: Document nesting depth"), e.getMessage());
    }

    @Test
    void aCse167FileWithoutACameraSaysSoAtItsEnd() {
        BadInputException e = assertThrows(BadInputException.class,
                () -> Cse167Reader.read("t.test", new StringReader("size 4 4\nsphere 0 0 0 1\n"), SphereIntersector.GEOMETRIC));
        assertEquals("t.test:2: no 'camera' command by the end of the file", e.getMessage());
    }
}
