package viscomp.raytrace.material;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.math.Vec3;

@Tag("raytrace-recursion")
class FresnelAndRefractionTest {
    private static Vec3 at(double degreesFromNormal) {
        double a = Math.toRadians(degreesFromNormal);
        return new Vec3(Math.sin(a), -Math.cos(a), 0); // arriving from above onto the plane y = 0
    }

    @Test
    @Graded(lab = "raytrace-recursion", points = 1, hint = "Step 1: the perfect reflection of d about N: the angle of reflection equals the angle of incidence")
    void theReflectedRayLeavesAtTheAngleItArrived() {
        Vec3 d = at(35);
        Vec3 r = Reflection.reflect(d, Vec3.Y);
        assertEquals(0, r.minus(new Vec3(d.x(), -d.y(), d.z())).length(), 1e-12,
                "d = " + d + " reflected about N = +y should be " + new Vec3(d.x(), -d.y(), 0) + ", was " + r);
        assertEquals(0, Reflection.reflect(d, Vec3.Y.negated()).minus(r).length(), 1e-12, "the side the normal points to does not matter");
    }

    @Test
    @Graded(lab = "raytrace-recursion", points = 2, hint = "Step 2: Snell's law n1 sin(theta1) = n2 sin(theta2), and no refracted ray beyond the critical angle")
    void refractionObeysSnellsLawAndTotalInternalReflectionHappensBeyondTheCriticalAngle() {
        double n1 = 1, n2 = 1.5;
        for (double deg : new double[] {0, 20, 45, 70, 89}) {
            Vec3 t = Refraction.refract(at(deg), Vec3.Y, n1 / n2);
            assertNotNull(t, "entering glass at " + deg + " degrees always refracts");
            double sin2 = Math.abs(t.x()) / t.length();
            assertEquals(n1 * Math.sin(Math.toRadians(deg)), n2 * sin2, 1e-12, "n1 sin(theta1) = n2 sin(theta2) at " + deg + " degrees");
            assertTrue(t.y() < 0, "the refracted ray continues into the glass (downwards)");
            assertEquals(1, t.length(), 1e-12, "unit length");
        }
        double critical = Math.toDegrees(Math.asin(1 / 1.5)); // 41.81 degrees from glass to air
        assertNotNull(Refraction.refract(at(critical - 0.5), Vec3.Y, 1.5),
                "from glass to air just below the critical angle the ray escapes");
        assertNull(Refraction.refract(at(critical + 0.5), Vec3.Y, 1.5),
                "from glass to air beyond the critical angle " + critical + ": total internal reflection");
        assertNull(Refraction.refract(at(80), Vec3.Y, 1.5), "far beyond the critical angle: total internal reflection");
    }

    @Test
    void schlicksFresnelIsR0HeadOnOneAtGrazingAndTheSameFromBothSides() {
        double r0 = Math.pow((1 - 1.5) / (1 + 1.5), 2);
        assertEquals(r0, Fresnel.schlick(1, 1.5, 1, 1), 1e-15, "R0 = ((n1 - n2)/(n1 + n2))^2 = 0.04 head on");
        assertEquals(1, Fresnel.schlick(1, 1.5, 0, Math.sqrt(1 - 1 / 2.25)), 1e-12, "everything is reflected at grazing incidence");
        // The same path in reverse: cos(theta) is taken in the less dense medium either way.
        double cosAir = Math.cos(Math.toRadians(50)), cosGlass = Math.sqrt(1 - Math.pow(Math.sin(Math.toRadians(50)) / 1.5, 2));
        assertEquals(Fresnel.schlick(1, 1.5, cosAir, cosGlass), Fresnel.schlick(1.5, 1, cosGlass, cosAir), 1e-15);
    }

    @Test
    void cauchysEquationBendsBlueMoreThanRed() {
        RefractiveIndex crown = new RefractiveIndex(1.5046, 0.0042);
        assertTrue(crown.at(0.45) > crown.at(0.65), "n(blue) > n(red)");
        assertEquals(1.5046 + 0.0042 / 0.25, crown.at(0.5), 1e-15, "n = A + B / lambda^2 at 0.5 um");
        assertTrue(crown.isDispersive() && !RefractiveIndex.constant(1.5).isDispersive());
    }
}
