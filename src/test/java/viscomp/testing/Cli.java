package viscomp.testing;

import java.io.PrintWriter;
import java.io.StringWriter;

import viscomp.cli.Main;

/** Runs the command line in this JVM, as {@code java -jar viscomp-labs.jar ARGS} would, and keeps what it printed. */
public final class Cli {
    private Cli() {}

    /** The exit code and everything written to standard output and standard error. */
    public record Result(int code, String out, String err) {}

    public static Result run(String... args) {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out), new PrintWriter(err));
        return new Result(code, out.toString(), err.toString());
    }
}
