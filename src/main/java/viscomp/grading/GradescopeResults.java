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
     * timed-out, aborted, skipped, not-done: a stub was hit, not-run: the run stopped first), the test
     * method and the hint.
     */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record Extra(
            @JsonProperty("lab") String lab,
            @JsonProperty("outcome") String outcome,
            @JsonProperty("test") String test,
            @JsonProperty("hint") String hint) {}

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
