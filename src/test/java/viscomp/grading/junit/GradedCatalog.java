package viscomp.grading;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Tag;

import viscomp.grading.PointsTable.GradedTest;
import viscomp.grading.junit.Graded;

/**
 * Every {@link Graded} test of the compiled tests, found as Surefire finds test classes (top-level classes
 * named {@code Test*}, {@code *Test}, {@code *Tests}, {@code *TestCase}, and their {@code @Nested} classes),
 * without running anything. Static helper classes nested in a test (fixtures) are not test classes.
 */
final class GradedCatalog {
    private GradedCatalog() {}

    static List<GradedTest> ofTheseTests() {
        try {
            return scan(Path.of(GradedCatalog.class.getProtectionDomain().getCodeSource().getLocation().toURI()));
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    static List<GradedTest> scan(Path testClasses) {
        List<GradedTest> tests = new ArrayList<>();
        try (Stream<Path> files = Files.walk(testClasses)) {
            for (Path f : files.filter(p -> p.toString().endsWith(".class")).sorted().toList()) {
                String name = testClasses.relativize(f).toString().replace('\\', '/').replace('/', '.');
                name = name.substring(0, name.length() - ".class".length());
                if (name.contains("$") || !isSurefireTestName(name.substring(name.lastIndexOf('.') + 1))) continue;
                Class<?> c = Class.forName(name, false, GradedCatalog.class.getClassLoader());
                if (Modifier.isAbstract(c.getModifiers())) continue;
                collect(c, hidden(c), tests);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (ClassNotFoundException e) {
            throw new IllegalStateException(e);
        }
        tests.sort(Comparator.comparing(GradedTest::className).thenComparing(GradedTest::method));
        return tests;
    }

    private static boolean isSurefireTestName(String simple) {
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

    private static boolean hidden(java.lang.reflect.AnnotatedElement e) {
        for (Tag t : e.getAnnotationsByType(Tag.class)) if (t.value().equals(Graded.HIDDEN)) return true;
        return false;
    }
}
