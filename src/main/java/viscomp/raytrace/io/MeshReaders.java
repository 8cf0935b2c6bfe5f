package viscomp.raytrace.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Locale;

import viscomp.BadInputException;

/** Reads a mesh file by its extension: {@code .obj}, {@code .ply} (ASCII or binary) or {@code .off}. */
public final class MeshReaders {
    private MeshReaders() {}

    public static MeshData read(Path file) {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (NoSuchFileException e) {
            throw new BadInputException(file, "mesh file not found");
        } catch (IOException e) {
            throw new BadInputException(file, "cannot read the mesh: " + e.getMessage(), e);
        }
        if (name.endsWith(".obj")) return ObjReader.read(file.toString(), bytes);
        if (name.endsWith(".off")) return OffReader.read(file.toString(), bytes);
        if (name.endsWith(".ply")) return PlyReader.read(file.toString(), bytes);
        throw new BadInputException(file, "unknown mesh format; expected a file ending in .obj, .ply or .off");
    }

    /** Parses a number of a mesh file, with the file and line in the complaint when it is not a finite number. */
    static double number(String token, String file, int line, String what) {
        // The common case first, without the checks' string work: a finite number parses as one.
        try {
            double fast = Double.parseDouble(token);
            if (Double.isFinite(fast)) return fast;
        } catch (NumberFormatException e) {
            // the complaint below names it
        }
        if (isNonFiniteSpelling(token)) throw new BadInputException(file, line, what + " is not a finite number (" + token + ")");
        double v;
        try {
            v = Double.parseDouble(token);
        } catch (NumberFormatException e) {
            throw new BadInputException(file, line, what + ": expected a number, found '" + token + "'");
        }
        if (!Double.isFinite(v)) throw new BadInputException(file, line, what + " is not a finite number (" + token + ")");
        return v;
    }

    /** NaN and infinity as files spell them (nan, -inf, .inf, Infinity, ...), which Double.parseDouble only partly reads. */
    static boolean isNonFiniteSpelling(String token) {
        String t = token.trim().toLowerCase(java.util.Locale.ROOT);
        if (t.startsWith("+") || t.startsWith("-")) t = t.substring(1);
        if (t.startsWith(".")) t = t.substring(1);
        return t.equals("nan") || t.equals("inf") || t.equals("infinity");
    }

    static int integer(String token, String file, int line, String what) {
        try {
            return Integer.parseInt(token);
        } catch (NumberFormatException e) {
            throw new BadInputException(file, line, what + ": expected a whole number, found '" + token + "'");
        }
    }

    private static final String[] NO_TOKENS = new String[0];

    /** Splits a line into tokens at white space (as the regular expression \\s+), ignoring a {@code #} comment. */
    static String[] tokens(String line) {
        int end = line.indexOf('#');
        if (end < 0) end = line.length();
        int begin = 0; // trimmed as String.trim trims, then split at \\s
        while (begin < end && line.charAt(begin) <= ' ') begin++;
        while (end > begin && line.charAt(end - 1) <= ' ') end--;
        // Scanned by hand, not by String.split's regular expression: mesh files are read line by line in a fresh JVM.
        int count = 0;
        for (int i = begin; i < end;) {
            while (i < end && isSpace(line.charAt(i))) i++;
            count++;
            while (i < end && !isSpace(line.charAt(i))) i++;
        }
        if (count == 0) return NO_TOKENS;
        String[] tokens = new String[count];
        int k = 0;
        for (int i = begin; i < end;) {
            while (i < end && isSpace(line.charAt(i))) i++;
            int start = i;
            while (i < end && !isSpace(line.charAt(i))) i++;
            tokens[k++] = line.substring(start, i);
        }
        return tokens;
    }

    /** The characters of \\s: space, tab, newline, vertical tab, form feed, carriage return. */
    private static boolean isSpace(char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\u000B' || c == '\f' || c == '\r';
    }

    /** A file's text split into lines as {@code split("\\r?\\n", -1)} splits it, without the regular expression. */
    static String[] lines(byte[] bytes) {
        String text = new String(bytes, java.nio.charset.StandardCharsets.UTF_8);
        int count = 1;
        for (int i = 0; i < text.length(); i++) if (text.charAt(i) == '\n') count++;
        String[] lines = new String[count];
        int start = 0, k = 0;
        for (int i = 0; i < text.length(); i++) {
            if (text.charAt(i) == '\n') {
                int end = i > start && text.charAt(i - 1) == '\r' ? i - 1 : i;
                lines[k++] = text.substring(start, end);
                start = i + 1;
            }
        }
        lines[k] = text.substring(start);
        return lines;
    }
}
