package viscomp.raytrace.material;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.light.Attenuation;
import viscomp.raytrace.light.LightSample;
import viscomp.raytrace.light.PointLight;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Vec3;

@Tag("raytrace-shading")
class PhongTest {
    private static final Vec3 N = Vec3.Y;
    private static final Color KD = new Color(0.8, 0.4, 0.2), KS = new Color(0.5, 0.5, 0.5), WHITE = Color.WHITE;

    private static void assertColor(Color expected, Color seen, String what) {
        assertEquals(expected.r(), seen.r(), 1e-12, what + ": red (expected " + expected + ", saw " + seen + ")");
        assertEquals(expected.g(), seen.g(), 1e-12, what + ": green (expected " + expected + ", saw " + seen + ")");
        assertEquals(expected.b(), seen.b(), 1e-12, what + ": blue (expected " + expected + ", saw " + seen + ")");
    }

    @Test
    @Graded(lab = "raytrace-shading", points = 2, hint = "Step 1: the diffuse term k_d (N.L) and the specular term k_s (R.V)^n, R = 2 (N.L) N - L")
    void phongGivesTheDiffuseCosineAndTheHighlightInTheMirrorDirection() {
        double a = Math.toRadians(60);
        Vec3 l = new Vec3(Math.sin(a), Math.cos(a), 0); // 60 degrees from the normal: N.L = 0.5
        Vec3 mirror = new Vec3(-Math.sin(a), Math.cos(a), 0); // the viewer exactly in the mirror direction: R.V = 1
        Color c = Phong.illuminate(ShadingModel.PHONG, N, l, mirror, WHITE, KD, KS, 10, true);
        assertColor(KD.times(0.5).plus(KS), c, "light at 60 degrees, viewer in the mirror direction: k_d/2 + k_s");
        Vec3 v = new Vec3(0, 1, 0); // viewer overhead: R.V = cos 60 = 0.5
        Color c2 = Phong.illuminate(ShadingModel.PHONG, N, l, v, new Color(2, 2, 2), KD, KS, 3, true);
        assertColor(KD.times(0.5).plus(KS.times(Math.pow(0.5, 3))).times(2), c2, "light colour 2, viewer overhead: 2 (k_d/2 + k_s 0.5^3)");
        // The viewer beside the light: R.V = cos 120 = -0.5, and an even exponent would turn that into a highlight.
        Color c3 = Phong.illuminate(ShadingModel.PHONG, N, l, l, WHITE, KD, KS, 2, true);
        assertColor(KD.times(0.5), c3, "viewer beside the light, R.V < 0, exponent 2: k_d/2 and no highlight");
    }

    @Test
    @Graded(lab = "raytrace-shading", points = 1, hint = "Step 1: Blinn-Phong uses H = (L + V)/|L + V| and (N.H)^n; a light behind the surface adds nothing")
    void blinnPhongUsesTheHalfVectorAndALightBehindTheSurfaceAddsNothing() {
        double a = Math.toRadians(60);
        Vec3 l = new Vec3(Math.sin(a), Math.cos(a), 0);
        Vec3 v = Vec3.Y; // H is 30 degrees from N
        Color c = Phong.illuminate(ShadingModel.BLINN_PHONG, N, l, v, WHITE, KD, KS, 4, true);
        assertColor(KD.times(0.5).plus(KS.times(Math.pow(Math.cos(Math.toRadians(30)), 4))), c, "Blinn-Phong: k_d (N.L) + k_s (N.H)^4");
        Vec3 below = new Vec3(0.6, -0.8, 0);
        assertColor(Color.BLACK, Phong.illuminate(ShadingModel.PHONG, N, below, v, WHITE, KD, KS, 4, true),
                "a light below the surface (N.L < 0)");
        assertColor(Color.BLACK, Phong.illuminate(ShadingModel.BLINN_PHONG, N, below, v, WHITE, KD, KS, 4, true),
                "a light below the surface (N.L < 0)");
    }

    @Test
    @Graded(lab = "raytrace-shading", points = 1, hint = "Step 2: a point light fades by 1 / (c0 + c1 d + c2 d^2)")
    void aPointLightFadesByItsAttenuation() {
        Attenuation att = new Attenuation(1, 0.1, 0.05);
        assertEquals(1 / (1 + 0.1 * 4 + 0.05 * 16), att.factor(4), 1e-15, "1 / (c0 + c1 d + c2 d^2) at d = 4 for (1, 0.1, 0.05)");
        LightSample s = new LightSample();
        new PointLight(new Vec3(0, 3, 4), new Color(1, 0.5, 0.25), new Attenuation(0, 0, 1)).sample(Vec3.ZERO, 0, null, s);
        assertEquals(5, s.distance, 1e-12, "the light is 5 away");
        assertEquals(0, s.direction.minus(new Vec3(0, 0.6, 0.8)).length(), 1e-15, "L points at the light");
        assertEquals(0.5 / 25, s.color.g(), 1e-15, "inverse-square attenuation of the green 0.5 at d = 5");
    }

    @Test
    void theCse167FormulaTakenLiterallyKeepsTheHighlightOfALightBehind() {
        Vec3 below = new Vec3(0.8, -0.1, 0).normalized();
        Vec3 v = new Vec3(-0.8, 0.1, 0).normalized().plus(new Vec3(0, 0.5, 0)).normalized();
        Color literal = Phong.illuminate(ShadingModel.BLINN_PHONG, N, below, v, WHITE, KD, KS, 1, false);
        double nh = N.dot(below.plus(v).normalized());
        assertEquals(KS.r() * Math.max(nh, 0), literal.r(), 1e-12, "D max(N.L, 0) + S max(N.H, 0)^s without a condition on N.L");
    }
}
