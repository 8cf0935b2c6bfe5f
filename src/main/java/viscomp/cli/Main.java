package viscomp.cli;

import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.util.Optional;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.ScopeType;

import viscomp.BadInputException;
import viscomp.Stubs;

/**
 * {@code java -jar target/viscomp-labs.jar COMMAND ...}: the labs, the ray tracer, the benchmarks and the
 * grading kit behind one command line. With no command it does the main job ({@link MainJob}).
 * Exit codes: 0 success, 1 the work failed, 2 bad usage or bad input.
 */
@Command(name = "viscomp-labs", mixinStandardHelpOptions = true, version = "viscomp-labs 0.1", description = "Texture-mapping labs in JOGL and a recursive ray tracer, for a Visual Computing module.", subcommands = {
        LabsCommand.class,
        DemoCommand.class,
        SnapshotCommand.class,
        RenderCommand.class,
        ViewCommand.class,
        CompareCommand.class,
        BenchCommand.class,
        SkeletonCommand.class,
})
public final class Main implements java.util.concurrent.Callable<Integer> {
    public static final int OK = 0;
    public static final int FAILED = 1;
    public static final int BAD_INPUT = 2;

    /** How a command reports a student's unwritten step (a stub's message follows): exit code {@link #FAILED}. */
    public static final String NOT_DONE_YET = "not done yet: ";

    @Option(names = "--verbose", scope = ScopeType.INHERIT, description = "print stack traces of errors")
    boolean verbose;

    @Option(names = "--out-dir", defaultValue = "out", description = "where the main job writes (default: ${DEFAULT-VALUE})")
    java.nio.file.Path outDir;

    @Override
    public Integer call() {
        return new MainJob(outDir, new PrintWriter(System.out, true)).run();
    }

    public static void main(String[] args) {
        int code = run(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true));
        System.exit(code);
    }

    /** Runs the command line and returns its exit code (tests call this instead of {@link #main}). */
    public static int run(String[] args, PrintWriter out, PrintWriter err) {
        CommandLine cli = new CommandLine(new Main());
        cli.setOut(out);
        cli.setErr(err);
        cli.setExecutionExceptionHandler((ex, commandLine, parseResult) -> {
            boolean verbose = parseResult.hasMatchedOption("--verbose")
                    || parseResult.subcommands().stream().anyMatch(p -> p.hasMatchedOption("--verbose"));
            if (verbose) ex.printStackTrace(err);
            if (ex instanceof BadInputException) {
                err.println("error: " + ex.getMessage());
                return BAD_INPUT;
            }
            Optional<String> stub = Stubs.stubMessage(ex);
            if (stub.isPresent()) {
                // Recorded too, so a test that ran this command in its JVM (Main.run) is not done yet, not failed.
                Stubs.reached(stub.get());
                err.println(NOT_DONE_YET + stub.get());
                return FAILED;
            }
            if (ex instanceof UncheckedIOException) {
                err.println("error: " + ex.getMessage());
                return FAILED;
            }
            err.println("error: " + ex + (verbose ? "" : " (run with --verbose for the stack trace)"));
            return FAILED;
        });
        int code = cli.execute(args);
        out.flush();
        err.flush();
        return code;
    }
}
