package viscomp.raytrace.material;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.math.Color;

@Tag("raytrace-textures")
class CheckerTextureTest {
    private static final Color RED = new Color(1, 0, 0), WHITE = Color.WHITE;

    @Test
    @Graded(lab = "raytrace-textures", points = 2, hint = "Step 1: find the square (s, t) lies in (mind negative coordinates), then choose the colour by its parity")
    void neighbouringSquaresAlternateIncludingAcrossZero() {
        CheckerTexture checker = new CheckerTexture(WHITE, RED, 0.5);
        assertEquals(WHITE, checker.colorAt(0.1, 0.1), "(0.1, 0.1) is in square (0, 0): even");
        assertEquals(RED, checker.colorAt(0.6, 0.1), "(0.6, 0.1) is in square (1, 0): odd");
        assertEquals(RED, checker.colorAt(0.1, 0.6), "(0.1, 0.6) is in square (0, 1): odd");
        assertEquals(WHITE, checker.colorAt(0.6, 0.6), "(0.6, 0.6) is in square (1, 1): even");
        assertEquals(RED, checker.colorAt(-0.1, 0.1), "(-0.1, 0.1) is in square (-1, 0): odd (floor, not truncation towards zero)");
        assertEquals(WHITE, checker.colorAt(-0.1, -0.1), "(-0.1, -0.1) is in square (-1, -1): even");
        assertEquals(WHITE, checker.colorAt(10.25, -3.75), "(10.25, -3.75) is in square (20, -8): even");
    }
}
