package viscomp.raytrace.material;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.StringReader;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.BadInputException;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.scene.Scene;

/**
 * The exact dielectric Fresnel equations beside Schlick's approximation, against published values: normal incidence
 * ((n1 - n2) / (n1 + n2))^2, Brewster's angle (R_p = 0), 45 degrees onto glass (Hecht, Optics, 5th ed., fig. 4.49:
 * R_s = 0.092, R_p = 0.0085), and total internal reflection.
 */
@Tag("raytrace-recursion")
class ExactFresnelTest {
    private static double cosTransmitted(double n1, double n2, double thetaDegrees) {
        double s = n1 / n2 * Math.sin(Math.toRadians(thetaDegrees));
        return Math.sqrt(1 - s * s);
    }

    private static double exactAt(double n1, double n2, double degrees) {
        return Fresnel.exact(n1, n2, Math.cos(Math.toRadians(degrees)), cosTransmitted(n1, n2, degrees));
    }

    @Test
    void headOnBothAreR0() {
        for (double[] p : new double[][] {{1, 1.5}, {1.5, 1}, {1, 1.333}, {1.333, 1.5}}) {
            double r0 = Math.pow((p[0] - p[1]) / (p[0] + p[1]), 2);
            assertEquals(r0, Fresnel.exact(p[0], p[1], 1, 1), 1e-15, "exact, n1 = " + p[0] + ", n2 = " + p[1]);
            assertEquals(r0, Fresnel.schlick(p[0], p[1], 1, 1), 1e-15, "Schlick, n1 = " + p[0] + ", n2 = " + p[1]);
        }
        assertEquals(0.04, Fresnel.exact(1, 1.5, 1, 1), 1e-15, "4% from glass head on");
    }

    @Test
    void atBrewstersAngleOnlyTheSPolarisedShareIsReflected() {
        double brewster = Math.toDegrees(Math.atan(1.5)); // 56.31 degrees
        double theta2 = 90 - brewster; // reflected and refracted rays are perpendicular there
        double rs = Math.pow(Math.sin(Math.toRadians(brewster - theta2)) / Math.sin(Math.toRadians(brewster + theta2)), 2);
        assertEquals(0.1479, rs, 5e-5, "R_s at Brewster's angle for n = 1.5 (published: 0.148)");
        assertEquals(rs / 2, exactAt(1, 1.5, brewster), 1e-12, "unpolarised: (R_s + 0) / 2");
        // Schlick's approximation knows no polarisation: 0.057 against the exact 0.074 there.
        double schlick = Fresnel.schlick(1, 1.5, Math.cos(Math.toRadians(brewster)), cosTransmitted(1, 1.5, brewster));
        assertEquals(0.0568, schlick, 5e-5);
    }

    @Test
    void at45DegreesOntoGlassItMatchesHecht() {
        double rs = 0.0920, rp = 0.0085; // Hecht's curves for n = 1.5
        assertEquals((rs + rp) / 2, exactAt(1, 1.5, 45), 2e-4);
        assertEquals(0.0421, Fresnel.schlick(1, 1.5, Math.cos(Math.toRadians(45)), cosTransmitted(1, 1.5, 45)), 1e-4,
                "Schlick's is 0.008 low there");
    }

    @Test
    void beyondTheCriticalAngleEverythingIsReflectedAndAtGrazingIncidenceToo() {
        double critical = Math.toDegrees(Math.asin(1 / 1.5));
        assertEquals(1, Fresnel.exactAt(1.5, 1, Math.cos(Math.toRadians(critical + 1))), 0, "total internal reflection");
        assertEquals(1, Fresnel.exactAt(1.5, 1, Math.cos(Math.toRadians(critical + 0.001))), 0);
        assertTrue(Fresnel.exactAt(1.5, 1, Math.cos(Math.toRadians(critical - 1))) < 1, "just inside the critical angle some escapes");
        assertEquals(1, Fresnel.exact(1, 1.5, 0, cosTransmitted(1, 1.5, 90)), 1e-12, "grazing: everything");
    }

    @Test
    void bothAreTheSameFromEitherSideAndNothingIsReflectedWithoutABoundary() {
        double c1 = Math.cos(Math.toRadians(50)), c2 = cosTransmitted(1, 1.5, 50);
        assertEquals(Fresnel.exact(1, 1.5, c1, c2), Fresnel.exact(1.5, 1, c2, c1), 1e-15, "reciprocity");
        assertEquals(0, Fresnel.Form.SCHLICK.reflectance(1.5, 1.5, 0.1, 0.1), "n1 = n2: no boundary, even at grazing angles");
        assertEquals(0, Fresnel.Form.EXACT.reflectance(1.5, 1.5, 0.1, 0.1));
        assertEquals(Fresnel.schlick(1, 1.5, c1, c2), Fresnel.Form.SCHLICK.reflectance(1, 1.5, c1, c2), 0);
    }

    @Test
    void sceneFilesChooseTheFormAndAbsorption() {
        Scene s = read("""
                materials:
                  a: {transparent: 1, ior: 1.5, fresnel: exact, absorption: {color: [0.5, 1, 1], distance: 2}}
                  b: {transparent: 1, ior: 1.5, fresnel: schlick}
                  c: {transparent: 1, ior: 1.5, fresnel: true}
                  d: {transparent: 1, ior: 1.5}
                shapes:
                  - sphere: {center: [0, 0, 0], radius: 1, material: a}
                  - sphere: {center: [3, 0, 0], radius: 1, material: b}
                  - sphere: {center: [6, 0, 0], radius: 1, material: c}
                  - sphere: {center: [9, 0, 0], radius: 1, material: d}
                """);
        assertEquals(Fresnel.Form.EXACT, s.objects().get(0).material().fresnel());
        assertEquals(Math.log(2) / 2, s.objects().get(0).material().absorption().r(), 1e-15, "sigma = -ln(0.5) / 2");
        assertEquals(0, s.objects().get(0).material().absorption().g(), 0);
        assertEquals(Fresnel.Form.SCHLICK, s.objects().get(1).material().fresnel());
        assertEquals(Fresnel.Form.SCHLICK, s.objects().get(2).material().fresnel(), "true is Schlick's, as before");
        assertEquals(Fresnel.Form.NONE, s.objects().get(3).material().fresnel());
        BadInputException e = assertThrows(BadInputException.class, () -> read("materials:\n  a: {fresnel: fast}\n"));
        assertTrue(e.getMessage().startsWith("t.yaml:3:") && e.getMessage().contains("schlick, exact or none"), e.getMessage());
        e = assertThrows(BadInputException.class, () -> read("materials:\n  a:\n    absorption: {color: [0, 1, 1], distance: 1}\n"));
        assertTrue(e.getMessage().startsWith("t.yaml:4:") && e.getMessage().contains("(0, 1]"), e.getMessage());
    }

    private static Scene read(String yaml) {
        return SceneReader.readYaml("t.yaml", new StringReader("camera: {eye: [0, 0, 9], lookAt: [0, 0, 0]}\n" + yaml), Path.of("."));
    }
}
