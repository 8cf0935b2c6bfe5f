package viscomp.grading;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.lang.reflect.Method;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.PointsTable.GradedTest;
import viscomp.grading.junit.Graded;
import viscomp.grading.junit.GradedCatalog;

/**
 * One lab at a time: {@code mvn test -Dgroups=LAB} runs a lab's tests because every test class of a lab carries
 * the lab's JUnit tag. This keeps the tags true: a graded test's class must carry its lab's tag, and a tag on a
 * test class or method must be a lab (one that has graded tests) or one of the kit's own ({@code graded},
 * {@code hidden}, {@code instructor}), so a misspelt tag cannot leave a class out of its lab's run.
 */
@Tag("instructor")
class LabTagsTest {
    static final Set<String> KIT_TAGS = Set.of(Graded.TAG, Graded.HIDDEN, SkeletonMaker.INSTRUCTOR_TAG);

    final List<GradedTest> graded = GradedCatalog.ofTheseTests();
    final Set<String> labs = new TreeSet<>(graded.stream().map(GradedTest::lab).toList());
    /** Every class that can hold tests: Surefire's test classes, with their @Nested ones, and jqwik's property classes. */
    final List<Class<?>> classes = withNested(GradedCatalog.classesIn(GradedCatalog.testClasses(),
            name -> GradedCatalog.isSurefireTestName(name) || name.endsWith("Properties")));

    @Test
    void everyGradedTestsClassCarriesItsLabsTag() throws ClassNotFoundException {
        List<String> missing = new ArrayList<>();
        for (GradedTest t : graded) {
            Class<?> c = Class.forName(t.className(), false, getClass().getClassLoader());
            if (!GradedCatalog.inheritedTags(c).contains(t.lab())) {
                missing.add(t.simpleName() + " is graded for " + t.lab() + ": put @Tag(\"" + t.lab() + "\") on " + c.getSimpleName());
            }
        }
        if (!missing.isEmpty()) fail("graded tests that -Dgroups=LAB would not run:\n  " + String.join("\n  ", new TreeSet<>(missing)));
    }

    @Test
    void everyTagOnATestClassOrMethodIsALabOrOneOfTheKits() {
        List<String> wrong = new ArrayList<>();
        for (Class<?> c : classes) {
            for (String tag : GradedCatalog.tags(c)) {
                if (!isKnown(tag)) wrong.add(c.getName() + ": @Tag(\"" + tag + "\")");
            }
            for (Method m : c.getDeclaredMethods()) {
                for (String tag : GradedCatalog.tags(m)) {
                    if (!isKnown(tag)) wrong.add(c.getName() + "." + m.getName() + ": @Tag(\"" + tag + "\")");
                }
            }
        }
        if (!wrong.isEmpty()) {
            fail("tags that are no lab (the labs: " + String.join(", ", labs) + "; the kit's: " + String.join(", ", new TreeSet<>(KIT_TAGS))
                    + "):\n  " + String.join("\n  ", wrong));
        }
    }

    @Test
    void theCheckSeesTheTestClassesAndTheirTags() {
        // Not blind: SphereTest is found with its part's tag, and the texture labs and ray tracer parts are labs.
        assertTrue(classes.stream().anyMatch(c -> c.getSimpleName().equals("SphereTest")
                && GradedCatalog.tags(c).contains("raytrace-sphere")), "SphereTest is tagged raytrace-sphere");
        assertTrue(labs.containsAll(List.of("textured-quad", "texture-object", "raytrace-sphere", "sampling")), labs.toString());
        assertFalse(isKnown("raytrace-sphre"), "a misspelt lab is not a lab");
    }

    private boolean isKnown(String tag) {
        return labs.contains(tag) || KIT_TAGS.contains(tag);
    }

    private static List<Class<?>> withNested(List<Class<?>> top) {
        List<Class<?>> all = new ArrayList<>();
        for (Class<?> c : top) addWithNested(c, all);
        return all;
    }

    private static void addWithNested(Class<?> c, List<Class<?>> all) {
        all.add(c);
        for (Class<?> inner : c.getDeclaredClasses()) if (inner.isAnnotationPresent(Nested.class)) addWithNested(inner, all);
    }
}
