package viscomp.grading.junit;

import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Which lab step a stub belongs to, and whether it is a graded test's own: a test whose hint says "Step 2: ..." (or
 * "Steps 1 and 2: ...") and runs into step 4's stub first is not done yet because of step 4, and says "needs LAB step 4
 * first" instead of blaming step 2.
 */
final class StepOf {
    private StepOf() {}

    /** "(lab) step K" in a stub message (Stubs' convention). */
    private static final Pattern STUB_STEP = Pattern.compile("\\(([a-z0-9-]+)\\)\\s+steps?\\s+(\\d+)");

    /** The steps a hint starts with: "Step 2:", "Steps 1 and 2:", "Steps 1, 2 and 3:". */
    private static final Pattern HINT_STEPS = Pattern.compile("^Steps?\\s+((?:\\d+(?:\\s*,\\s*|\\s+and\\s+)?)+)");

    /** The step a stub message names, as "lab step K", or empty. */
    static Optional<String> ofStub(String stub) {
        Matcher m = STUB_STEP.matcher(stub);
        return m.find() ? Optional.of(m.group(1) + " step " + m.group(2)) : Optional.empty();
    }

    /** The steps a hint names at its start; empty if it names none. */
    static Set<Integer> ofHint(String hint) {
        Set<Integer> steps = new TreeSet<>();
        Matcher m = HINT_STEPS.matcher(hint.strip());
        if (m.find()) for (String n : m.group(1).split("\\D+")) if (!n.isEmpty()) steps.add(Integer.parseInt(n));
        return steps;
    }

    /**
     * The other step a graded test ran into ("raytrace-camera step 1"), or empty when the stub is of the test's own lab
     * and one of the steps its hint names (or the hint names none: then every step of the lab is its own).
     */
    static Optional<String> needs(Graded graded, String stub) {
        Matcher m = STUB_STEP.matcher(stub);
        if (!m.find()) return Optional.empty();
        String lab = m.group(1);
        int step = Integer.parseInt(m.group(2));
        Set<Integer> own = ofHint(graded.hint());
        if (lab.equals(graded.lab()) && (own.isEmpty() || own.contains(step))) return Optional.empty();
        return Optional.of(lab + " step " + step);
    }
}
