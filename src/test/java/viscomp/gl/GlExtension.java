package viscomp.gl;

import org.junit.jupiter.api.extension.AfterAllCallback;
import org.junit.jupiter.api.extension.BeforeAllCallback;
import org.junit.jupiter.api.extension.ConditionEvaluationResult;
import org.junit.jupiter.api.extension.ExecutionCondition;
import org.junit.jupiter.api.extension.ExtensionContext;
import org.junit.jupiter.api.extension.ParameterContext;
import org.junit.jupiter.api.extension.ParameterResolver;

/**
 * Gives GL tests an offscreen OpenGL core-profile context on a dedicated GL thread, one per test class
 * (a context costs about a second under llvmpipe). Use {@code @ExtendWith(GlExtension.class)} and take a
 * {@link GlThread} parameter; run GL work with {@link GlThread#call(GlThread.Task, java.time.Duration)},
 * whose time limit is the test's.
 *
 * <p>No display: the tests are skipped with a message saying to run under {@code xvfb-run -a}. With
 * {@code -Dviscomp.gl.required=true} (CI) a missing display or context is a failure instead.
 */
public final class GlExtension implements ExecutionCondition, BeforeAllCallback, AfterAllCallback, ParameterResolver {
    private static final ExtensionContext.Namespace NS = ExtensionContext.Namespace.create(GlExtension.class);

    public static boolean required() {
        return Boolean.getBoolean("viscomp.gl.required");
    }

    @Override
    public ConditionEvaluationResult evaluateExecutionCondition(ExtensionContext context) {
        String why = GlThread.whyUnavailable();
        if (why == null || required()) return ConditionEvaluationResult.enabled("a display is there (or GL is required)");
        return ConditionEvaluationResult.disabled("GL test skipped: " + why);
    }

    @Override
    public void beforeAll(ExtensionContext context) {
        thread(context);
    }

    @Override
    public void afterAll(ExtensionContext context) {
        GlThread t = context.getStore(NS).remove("thread", GlThread.class);
        if (t != null) t.close();
    }

    @Override
    public boolean supportsParameter(ParameterContext parameterContext, ExtensionContext extensionContext) {
        return parameterContext.getParameter().getType() == GlThread.class;
    }

    @Override
    public Object resolveParameter(ParameterContext parameterContext, ExtensionContext extensionContext) {
        return thread(extensionContext);
    }

    /** The class's GL thread; a fresh one if a previous test overran its time limit and broke it. */
    private static GlThread thread(ExtensionContext context) {
        ExtensionContext classContext = context;
        while (classContext.getTestMethod().isPresent() && classContext.getParent().isPresent()) {
            classContext = classContext.getParent().get();
        }
        ExtensionContext.Store store = classContext.getStore(NS);
        GlThread t = store.get("thread", GlThread.class);
        if (t == null || t.isBroken()) {
            if (t != null) t.close();
            try {
                t = GlThread.start();
            } catch (GlUnavailableException e) {
                throw new AssertionError("OpenGL is required here (-Dviscomp.gl.required=true) but: " + e.getMessage()
                        + ". Run the tests under xvfb-run -a.", e);
            }
            store.put("thread", t);
        }
        return t;
    }
}
