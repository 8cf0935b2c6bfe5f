package viscomp.raytrace.io;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;

import viscomp.BadInputException;

/**
 * Wavefront OBJ: {@code v}, {@code vt}, {@code vn} and {@code f} with corners {@code v}, {@code v/vt},
 * {@code v//vn} or {@code v/vt/vn} (1-based, negative counts back from the last). Polygon faces are
 * triangulated as a fan from their first corner (right for convex faces, which is what OBJ exporters write).
 * {@code usemtl} starts a new part. Texture coordinates and normals are kept only if every face corner has them.
 */
final class ObjReader {
    private ObjReader() {}

    private static final Set<String> IGNORED = Set.of("o", "g", "s", "mtllib", "l", "p", "vp");

    static MeshData read(String file, byte[] bytes) {
        String[] lines = MeshReaders.lines(bytes);
        List<double[]> v = new ArrayList<>(), vt = new ArrayList<>(), vn = new ArrayList<>();
        // Each distinct (v, vt, vn) corner becomes one vertex of the mesh.
        CornerIds vertexOf = new CornerIds();
        List<int[]> corners = new ArrayList<>(); // (v, vt, vn) per mesh vertex, 0-based, -1 when absent
        List<String> partNames = new ArrayList<>();
        List<IntList> partTriangles = new ArrayList<>();
        String material = null;
        boolean allHaveUv = true, allHaveNormal = true;
        LineScanner scan = new LineScanner();
        int[] fastFace = new int[16];
        for (int li = 0; li < lines.length; li++) {
            int line = li + 1;
            // The common lines ("v x y z", "f i j k" with plain indices) read in place, without tokens; anything else,
            // errors included, by the general code below, which names the problem.
            if (scan.reset(lines[li]).keyword('v')) {
                double x = scan.number(), y = scan.number(), z = scan.number();
                if (scan.atEnd() && !Double.isNaN(x + y + z)) {
                    v.add(new double[] {x, y, z});
                    continue;
                }
            } else if (scan.keyword('f')) {
                int count = 0;
                boolean plain = true;
                while (plain && !scan.atEnd()) {
                    int i = scan.integer();
                    int zeroBased = i > 0 ? i - 1 : v.size() + i;
                    plain = i != 0 && i != Integer.MIN_VALUE && zeroBased >= 0 && zeroBased < v.size();
                    if (count == fastFace.length) fastFace = java.util.Arrays.copyOf(fastFace, 2 * count);
                    fastFace[count++] = zeroBased;
                }
                if (plain && count >= 3) {
                    allHaveUv = allHaveNormal = false;
                    int[] face = new int[count];
                    for (int c = 0; c < count; c++) {
                        int iv = fastFace[c];
                        int id = vertexOf.idOf((long) iv << 42, corners.size());
                        if (id == corners.size()) corners.add(new int[] {iv, -1, -1});
                        face[c] = id;
                    }
                    addFace(face, material, partNames, partTriangles);
                    continue;
                }
            }
            String[] t = MeshReaders.tokens(lines[li]);
            if (t.length == 0) continue;
            switch (t[0]) {
                case "v" -> {
                    if (t.length < 4) throw new BadInputException(file, line, "a vertex needs x y z");
                    v.add(new double[] {MeshReaders.number(t[1], file, line, "vertex x"), MeshReaders.number(t[2], file, line, "vertex y"),
                            MeshReaders.number(t[3], file, line, "vertex z")});
                }
                case "vt" -> {
                    if (t.length < 2) throw new BadInputException(file, line, "a texture coordinate needs u (and v)");
                    double u = MeshReaders.number(t[1], file, line, "texture u");
                    vt.add(new double[] {u, t.length > 2 ? MeshReaders.number(t[2], file, line, "texture v") : 0});
                }
                case "vn" -> {
                    if (t.length < 4) throw new BadInputException(file, line, "a normal needs x y z");
                    vn.add(new double[] {MeshReaders.number(t[1], file, line, "normal x"), MeshReaders.number(t[2], file, line, "normal y"),
                            MeshReaders.number(t[3], file, line, "normal z")});
                }
                case "usemtl" -> material = t.length > 1 ? t[1] : null;
                case "f" -> {
                    if (t.length < 4) throw new BadInputException(file, line, "a face needs at least 3 corners, found " + (t.length - 1));
                    int[] face = new int[t.length - 1];
                    for (int c = 1; c < t.length; c++) {
                        String[] parts = t[c].indexOf('/') < 0 ? new String[] {t[c]} : t[c].split("/", -1);
                        int iv = index(parts[0], v.size(), file, line, "vertex");
                        boolean hasUv = parts.length > 1 && !parts[1].isEmpty();
                        int it = hasUv ? index(parts[1], vt.size(), file, line, "texture coordinate") : -1;
                        int in = parts.length > 2 && !parts[2].isEmpty() ? index(parts[2], vn.size(), file, line, "normal") : -1;
                        allHaveUv &= it >= 0;
                        allHaveNormal &= in >= 0;
                        long key = ((long) iv << 42) ^ ((long) (it + 1) << 21) ^ (in + 1);
                        int id = vertexOf.idOf(key, corners.size());
                        if (id == corners.size()) corners.add(new int[] {iv, it, in});
                        face[c - 1] = id;
                    }
                    addFace(face, material, partNames, partTriangles);
                }
                default -> {
                    if (!IGNORED.contains(t[0])) {
                        throw new BadInputException(file, line, "unknown OBJ statement '" + t[0]
                                + "'; expected v, vt, vn, f, usemtl, o, g, s or mtllib");
                    }
                }
            }
        }
        int n = corners.size();
        double[] positions = new double[3 * n];
        double[] uvs = allHaveUv && n > 0 ? new double[2 * n] : null;
        double[] normals = allHaveNormal && n > 0 ? new double[3 * n] : null;
        for (int i = 0; i < n; i++) {
            int[] c = corners.get(i);
            System.arraycopy(v.get(c[0]), 0, positions, 3 * i, 3);
            if (uvs != null) System.arraycopy(vt.get(c[1]), 0, uvs, 2 * i, 2);
            if (normals != null) System.arraycopy(vn.get(c[2]), 0, normals, 3 * i, 3);
        }
        List<MeshData.Part> parts = new ArrayList<>();
        for (int p = 0; p < partNames.size(); p++) {
            parts.add(new MeshData.Part(partNames.get(p), partTriangles.get(p).toArray()));
        }
        if (parts.isEmpty()) throw new BadInputException(file, lines.length, "the OBJ file has no faces");
        return new MeshData(file, positions, normals, uvs, parts);
    }

    /** A face's triangles, a fan from its first corner, into its material's part. */
    private static void addFace(int[] face, String material, List<String> partNames, List<IntList> partTriangles) {
        int part = partNames.indexOf(material);
        if (part < 0) {
            partNames.add(material);
            partTriangles.add(new IntList());
            part = partNames.size() - 1;
        }
        IntList tris = partTriangles.get(part);
        for (int k = 1; k + 1 < face.length; k++) {
            tris.add(face[0]);
            tris.add(face[k]);
            tris.add(face[k + 1]);
        }
    }

    /** A growable int array (a List<Integer> boxes every index of a mesh of a million triangles). */
    static final class IntList {
        private int[] values = new int[1024];
        private int size;

        void add(int v) {
            if (size == values.length) values = java.util.Arrays.copyOf(values, 2 * size);
            values[size++] = v;
        }

        int[] toArray() { return java.util.Arrays.copyOf(values, size); }
    }

    /** The mesh vertex of each distinct (v, vt, vn) key: an open-addressing hash table of longs, no boxing. */
    static final class CornerIds {
        private long[] keys = new long[1 << 12];
        private int[] ids = new int[1 << 12];
        private boolean[] used = new boolean[1 << 12];
        private int size;

        /** The id of {@code key}, or {@code next} (then remembered as its id) if it is new. */
        int idOf(long key, int next) {
            if (2 * (size + 1) > keys.length) grow();
            int mask = keys.length - 1;
            for (int i = slot(key, mask);; i = (i + 1) & mask) {
                if (!used[i]) {
                    used[i] = true;
                    keys[i] = key;
                    ids[i] = next;
                    size++;
                    return next;
                }
                if (keys[i] == key) return ids[i];
            }
        }

        private static int slot(long key, int mask) { return (int) ((key * 0x9E3779B97F4A7C15L) >>> 40) & mask; }

        private void grow() {
            long[] oldKeys = keys;
            int[] oldIds = ids;
            boolean[] oldUsed = used;
            keys = new long[2 * oldKeys.length];
            ids = new int[keys.length];
            used = new boolean[keys.length];
            int mask = keys.length - 1;
            for (int j = 0; j < oldKeys.length; j++) {
                if (!oldUsed[j]) continue;
                int i = slot(oldKeys[j], mask);
                while (used[i]) i = (i + 1) & mask;
                used[i] = true;
                keys[i] = oldKeys[j];
                ids[i] = oldIds[j];
            }
        }
    }

    /** An OBJ index (1-based, or negative from the end) to 0-based, checked against the count read so far. */
    private static int index(String token, int count, String file, int line, String what) {
        int i = MeshReaders.integer(token, file, line, what + " index");
        int zeroBased = i > 0 ? i - 1 : count + i;
        if (i == 0 || zeroBased < 0 || zeroBased >= count) {
            throw new BadInputException(file, line, what + " index " + i + " is out of range: " + count + " defined so far");
        }
        return zeroBased;
    }
}
