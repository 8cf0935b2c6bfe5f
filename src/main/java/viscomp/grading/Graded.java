package viscomp.grading;

import java.lang.annotation.Documented;
import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;

/**
 * Marks a test method as graded: it earns {@link #points()} for {@link #lab()} when it passes, and zero
 * when it fails, errors, times out or is aborted. The grading listener collects these into
 * {@code target/grading/results.json} (Gradescope's format) and a table of points per lab.
 *
 * <p>{@code lab} is a texture lab's command-line name ({@code wrap-modes}) or a part of the ray tracer
 * ({@code raytrace-camera}, {@code raytrace-sphere}, {@code raytrace-bvh}, ...).
 */
@Documented
@Retention(RetentionPolicy.RUNTIME)
@Target(ElementType.METHOD)
public @interface Graded {
    /** The lab or ray tracer part the points belong to. */
    String lab();

    /** Points for passing. */
    double points() default 1;

    /** The lab step a failing student should look at, e.g. "Step 2: glTexParameteri". Never the solution. */
    String hint() default "";
}
