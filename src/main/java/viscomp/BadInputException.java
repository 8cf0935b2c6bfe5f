package viscomp;

import java.nio.file.Path;

/**
 * Input the program cannot use: a missing or unreadable file, a malformed scene, an unknown name.
 * The command line prints {@link #getMessage()} on one line and exits with code 2 (DESIGN.md).
 * The message always names the file (and the line, where there is one) and what was expected.
 */
public class BadInputException extends RuntimeException {
    private final String source;
    private final int line;

    /** @param source the file or name at fault; @param line 1-based, or 0 when there is no line */
    public BadInputException(String source, int line, String problem) {
        this(source, line, problem, null);
    }

    public BadInputException(String source, int line, String problem, Throwable cause) {
        super(format(source, line, problem), cause);
        this.source = source;
        this.line = line;
    }

    public BadInputException(Path file, String problem) {
        this(String.valueOf(file), 0, problem, null);
    }

    public BadInputException(Path file, String problem, Throwable cause) {
        this(String.valueOf(file), 0, problem, cause);
    }

    /** For a bad name or value that is not in a file (an unknown lab, a bad --size). */
    public BadInputException(String problem) {
        super(problem);
        this.source = null;
        this.line = 0;
    }

    public String source() { return source; }

    public int line() { return line; }

    private static String format(String source, int line, String problem) {
        if (source == null) return problem;
        return line > 0 ? source + ":" + line + ": " + problem : source + ": " + problem;
    }
}
