package viscomp.grading;

import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import viscomp.AtomicFiles;
import viscomp.BadInputException;

/**
 * {@code results.json} in Gradescope's autograder format (gradescope-autograders.readthedocs.io, "Autograder
 * Specifications"): a top-level {@code score}, {@code execution_time} in seconds, an {@code output} for the
 * whole submission and {@code tests[]}, each with {@code name}, {@code score}, {@code max_score},
 * {@code status} ("passed" or "failed"), {@code output}, {@code visibility}, {@code tags} and {@code extra_data}.
 * Only documented fields are written; what Gradescope has no field for (the lab, the JUnit outcome, the
 * hint) goes into {@code extra_data}, which Gradescope stores without looking at it.
 */
@JsonInclude(JsonInclude.Include.NON_NULL)
public record GradescopeResults(
        @JsonProperty("score") double score,
        @JsonProperty("execution_time") long executionTime,
        @JsonProperty("output") String output,
        @JsonProperty("tests") List<Test> tests,
        @JsonProperty("extra_data") Map<String, Object> extraData) {

    /** Gradescope's two test statuses. */
    public static final String PASSED = "passed";
    public static final String FAILED = "failed";

    /** Gradescope's visibility values. */
    public static final List<String> VISIBILITIES = List.of("hidden", "after_due_date", "after_published", "visible");

    /** One graded test. */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record Test(
            @JsonProperty("name") String name,
            @JsonProperty("score") double score,
            @JsonProperty("max_score") double maxScore,
            @JsonProperty("status") String status,
            @JsonProperty("output") String output,
            @JsonProperty("visibility") String visibility,
            @JsonProperty("tags") List<String> tags,
            @JsonProperty("extra_data") Extra extraData) {}

    /**
     * What JUnit knows beside Gradescope's fields: the lab, the outcome (passed, failed, errored,
     * timed-out, aborted, skipped, not-done: a stub of the test's own step was hit, needs-step: a stub of
     * another step was hit first, not-run: the run stopped first), the test method, the hint, the failure's
     * message without the hint, where it went wrong (file:line), the step it needs first ("raytrace-camera
     * step 1") and the images it wrote (paths relative to the project: {@code target/image-failures/...}).
     */
    @JsonInclude(JsonInclude.Include.NON_EMPTY)
    public record Extra(
            @JsonProperty("lab") String lab,
            @JsonProperty("outcome") String outcome,
            @JsonProperty("test") String test,
            @JsonProperty("hint") String hint,
            @JsonProperty("message") String message,
            @JsonProperty("where") String where,
            @JsonProperty("needs") String needs,
            @JsonProperty("images") List<String> images) {

        public Extra {
            images = images == null ? List.of() : List.copyOf(images);
        }

        public Extra(String lab, String outcome, String test, String hint) {
            this(lab, outcome, test, hint, null, null, null, List.of());
        }
    }

    /**
     * A lab's line in {@code extra_data.labs}: the points and tests of this run, and the whole lab's ({@code labTests}
     * graded tests worth {@code labPoints}), so a run of some of its tests says it is partial.
     */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record Lab(
            @JsonProperty("score") double score,
            @JsonProperty("max_score") double maxScore,
            @JsonProperty("tests") int tests,
            @JsonProperty("tests_passed") int testsPassed,
            @JsonProperty("lab_tests") int labTests,
            @JsonProperty("lab_points") double labPoints) {

        /** Whether some of the lab's graded tests were not in this run. */
        public boolean partial() {
            return tests < labTests;
        }
    }

    /** A test that is not graded and failed (they have no place in Gradescope's tests[]). */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record Failure(
            @JsonProperty("name") String name,
            @JsonProperty("message") String message,
            @JsonProperty("where") String where) {}

    /**
     * The whole run in {@code extra_data.run}: whether it finished, what was selected ({@code -Dgroups=...},
     * {@code -Dtest=...}), the count of every test by outcome (graded or not), the labs there are, and the
     * tests that are not graded and failed.
     */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record Run(
            @JsonProperty("finished") boolean finished,
            @JsonProperty("selection") String selection,
            @JsonProperty("tests") int tests,
            @JsonProperty("passed") int passed,
            @JsonProperty("failed") int failed,
            @JsonProperty("skipped") int skipped,
            @JsonProperty("known_labs") List<String> knownLabs,
            @JsonProperty("ungraded_failures") List<Failure> ungradedFailures) {}

    /** {@code extra_data.labs}, in the file's order; empty if the file has none. */
    public java.util.LinkedHashMap<String, Lab> labs() {
        java.util.LinkedHashMap<String, Lab> labs = new java.util.LinkedHashMap<>();
        Object raw = extraData == null ? null : extraData.get("labs");
        if (raw instanceof Map<?, ?> m) {
            for (Map.Entry<?, ?> e : m.entrySet()) labs.put(String.valueOf(e.getKey()), JSON.convertValue(e.getValue(), Lab.class));
        }
        return labs;
    }

    /** {@code extra_data.run}, or null if the file has none (a file from before the run summary). */
    public Run run() {
        Object raw = extraData == null ? null : extraData.get("run");
        return raw == null ? null : JSON.convertValue(raw, Run.class);
    }

    private static final ObjectMapper JSON = new ObjectMapper()
            .enable(SerializationFeature.INDENT_OUTPUT)
            .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES);

    /** Writes the file completely or not at all, so a crash mid-run leaves the previous complete version. */
    public void write(Path file) {
        AtomicFiles.write(file, out -> JSON.writeValue(out, this));
    }

    public static GradescopeResults read(Path file) {
        if (!Files.isRegularFile(file)) throw new BadInputException(file, "no results file (did the tests run?)");
        try {
            return JSON.readValue(file.toFile(), GradescopeResults.class);
        } catch (IOException e) {
            throw new BadInputException(file, "not a Gradescope results.json: " + e.getMessage(), e);
        }
    }

    /** The sum of the tests' max_score. */
    public double maxScore() {
        return tests == null ? 0 : tests.stream().mapToDouble(Test::maxScore).sum();
    }
}
