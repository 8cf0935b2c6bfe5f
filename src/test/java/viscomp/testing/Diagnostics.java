package viscomp.testing;

import java.io.OutputStream;
import java.io.PrintStream;

/**
 * Where a test's diagnostic tables go (the stress tables, the GL-versus-CPU agreement, the CSE167 differences): to the
 * console with {@code -Dviscomp.verbose=true}, nowhere otherwise, so a student's {@code mvn test} ends with the score and
 * not with tables (docs/instructor/grading-loop.md).
 */
public final class Diagnostics {
    private static final PrintStream NOWHERE = new PrintStream(OutputStream.nullOutputStream());

    private Diagnostics() {}

    /** System.out when the run is verbose, a stream that drops everything otherwise. */
    public static PrintStream out() {
        return Boolean.getBoolean("viscomp.verbose") ? System.out : NOWHERE;
    }
}
