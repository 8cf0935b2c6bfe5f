package viscomp.grading;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.lang.reflect.Method;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.AtomicFiles;
import viscomp.grading.PointsTable.GradedTest;
import viscomp.grading.PointsTable.Sheet;
import viscomp.grading.junit.Graded;
import viscomp.grading.junit.GradedCatalog;
import viscomp.grading.junit.GradingListener;
import viscomp.texture.Labs;

/**
 * The points per lab (the README's lab table, the student README's, any other doc with the markers) and every lab
 * sheet's "Points" table are generated from the {@link Graded} annotations, and this test keeps them true: when a graded test is added or changed it fails, naming the
 * file and the command that rewrites the tables. Instructor-only (the skeleton leaves out hidden tests, so
 * its tables would not add up there).
 *
 * <p>{@code mvn test -Dtest=PointsTablesTest -Dviscomp.updatePoints=true} rewrites the tables (and adds a
 * "Points" section to a sheet that has none, before its "Questions").
 */
@Tag("instructor")
class PointsTablesTest {
    static final Path PROJECT = Path.of(System.getProperty(GradingListener.PROJECT_PROPERTY, ".")).toAbsolutePath();
    static final boolean UPDATE = Boolean.getBoolean("viscomp.updatePoints");
    static final String FIX = "run `mvn test -Dtest=PointsTablesTest -Dviscomp.updatePoints=true` and commit the tables it writes";

    static final Pattern README_BLOCK = Pattern.compile("(<!-- graded-points[^>]*-->\\n)(.*?)(<!-- end graded-points -->)", Pattern.DOTALL);
    static final Pattern SHEET_BLOCK = Pattern.compile("(<!-- graded-tests ([a-z0-9*-]+)[^>]*-->\\n)(.*?)(<!-- end graded-tests -->)",
            Pattern.DOTALL);

    final List<GradedTest> tests = GradedCatalog.ofTheseTests();
    final List<Sheet> sheets = PointsTable.sheets(PROJECT);

    @Test
    void everyPointsPerLabTableIsTheGradedTestsPoints() throws IOException {
        List<String> stale = new ArrayList<>();
        List<String> withTable = new ArrayList<>();
        for (String doc : documents()) {
            Path file = PROJECT.resolve(doc);
            String text = Files.readString(file, StandardCharsets.UTF_8);
            Matcher m = README_BLOCK.matcher(text);
            if (!m.find()) continue;
            withTable.add(doc);
            String expected = linksFrom(installedAt(doc), PointsTable.readme(tests, sheets));
            if (m.group(2).equals(expected)) continue;
            if (UPDATE) AtomicFiles.writeString(file, text.substring(0, m.start(2)) + expected + text.substring(m.end(2)));
            else stale.add(doc + ", expected:\n" + expected);
        }
        for (String needed : List.of("README.md", STUDENT_README)) {
            assertTrue(withTable.contains(needed),
                    needed + " has no <!-- graded-points --> ... <!-- end graded-points --> block for the points table");
        }
        if (!stale.isEmpty()) fail("points per lab that are not those of the @Graded tests; " + FIX + ": " + String.join("\n", stale));
    }

    /** The student README becomes the skeleton's README.md, so its links are written from the project's root. */
    static final String STUDENT_README = "docs/student/README.md";

    /** Where a document's links start from: its own folder, or the root for the student README. */
    static String installedAt(String doc) {
        return doc.equals(STUDENT_README) ? "README.md" : doc;
    }

    /** The table's links ("labs/...", from the root) as seen from {@code doc}'s folder. */
    static String linksFrom(String doc, String table) {
        int depth = (int) doc.chars().filter(c -> c == '/').count();
        return table.replace("](labs/", "](" + "../".repeat(depth) + "labs/");
    }

    /** README.md and every Markdown file under docs/, relative to the project. */
    static List<String> documents() throws IOException {
        List<String> docs = new ArrayList<>(List.of("README.md"));
        try (java.util.stream.Stream<Path> files = Files.walk(PROJECT.resolve("docs"))) {
            files.filter(f -> f.toString().endsWith(".md")).map(f -> PROJECT.relativize(f).toString().replace('\\', '/')).sorted()
                    .forEach(docs::add);
        }
        return docs;
    }

    @Test
    void everyLabSheetsPointsTableIsItsGradedTests() throws IOException {
        List<String> stale = new ArrayList<>();
        for (Sheet sheet : sheets) {
            Path file = PROJECT.resolve(sheet.path());
            String text = Files.readString(file, StandardCharsets.UTF_8);
            StringBuilder updated = new StringBuilder();
            Matcher m = SHEET_BLOCK.matcher(text);
            int last = 0;
            boolean any = false;
            while (m.find()) {
                any = true;
                String expected = PointsTable.sheet(m.group(2), tests);
                if (!m.group(3).equals(expected)) stale.add(sheet.path() + " (" + m.group(2) + ")");
                updated.append(text, last, m.start(3)).append(expected);
                last = m.end(3);
            }
            updated.append(text.substring(last));
            boolean graded = tests.stream().anyMatch(t -> PointsTable.sheetOf(t.lab(), sheets).equals(java.util.Optional.of(sheet)));
            if (!any && graded) {
                stale.add(sheet.path() + " (no Points section)");
                updated = new StringBuilder(withPointsSection(text, sheet));
            }
            if (UPDATE && !updated.toString().equals(text)) AtomicFiles.writeString(file, updated.toString());
        }
        if (!stale.isEmpty() && !UPDATE) fail("lab sheets whose points table is not their @Graded tests: " + stale + "; " + FIX);
    }

    /** A sheet's new "Points" section, before its "Questions" (or at the end). */
    private String withPointsSection(String text, Sheet sheet) {
        String label = tests.stream().map(GradedTest::lab).filter(sheet::covers).distinct().count() > 1
                ? sheet.slug() + "-*"
                : sheet.slug();
        String section = "## Points\n\n"
                + "A graded test earns its points when it passes (the last lines of `mvn test` are the table).\n\n"
                + "<!-- graded-tests " + label + ": generated from the @Graded tests by PointsTablesTest -->\n"
                + PointsTable.sheet(label, tests) + "<!-- end graded-tests -->\n\n";
        int questions = text.indexOf("\n## Questions");
        return questions < 0
                ? text + (text.endsWith("\n") ? "\n" : "\n\n") + section.stripTrailing() + "\n"
                : text.substring(0, questions + 1) + section + text.substring(questions + 1);
    }

    @Test
    void everyGradedTestFollowsTheGradingConventions() throws Exception {
        List<String> problems = new ArrayList<>();
        for (GradedTest t : tests) {
            String where = t.simpleName() + " (" + t.lab() + ")";
            if (!t.lab().matches("[a-z0-9]+(-[a-z0-9]+)*")) problems.add(where + ": lab is not a kebab-case name");
            if (t.points() < 1 || t.points() > 3) problems.add(where + ": " + t.points() + " points (1 to 3 a test)");
            if (!t.hint().matches("Steps? .*"))
                problems.add(where + ": the hint must name the lab step (\"Step K: ...\"), was \""
                        + t.hint() + "\"");
            String source = "src/test/java/" + t.className().replaceAll("\\$.*", "").replace('.', '/') + ".java";
            if (t.hidden() && Files.exists(PROJECT.resolve(source)) && !SkeletonMaker.isHiddenTest(PROJECT, source)) {
                problems.add(where + ": tagged hidden, but " + source
                        + " does not say @Tag(\"hidden\") literally, so the skeleton would keep it");
            }
            Method m = findMethod(Class.forName(t.className(), false, getClass().getClassLoader()), t.method());
            for (Tag tag : m.getAnnotationsByType(Tag.class)) {
                if (tag.value().equals(Graded.HIDDEN)) {
                    problems.add(where + ": @Tag(\"hidden\") goes on the class (the skeleton leaves whole files out)");
                }
            }
        }
        if (!problems.isEmpty()) fail("graded tests that break the conventions (README, \"Grading\"):\n  " + String.join("\n  ", problems));
    }

    @Test
    void everyTextureLabHasGradedTests() {
        for (String lab : Labs.names()) {
            assertTrue(tests.stream().anyMatch(t -> t.lab().equals(lab)), "lab " + lab + " has no @Graded test");
        }
    }

    @Test
    void theCatalogFindsTheGradedTestsOfTheFirstLabs() {
        // The catalog itself must not be blind: lab 1's graded tests are there, the listener's fixtures are not.
        assertTrue(tests.stream().anyMatch(t -> t.className().equals("viscomp.texture.TexturedQuadLabTest")
                && t.method().equals("imageTopLeftAppearsTopLeftForPngJpegAndBmp") && t.points() == 2), tests.toString());
        assertEquals(0, tests.stream().filter(t -> t.lab().startsWith("fixture-")).count(), "fixtures are not graded tests of the project");
    }

    private static Method findMethod(Class<?> c, String name) {
        for (Class<?> k = c; k != null; k = k.getSuperclass()) {
            for (Method m : k.getDeclaredMethods()) if (m.getName().equals(name)) return m;
        }
        throw new IllegalStateException(c + " has no method " + name);
    }
}
