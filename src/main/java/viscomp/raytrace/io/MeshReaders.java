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

    /** Splits a line into tokens at spaces and tabs, ignoring a {@code #} comment. */
    static String[] tokens(String line) {
        int hash = line.indexOf('#');
        String s = (hash >= 0 ? line.substring(0, hash) : line).trim();
        return s.isEmpty() ? new String[0] : s.split("\\s+");
    }
}
