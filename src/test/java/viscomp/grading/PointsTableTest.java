package viscomp.grading;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.grading.PointsTable.GradedTest;
import viscomp.grading.PointsTable.Score;
import viscomp.grading.PointsTable.Sheet;

@Tag("instructor")
class PointsTableTest {
    @TempDir
    Path project;

    static final List<GradedTest> TESTS = List.of(
            new GradedTest("wrap-modes", 2, "Step 10: the border colour", "viscomp.texture.WrapModesLabTest", "border", false),
            new GradedTest("wrap-modes", 1, "Step 2: repeat", "viscomp.texture.WrapModesLabTest", "repeats", false),
            new GradedTest("raytrace-sphere", 3, "Step 1: the quadratic", "viscomp.raytrace.SphereTest", "hits", true),
            new GradedTest("textured-quad", 1.5, "Step 1: load it", "viscomp.texture.TexturedQuadLabTest", "loads", false));

    List<Sheet> sheets() throws IOException {
        Files.createDirectories(project.resolve("labs"));
        for (String s : List.of("01-textured-quad.md", "03-wrap-modes.md", "12-raytrace.md", "notes.md")) {
            Files.writeString(project.resolve("labs").resolve(s), "#\n");
        }
        return PointsTable.sheets(project);
    }

    @Test
    void labsAreInTheOrderOfTheirSheetsAndTheTotalsAddUp() throws IOException {
        assertEquals("| lab | graded tests | points | sheet |\n|---|---|---|---|\n"
                + "| `textured-quad` | 1 | 1.5 | [labs/01-textured-quad.md](labs/01-textured-quad.md) |\n"
                + "| `wrap-modes` | 2 | 3 | [labs/03-wrap-modes.md](labs/03-wrap-modes.md) |\n"
                + "| `raytrace-sphere` | 1 | 3 | [labs/12-raytrace.md](labs/12-raytrace.md) |\n"
                + "| **total** | 4 | 7.5 | |\n", PointsTable.readme(TESTS, sheets()));
    }

    @Test
    void aSheetsTableListsItsStepsInNumberOrderAndHidesHiddenTestsNames() {
        assertEquals("| step | test | points |\n|---|---|---|\n"
                + "| Step 2: repeat | `WrapModesLabTest.repeats` | 1 |\n"
                + "| Step 10: the border colour | `WrapModesLabTest.border` | 2 |\n"
                + "| | **total** | **3** |\n", PointsTable.sheet("wrap-modes", TESTS));
        String parts = PointsTable.sheet("raytrace-*", TESTS);
        assertTrue(parts.contains("| `raytrace-sphere` | Step 1: the quadratic | (hidden: the autograder runs it) | 3 |"), parts);
    }

    @Test
    void theConsoleTableCountsPassedTestsAndEarnedPoints() throws IOException {
        String table = PointsTable.console(List.of(new Score("wrap-modes", 2, 2), new Score("wrap-modes", 1, 0),
                new Score("textured-quad", 1.5, 1.5)), sheets());
        assertTrue(
                table.matches(
                        "(?s).*textured-quad\\s+1 / 1\\s+1.5 / 1.5\\n.*wrap-modes\\s+1 / 2\\s+2 / 3\\n.*total\\s+2 / 3\\s+3.5 / 4.5\\n"),
                table);
        assertTrue(table.indexOf("textured-quad") < table.indexOf("wrap-modes"), "sheet order: " + table);
    }

    @Test
    void pointsAreWrittenAsPeopleWriteThem() {
        assertEquals("2", PointsTable.points(2.0));
        assertEquals("1.5", PointsTable.points(1.5));
        assertEquals("1 point", PointsTable.pointsWord(1));
        assertEquals("3 points", PointsTable.pointsWord(3));
    }
}
