package viscomp.raytrace.io;

import java.util.List;

import viscomp.BadInputException;

/**
 * OFF (Object File Format): a line {@code OFF}, then {@code V F E}, then V lines {@code x y z}, then F lines
 * {@code n i0 ... i(n-1)} (0-based; anything after the indices, such as a colour, is ignored). Comments start
 * with {@code #}. Polygons are triangulated as fans.
 */
final class OffReader {
    private OffReader() {}

    static MeshData read(String file, byte[] bytes) {
        String[] lines = MeshReaders.lines(bytes);
        int li = 0;
        // The header keyword, optionally followed by the counts on the same line.
        String[] t = null;
        while (li < lines.length && (t = MeshReaders.tokens(lines[li])).length == 0) li++;
        if (t == null || t.length == 0 || !t[0].endsWith("OFF")) {
            throw new BadInputException(file, li + 1, "expected the OFF header line 'OFF'");
        }
        if (!t[0].equals("OFF")) throw new BadInputException(file, li + 1, "only plain OFF is read, not " + t[0]);
        String[] counts;
        int countsLine;
        if (t.length >= 3) {
            counts = java.util.Arrays.copyOfRange(t, 1, t.length);
            countsLine = li + 1;
            li++;
        } else {
            li++;
            while (li < lines.length && MeshReaders.tokens(lines[li]).length == 0) li++;
            if (li >= lines.length) throw new BadInputException(file, li, "expected the counts 'V F E' after OFF");
            counts = MeshReaders.tokens(lines[li]);
            countsLine = li + 1;
            li++;
        }
        if (counts.length < 2) throw new BadInputException(file, countsLine, "expected the counts 'V F E'");
        int vertices = MeshReaders.integer(counts[0], file, countsLine, "vertex count");
        int faces = MeshReaders.integer(counts[1], file, countsLine, "face count");
        if (vertices < 0 || faces < 0) throw new BadInputException(file, countsLine, "counts must not be negative");
        // Each vertex and face takes a line: counts beyond the file's lines are wrong, and must not size an array.
        if ((long) vertices + faces > lines.length) {
            throw new BadInputException(file, countsLine,
                    vertices + " vertices and " + faces + " faces cannot be in a file of " + lines.length + " lines");
        }
        double[] positions = new double[3 * vertices];
        int v = 0;
        LineScanner scan = new LineScanner();
        while (v < vertices) {
            if (li >= lines.length) throw new BadInputException(file, li, "the file ends after " + v + " of " + vertices + " vertices");
            // The common line (three plain numbers) in place; anything else, errors included, the general way.
            scan.reset(lines[li]);
            double x = scan.number(), y = scan.number(), z = scan.number();
            if (!Double.isNaN(x + y + z)) {
                positions[3 * v] = x;
                positions[3 * v + 1] = y;
                positions[3 * v + 2] = z;
                li++;
                v++;
                continue;
            }
            String[] p = MeshReaders.tokens(lines[li]);
            li++;
            if (p.length == 0) continue;
            if (p.length < 3) throw new BadInputException(file, li, "a vertex needs x y z");
            for (int k = 0; k < 3; k++) positions[3 * v + k] = MeshReaders.number(p[k], file, li, "vertex " + v + " " + "xyz".charAt(k));
            v++;
        }
        ObjReader.IntList tris = new ObjReader.IntList();
        int f = 0;
        while (f < faces) {
            if (li >= lines.length) throw new BadInputException(file, li, "the file ends after " + f + " of " + faces + " faces");
            int n = scan.reset(lines[li]).integer();
            if (n >= 3 && n <= lines[li].length() / 2) { // each index takes at least two characters
                int[] face = new int[n];
                boolean plain = true;
                for (int k = 0; k < n && plain; k++) {
                    face[k] = scan.integer();
                    plain = face[k] >= 0 && face[k] < vertices;
                }
                if (plain) {
                    fan(face, tris);
                    li++;
                    f++;
                    continue;
                }
            }
            String[] p = MeshReaders.tokens(lines[li]);
            li++;
            if (p.length == 0) continue;
            n = MeshReaders.integer(p[0], file, li, "corner count");
            if (n < 3) throw new BadInputException(file, li, "a face needs at least 3 corners, found " + n);
            if (p.length - 1 < n) throw new BadInputException(file, li, "the face lists " + (p.length - 1) + " indices, expected " + n);
            int[] face = new int[n];
            for (int k = 0; k < n; k++) {
                face[k] = MeshReaders.integer(p[k + 1], file, li, "vertex index");
                if (face[k] < 0 || face[k] >= vertices) {
                    throw new BadInputException(file, li, "vertex index " + face[k] + " is out of range 0.." + (vertices - 1));
                }
            }
            fan(face, tris);
            f++;
        }
        return new MeshData(file, positions, null, null,
                List.of(new MeshData.Part(null, tris.toArray())));
    }

    /** A polygon's triangles: a fan from its first corner. */
    private static void fan(int[] face, ObjReader.IntList tris) {
        for (int k = 1; k + 1 < face.length; k++) {
            tris.add(face[0]);
            tris.add(face[k]);
            tris.add(face[k + 1]);
        }
    }
}
