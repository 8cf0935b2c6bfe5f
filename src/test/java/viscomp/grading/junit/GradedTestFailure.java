package viscomp.grading.junit;

import org.opentest4j.AssertionFailedError;

import viscomp.grading.GradedMark;

/**
 * A graded test's failure, its message ending with the lab, the points and the hint ({@link GradedMark}). It keeps the
 * original (for the listener's outcome) and, for an assertion, its expected and actual values and
 * its stack trace, so the report still points at the line that failed.
 */
public final class GradedTestFailure extends AssertionFailedError {
    private static final long serialVersionUID = 1L;
    private final transient Throwable original;
    private final String stub;
    private final String needs;
    private final String withoutHint;

    private GradedTestFailure(String message, Object expected, Object actual, Throwable cause, Throwable original, String stub,
            String needs, String withoutHint) {
        super(message, expected, actual, cause);
        this.original = original;
        this.stub = stub;
        this.needs = needs;
        this.withoutHint = withoutHint;
    }

    private GradedTestFailure(String message, Throwable cause, Throwable original, String stub, String needs, String withoutHint) {
        super(message, cause);
        this.original = original;
        this.stub = stub;
        this.needs = needs;
        this.withoutHint = withoutHint;
    }

    /**
     * @param stub        the stub the test ran into, or null
     * @param placeholder whether that stub is a placeholder met on the way (a GLSL stub), not the exception
     *                    itself: then the failure's own message is kept beside it
     */
    static GradedTestFailure of(Graded graded, Throwable original, String stub, boolean placeholder) {
        String needs = stub == null ? null : StepOf.needs(graded, stub).orElse(null);
        String start = needs == null ? GradingExtension.NOT_DONE_YET : "needs " + needs + " first: ";
        String base = stub == null ? describe(original) : start + stub + (placeholder ? "\n" + describe(original) : "");
        String message = base + GradedMark.of(graded.lab(), graded.points(), graded.hint());
        GradedTestFailure failure;
        if (original instanceof AssertionFailedError a && a.isExpectedDefined() && a.isActualDefined()) {
            failure = new GradedTestFailure(message, a.getExpected().getValue(), a.getActual().getValue(), a.getCause(), original, stub,
                    needs, base);
        } else if (original instanceof AssertionError) {
            failure = new GradedTestFailure(message, original.getCause(), original, stub, needs, base);
        } else {
            failure = new GradedTestFailure(message, original, original, stub, needs, base); // an error: keep it as the cause
        }
        if (original instanceof AssertionError) failure.setStackTrace(original.getStackTrace());
        for (Throwable s : original.getSuppressed()) failure.addSuppressed(s);
        return failure;
    }

    /** The assertion's message, or the exception's type and message for an error. */
    static String describe(Throwable t) {
        if (t instanceof AssertionError) return String.valueOf(t.getMessage());
        return t.getClass().getName() + (t.getMessage() == null ? "" : ": " + t.getMessage());
    }

    /** What the test threw before the hint was added. */
    public Throwable original() {
        return original;
    }

    /** The stub message if the test ran into a stub, else null. */
    public String stub() {
        return stub;
    }

    /** The other step the test ran into first ("raytrace-camera step 1"), or null: its own step is not the one to blame. */
    public String needs() {
        return needs;
    }

    /** The message without the lab, points and hint: "not done yet: ..." or "needs LAB step K first: ..." for a stub, else the failure's. */
    public String messageWithoutHint() {
        return withoutHint;
    }
}
