package viscomp.grading;

import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Recognises a stub a student has not replaced yet. By the grading convention a Java stub throws
 * {@code UnsupportedOperationException("Lab N (<lab>) step K: <what to do>")}, and a GLSL stub line ends
 * with the comment {@code // Lab N (<lab>) step K: <what to do>}. The GL harness shows a placeholder
 * for them in demos, and the grading extension reports non-graded tests that run into one as skipped.
 */
public final class Stubs {
    private Stubs() {}

    /** The start of every stub message: "Lab 3 (wrap-modes) step 2: ...", "Lab 12 (raytrace-sphere) step 1: ...". */
    private static final Pattern MESSAGE = Pattern.compile("Lab\\s+\\S+\\s+\\([a-z0-9-]+\\)\\s+step\\b");

    /** The same message quoted in another one (a command's stderr inside an assertion message). */
    private static final Pattern QUOTED = Pattern.compile("UnsupportedOperationException: (Lab\\s+\\S+\\s+\\([a-z0-9-]+\\)\\s+step\\b[^\\n\\r]*)");

    /** A GLSL code line that ends with a stub comment. */
    private static final Pattern GLSL_STUB = Pattern.compile("\\S.*?//\\s*(Lab\\s+\\S+\\s+\\([a-z0-9-]+\\)\\s+step\\b.*)");

    /** Whether {@code message} is a stub's message. */
    public static boolean isStubMessage(String message) {
        return message != null && MESSAGE.matcher(message).lookingAt();
    }

    /**
     * The stub message carried by {@code thrown}: an {@code UnsupportedOperationException} with a stub
     * message in it or its causes, or a stub message quoted in one of their messages.
     */
    public static Optional<String> stubMessage(Throwable thrown) {
        int depth = 0;
        for (Throwable t = thrown; t != null && depth < 20; t = t.getCause(), depth++) {
            String message = t.getMessage();
            if (t instanceof UnsupportedOperationException && isStubMessage(message)) return Optional.of(message);
            if (message != null) {
                Matcher m = QUOTED.matcher(message);
                if (m.find()) return Optional.of(m.group(1).strip());
            }
        }
        return Optional.empty();
    }

    /** Any {@code UnsupportedOperationException} in the chain: a demo shows a placeholder for every one. */
    public static Optional<UnsupportedOperationException> unsupported(Throwable thrown) {
        int depth = 0;
        for (Throwable t = thrown; t != null && depth < 20; t = t.getCause(), depth++) {
            if (t instanceof UnsupportedOperationException u) return Optional.of(u);
        }
        return Optional.empty();
    }

    /**
     * The first GLSL stub in a shader's source, as "Lab N (lab) step K: ... (file, line L)": a code line
     * ending with a {@code // Lab N (<lab>) step K:} comment. Lines that are comments themselves (the
     * solution's {@code // STUB:} lines) are not stubs.
     */
    public static Optional<String> glslStub(String file, String source) {
        String[] lines = source.split("\\R", -1);
        for (int i = 0; i < lines.length; i++) {
            String line = lines[i].strip();
            if (line.startsWith("//")) continue;
            Matcher m = GLSL_STUB.matcher(line);
            if (m.matches()) return Optional.of(m.group(1).strip() + " (the placeholder in " + file + ", line " + (i + 1) + ")");
        }
        return Optional.empty();
    }
}
