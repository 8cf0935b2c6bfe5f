package viscomp.raytrace.io;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

import viscomp.BadInputException;

/**
 * PLY (Stanford polygon format), ASCII and binary (either byte order). Reads the {@code vertex} element's
 * {@code x y z} (and {@code nx ny nz}, and {@code u v} or {@code s t} when present) and the {@code face}
 * element's index list ({@code vertex_indices} or {@code vertex_index}); other elements and properties are
 * read past. Polygons are triangulated as fans.
 */
final class PlyReader {
    private PlyReader() {}

    private enum Format { ASCII, BINARY_LITTLE_ENDIAN, BINARY_BIG_ENDIAN }

    private record Property(String name, String type, String listCountType, int line) {
        boolean isList() { return listCountType != null; }
    }

    private static final class Element {
        final String name;
        final long count;
        final int line;
        final List<Property> properties = new ArrayList<>();

        Element(String name, long count, int line) {
            this.name = name;
            this.count = count;
            this.line = line;
        }

        int index(String property) {
            for (int i = 0; i < properties.size(); i++) if (properties.get(i).name.equals(property)) return i;
            return -1;
        }
    }

    static MeshData read(String file, byte[] bytes) {
        // The header is ASCII lines up to "end_header".
        int pos = 0, line = 0;
        Format format = null;
        List<Element> elements = new ArrayList<>();
        boolean ended = false;
        while (pos < bytes.length) {
            int end = pos;
            while (end < bytes.length && bytes[end] != '\n') end++;
            String text = new String(bytes, pos, end - pos, StandardCharsets.US_ASCII).replace("\r", "");
            pos = Math.min(bytes.length, end + 1);
            line++;
            String[] t = text.trim().split("\\s+");
            if (line == 1) {
                if (!text.trim().equals("ply")) throw new BadInputException(file, 1, "expected the PLY header line 'ply'");
                continue;
            }
            switch (t[0]) {
                case "format" -> {
                    if (t.length < 2) {
                        throw new BadInputException(file, line, "format needs ascii, binary_little_endian or binary_big_endian");
                    }
                    format = switch (t[1]) {
                        case "ascii" -> Format.ASCII;
                        case "binary_little_endian" -> Format.BINARY_LITTLE_ENDIAN;
                        case "binary_big_endian" -> Format.BINARY_BIG_ENDIAN;
                        default -> throw new BadInputException(file, line, "unknown PLY format '" + t[1]
                                + "'; expected ascii, binary_little_endian or binary_big_endian");
                    };
                }
                case "element" -> {
                    if (t.length < 3) throw new BadInputException(file, line, "element needs a name and a count");
                    long count = MeshReaders.integer(t[2], file, line, "element count");
                    if (count < 0) throw new BadInputException(file, line, "element count must not be negative");
                    // Every record takes at least a byte: a larger count is wrong, and must not size an array.
                    if (count > bytes.length) {
                        throw new BadInputException(file, line,
                                "element " + t[1] + " has " + count + " records, more than the file's " + bytes.length + " bytes");
                    }
                    elements.add(new Element(t[1], count, line));
                }
                case "property" -> {
                    if (elements.isEmpty()) throw new BadInputException(file, line, "property before any element");
                    Property p;
                    if (t.length >= 5 && t[1].equals("list")) p = new Property(t[4], type(t[3], file, line), type(t[2], file, line), line);
                    else if (t.length >= 3) p = new Property(t[2], type(t[1], file, line), null, line);
                    else throw new BadInputException(file, line, "property needs a type and a name");
                    elements.get(elements.size() - 1).properties.add(p);
                }
                case "comment", "obj_info", "" -> {
                }
                case "end_header" -> ended = true;
                default -> throw new BadInputException(file, line, "unknown PLY header line '" + t[0] + "'");
            }
            if (ended) break;
        }
        if (bytes.length == 0) throw new BadInputException(file, 1, "the file is empty; expected a PLY header ('ply', ..., 'end_header')");
        if (!ended) throw new BadInputException(file, Math.max(1, line), "the PLY header has no end_header");
        if (format == null) throw new BadInputException(file, line, "the PLY header has no format line");
        Element vertex = null, face = null;
        for (Element e : elements) {
            if (e.name.equals("vertex")) vertex = e;
            if (e.name.equals("face")) face = e;
        }
        if (vertex == null) throw new BadInputException(file, line, "the PLY file has no vertex element");
        int ix = vertex.index("x"), iy = vertex.index("y"), iz = vertex.index("z");
        if (ix < 0 || iy < 0 || iz < 0) throw new BadInputException(file, vertex.line, "the vertex element needs x, y and z properties");
        int inx = vertex.index("nx"), iny = vertex.index("ny"), inz = vertex.index("nz");
        int iu = vertex.index("u") >= 0 ? vertex.index("u") : vertex.index("s") >= 0 ? vertex.index("s") : vertex.index("texture_u");
        int iv = vertex.index("v") >= 0 ? vertex.index("v") : vertex.index("t") >= 0 ? vertex.index("t") : vertex.index("texture_v");
        boolean hasNormals = inx >= 0 && iny >= 0 && inz >= 0, hasUv = iu >= 0 && iv >= 0;

        DataSource in = format == Format.ASCII
                ? new AsciiSource(file, bytes, pos, line)
                : new BinarySource(file, ByteBuffer.wrap(bytes, pos, bytes.length - pos).order(
                        format == Format.BINARY_LITTLE_ENDIAN ? ByteOrder.LITTLE_ENDIAN : ByteOrder.BIG_ENDIAN));
        int n = Math.toIntExact(vertex.count);
        double[] positions = new double[3 * n];
        double[] normals = hasNormals ? new double[3 * n] : null;
        double[] uvs = hasUv ? new double[2 * n] : null;
        List<Integer> tris = new ArrayList<>();
        for (Element e : elements) {
            int faceList = e == face ? (e.index("vertex_indices") >= 0 ? e.index("vertex_indices") : e.index("vertex_index")) : -1;
            if (e == face && faceList < 0) throw new BadInputException(file, e.line, "the face element needs a vertex_indices list");
            double[] values = new double[e.properties.size()];
            for (long r = 0; r < e.count; r++) {
                in.startRecord();
                int[] faceCorners = null;
                for (int p = 0; p < e.properties.size(); p++) {
                    Property prop = e.properties.get(p);
                    if (prop.isList()) {
                        int count = (int) in.next(prop.listCountType);
                        if (count < 0) throw in.error("a negative list length");
                        if (count > bytes.length)
                            throw in.error("a list of " + count + " values, more than the file's " + bytes.length + " bytes");
                        if (p == faceList) faceCorners = new int[count];
                        for (int k = 0; k < count; k++) {
                            double value = in.next(prop.type);
                            if (p == faceList) faceCorners[k] = (int) value;
                        }
                    } else {
                        values[p] = in.next(prop.type);
                    }
                }
                if (e == vertex) {
                    int i = (int) r;
                    positions[3 * i] = finite(values[ix], in, "vertex " + i + " x");
                    positions[3 * i + 1] = finite(values[iy], in, "vertex " + i + " y");
                    positions[3 * i + 2] = finite(values[iz], in, "vertex " + i + " z");
                    if (hasNormals) {
                        normals[3 * i] = finite(values[inx], in, "normal x");
                        normals[3 * i + 1] = finite(values[iny], in, "normal y");
                        normals[3 * i + 2] = finite(values[inz], in, "normal z");
                    }
                    if (hasUv) {
                        uvs[2 * i] = finite(values[iu], in, "u");
                        uvs[2 * i + 1] = finite(values[iv], in, "v");
                    }
                } else if (e == face) {
                    if (faceCorners.length < 3) {
                        throw in.error("face " + r + " has " + faceCorners.length + " corners; a face needs at least 3");
                    }
                    for (int c : faceCorners) {
                        if (c < 0 || c >= n) throw in.error("face " + r + ": vertex index " + c + " is out of range 0.." + (n - 1));
                    }
                    for (int k = 1; k + 1 < faceCorners.length; k++) {
                        tris.add(faceCorners[0]);
                        tris.add(faceCorners[k]);
                        tris.add(faceCorners[k + 1]);
                    }
                }
            }
        }
        int[] triangles = tris.stream().mapToInt(Integer::intValue).toArray();
        return new MeshData(file, positions, normals, uvs, List.of(new MeshData.Part(null, triangles)));
    }

    private static double finite(double v, DataSource in, String what) {
        if (!Double.isFinite(v)) throw in.error(what + " is not a finite number (" + v + ")");
        return v;
    }

    private static String type(String t, String file, int line) {
        return switch (t) {
            case "char", "int8" -> "int8";
            case "uchar", "uint8" -> "uint8";
            case "short", "int16" -> "int16";
            case "ushort", "uint16" -> "uint16";
            case "int", "int32" -> "int32";
            case "uint", "uint32" -> "uint32";
            case "float", "float32" -> "float32";
            case "double", "float64" -> "float64";
            default -> throw new BadInputException(file, line, "unknown PLY property type '" + t + "'");
        };
    }

    private interface DataSource {
        void startRecord();

        double next(String type);

        BadInputException error(String problem);
    }

    /** ASCII data: one record per line, numbers separated by white space. */
    private static final class AsciiSource implements DataSource {
        private final String file;
        private final String[] lines;
        private int lineIndex = -1;
        private final int firstLine;
        private String[] tokens = new String[0];
        private int next;

        AsciiSource(String file, byte[] bytes, int start, int headerLines) {
            this.file = file;
            this.lines = new String(bytes, start, bytes.length - start, StandardCharsets.US_ASCII).split("\r?\n", -1);
            this.firstLine = headerLines + 1;
        }

        @Override
        public void startRecord() {
            do {
                lineIndex++;
                if (lineIndex >= lines.length) {
                    throw new BadInputException(file, firstLine + lines.length - 1, "the file ends before all elements were read");
                }
                tokens = MeshReaders.tokens(lines[lineIndex]);
            } while (tokens.length == 0);
            next = 0;
        }

        @Override
        public double next(String type) {
            if (next >= tokens.length) throw error("expected more values on this line");
            String tok = tokens[next++];
            try {
                return Double.parseDouble(tok);
            } catch (NumberFormatException e) {
                throw error("expected a number, found '" + tok + "'");
            }
        }

        @Override
        public BadInputException error(String problem) { return new BadInputException(file, firstLine + lineIndex, problem); }
    }

    /** Binary data: values back to back in the file's byte order. Errors name the byte offset (there are no lines). */
    private static final class BinarySource implements DataSource {
        private final String file;
        private final ByteBuffer buffer;
        private final int start;

        BinarySource(String file, ByteBuffer buffer) {
            this.file = file;
            this.buffer = buffer;
            this.start = buffer.position();
        }

        @Override
        public void startRecord() {}

        @Override
        public double next(String type) {
            try {
                return switch (type) {
                    case "int8" -> buffer.get();
                    case "uint8" -> buffer.get() & 0xff;
                    case "int16" -> buffer.getShort();
                    case "uint16" -> buffer.getShort() & 0xffff;
                    case "int32" -> buffer.getInt();
                    case "uint32" -> buffer.getInt() & 0xffffffffL;
                    case "float32" -> buffer.getFloat();
                    default -> buffer.getDouble();
                };
            } catch (java.nio.BufferUnderflowException e) {
                throw error("the file ends before all elements were read");
            }
        }

        @Override
        public BadInputException error(String problem) {
            // The file position first (what a hex viewer shows), then where that is in the data after the header.
            int at = buffer.position();
            return new BadInputException(file, 0,
                    "at byte " + at + " of the file (byte " + (at - start) + " of the binary data, which starts after the "
                            + start + "-byte header): " + problem);
        }
    }
}
