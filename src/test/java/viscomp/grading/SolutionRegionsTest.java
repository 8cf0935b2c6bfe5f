package viscomp.grading;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** The marker syntax every area uses: the markers below are in string literals, so they are not markers of this file. */
@Tag("instructor")
class SolutionRegionsTest {

    static String lines(String... lines) {
        return String.join("\n", lines) + "\n";
    }

    @Test
    void aRegionBecomesItsStubLinesWithThePrefixRemovedAndTheIndentationKept() {
        String source = lines(
                "int answer() {",
                "    // BEGIN SOLUTION",
                "    // STUB: throw new UnsupportedOperationException(\"Lab 3 (wrap-modes) step 2: compute it\");",
                "    int a = 6 * 7;",
                "    return a;",
                "    // END SOLUTION",
                "}");
        String skeleton = SolutionRegions.skeleton("A.java", source, r -> true);
        assertEquals(lines(
                "int answer() {",
                "    throw new UnsupportedOperationException(\"Lab 3 (wrap-modes) step 2: compute it\");",
                "}"), skeleton);
    }

    @Test
    void everyStubLineKeepsItsOwnIndentationAndExtraSpacesAfterThePrefix() {
        String source = lines(
                "  // BEGIN SOLUTION",
                "  // STUB: if (x) {",
                "  // STUB:     return 0;",
                "  // STUB: }",
                "  real();",
                "  // END SOLUTION");
        assertEquals(lines("  if (x) {", "      return 0;", "  }"), SolutionRegions.skeleton("A.java", source, r -> true));
    }

    @Test
    void aRegionWithoutStubLinesBecomesEmpty() {
        String source = lines("a();", "// BEGIN SOLUTION", "b();", "// END SOLUTION", "c();");
        assertEquals(lines("a();", "c();"), SolutionRegions.skeleton("A.java", source, r -> true));
    }

    @Test
    void glslTakesTheSameMarkers() {
        String source = lines(
                "void main()",
                "{",
                "    // BEGIN SOLUTION",
                "    // STUB: fColor = vec4(1.0, 0.0, 1.0, 1.0); // Lab 3 (wrap-modes) step 4: sample tex",
                "    fColor = color * texture(tex, texCoord);",
                "    // END SOLUTION",
                "}");
        String skeleton = SolutionRegions.skeleton("quad.frag", source, r -> true);
        assertTrue(skeleton.contains("    fColor = vec4(1.0, 0.0, 1.0, 1.0); // Lab 3 (wrap-modes) step 4: sample tex\n"), skeleton);
        assertTrue(!skeleton.contains("texture(tex"), skeleton);
    }

    @Test
    void windowsLineEndingsAreKept() {
        String source = "a();\r\n// BEGIN SOLUTION\r\n// STUB: s();\r\nb();\r\n// END SOLUTION\r\nc();\r\n";
        assertEquals("a();\r\ns();\r\nc();\r\n", SolutionRegions.skeleton("A.java", source, r -> true));
    }

    @Test
    void regionsNotChosenAreLeftExactlyAsTheyAre() {
        String source = lines("// BEGIN SOLUTION", "// STUB: one();", "first();", "// END SOLUTION",
                "// BEGIN SOLUTION", "// STUB: two();", "second();", "// END SOLUTION");
        String skeleton = SolutionRegions.skeleton("A.java", source, r -> r.beginLine() == 5);
        assertEquals(lines("// BEGIN SOLUTION", "// STUB: one();", "first();", "// END SOLUTION", "two();"), skeleton);
    }

    @Test
    void regionsAreFoundWithTheLinesOfTheirMarkers() {
        String source = lines("x", "// BEGIN SOLUTION", "// STUB: return 1;", "y", "// END SOLUTION", "z",
                "   //BEGIN SOLUTION (step 2)", "// END SOLUTION");
        SolutionRegions.Parse parse = SolutionRegions.parse("A.java", source);
        assertTrue(parse.ok(), parse.problems().toString());
        assertEquals(List.of(new SolutionRegions.Region(2, 5, List.of("return 1;")), new SolutionRegions.Region(7, 8, List.of())),
                parse.regions());
    }

    @Test
    void anEndWithoutABeginIsReportedWithFileAndLine() {
        SolutionRegions.Parse parse = SolutionRegions.parse("src/main/java/A.java", lines("a();", "  // END SOLUTION"));
        assertEquals(List.of("src/main/java/A.java:2: END SOLUTION without a BEGIN SOLUTION before it"), parse.problems());
    }

    @Test
    void aBeginInsideARegionIsReportedAsNestingWithBothLines() {
        SolutionRegions.Parse parse = SolutionRegions.parse("A.java", lines("// BEGIN SOLUTION", "a();", "// BEGIN SOLUTION",
                "// END SOLUTION"));
        assertEquals(1, parse.problems().size(), parse.problems().toString());
        String problem = parse.problems().get(0);
        assertTrue(problem.startsWith("A.java:3: BEGIN SOLUTION inside the region opened at line 1"), problem);
        assertTrue(problem.contains("never nest"), problem);
    }

    @Test
    void aBeginThatIsNeverClosedIsReportedAtItsLine() {
        SolutionRegions.Parse parse = SolutionRegions.parse("quad.frag", lines("void main() {", "  // BEGIN SOLUTION", "}"));
        assertEquals(List.of("quad.frag:2: BEGIN SOLUTION is never closed (END SOLUTION missing)"), parse.problems());
    }

    @Test
    void aStubLineOutsideARegionIsReported() {
        SolutionRegions.Parse parse = SolutionRegions.parse("A.java", lines("a();", "// STUB: b();"));
        assertEquals(1, parse.problems().size());
        assertTrue(parse.problems().get(0).startsWith("A.java:2: STUB line outside a solution region"), parse.problems().toString());
    }

    @Test
    void markersQuotedInCodeOrDocumentationAreNotMarkers() {
        String source = lines(
                "String s = \"// BEGIN SOLUTION\";",
                " * // END SOLUTION in a Javadoc line",
                "call(); // BEGIN SOLUTION after code",
                "// BEGIN SOLUTIONS are something else");
        SolutionRegions.Parse parse = SolutionRegions.parse("A.java", source);
        assertTrue(parse.ok(), parse.problems().toString());
        assertTrue(parse.regions().isEmpty());
    }

    @Test
    void malformedMarkersCannotBeTurnedIntoASkeleton() {
        IllegalArgumentException e = org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> SolutionRegions.skeleton("A.java", lines("// END SOLUTION"), r -> true));
        assertTrue(e.getMessage().contains("A.java:1"), e.getMessage());
    }
}
