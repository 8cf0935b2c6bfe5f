package viscomp.grading.junit;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.reflect.AnnotatedElement;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.function.Predicate;
import java.util.stream.Stream;

import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Tag;

import viscomp.grading.PointsTable.GradedTest;

/**
 * Every {@link Graded} test of the compiled tests, found as Surefire finds test classes (top-level classes
 * named {@code Test*}, {@code *Test}, {@code *Tests}, {@code *TestCase}, and their {@code @Nested} classes),
 * without running anything. Static helper classes nested in a test (fixtures) are not test classes.
 * The grading listener reads it for each lab's whole points (a run of some tests only is partial), the
 * instructor-only tests for the points tables and the lab tags.
 */
public final class GradedCatalog {
    private GradedCatalog() {}

    /** The folder of the compiled tests (target/test-classes), where this class itself is. */
    public static Path testClasses() {
        try {
            return Path.of(GradedCatalog.class.getProtectionDomain().getCodeSource().getLocation().toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    public static List<GradedTest> ofTheseTests() {
        return scan(testClasses());
    }

    public static List<GradedTest> scan(Path testClasses) {
        List<GradedTest> tests = new ArrayList<>();
        for (Class<?> c : testClassesIn(testClasses)) collect(c, hidden(c), tests);
        tests.sort(Comparator.comparing(GradedTest::className).thenComparing(GradedTest::method));
        return tests;
    }

    /** The top-level test classes Surefire runs (by their names), not abstract, loaded but not initialised. */
    public static List<Class<?>> testClassesIn(Path testClasses) {
        return classesIn(testClasses, GradedCatalog::isSurefireTestName);
    }

    /** The top-level classes whose simple name {@code named} accepts, not abstract, loaded but not initialised. */
    public static List<Class<?>> classesIn(Path testClasses, Predicate<String> named) {
        List<Class<?>> classes = new ArrayList<>();
        if (!Files.isDirectory(testClasses)) return classes;
        try (Stream<Path> files = Files.walk(testClasses)) {
            for (Path f : files.filter(p -> p.toString().endsWith(".class")).sorted().toList()) {
                String name = testClasses.relativize(f).toString().replace('\\', '/').replace('/', '.');
                name = name.substring(0, name.length() - ".class".length());
                if (name.contains("$") || !named.test(name.substring(name.lastIndexOf('.') + 1))) continue;
                Class<?> c = Class.forName(name, false, GradedCatalog.class.getClassLoader());
                if (!Modifier.isAbstract(c.getModifiers())) classes.add(c);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (ClassNotFoundException e) {
            throw new IllegalStateException(e);
        }
        return classes;
    }

    public static boolean isSurefireTestName(String simple) {
        return simple.startsWith("Test") || simple.endsWith("Test") || simple.endsWith("Tests") || simple.endsWith("TestCase");
    }

    private static void collect(Class<?> c, boolean hidden, List<GradedTest> tests) {
        for (Class<?> k = c; k != null && k != Object.class; k = k.getSuperclass()) {
            for (Method m : k.getDeclaredMethods()) {
                Graded g = m.getAnnotation(Graded.class);
                if (g != null) tests.add(new GradedTest(g.lab(), g.points(), g.hint(), c.getName(), m.getName(), hidden || hidden(m)));
            }
        }
        for (Class<?> inner : c.getDeclaredClasses()) {
            if (inner.isAnnotationPresent(Nested.class)) collect(inner, hidden || hidden(inner), tests);
        }
    }

    private static boolean hidden(AnnotatedElement e) {
        return tags(e).contains(Graded.HIDDEN);
    }

    /** The JUnit Jupiter and jqwik tags written on a class or method (not those of its enclosing classes). */
    public static Set<String> tags(AnnotatedElement e) {
        Set<String> tags = new TreeSet<>();
        for (Tag t : e.getAnnotationsByType(Tag.class)) tags.add(t.value());
        for (net.jqwik.api.Tag t : e.getAnnotationsByType(net.jqwik.api.Tag.class)) tags.add(t.value());
        return tags;
    }

    /** The tags of a class and of the classes it is nested in: those JUnit gives its tests. */
    public static Set<String> inheritedTags(Class<?> c) {
        Set<String> tags = new TreeSet<>();
        for (Class<?> k = c; k != null; k = k.getEnclosingClass()) tags.addAll(tags(k));
        return tags;
    }
}
