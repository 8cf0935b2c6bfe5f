package viscomp.raytrace.camera;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.junit.Graded;
import viscomp.raytrace.math.Vec3;

@Tag("raytrace-camera")
class CameraTest {
    private static final Vec3 EYE = new Vec3(1, 2, 3);
    private static final Vec3 LOOK = new Vec3(0.3, -0.2, -1).normalized();
    private static final Vec3 UP = Vec3.Y;

    private static double angleDegrees(Vec3 a, Vec3 b) {
        return Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, a.normalized().dot(b.normalized())))));
    }

    @Test
    @Graded(lab = "raytrace-camera", points = 2, hint = "Step 1 and 2: u, v, o and v(x, y) from the slide 'From Pixels to Rays'")
    void theCentrePixelsRayIsTheLookDirection() {
        // 101 x 75 pixels: the centre pixel (50, 37) has its centre at (50.5, 37.5), the middle of the image.
        Camera camera = new Camera(EYE, EYE.plus(LOOK), UP, 60, FovAxis.HORIZONTAL, 101, 75);
        Vec3 d = camera.ray(50.5, 37.5).direction();
        double angle = angleDegrees(d, LOOK);
        assertTrue(angle < 1e-9, "the ray through the centre pixel (50, 37) of a 101x75 image should point along look "
                + LOOK + " but points along " + d + " (" + angle + " degrees off)");
        assertEquals(EYE, camera.ray(50.5, 37.5).origin(), "primary rays start at the viewing position");
    }

    @Test
    @Graded(lab = "raytrace-camera", points = 2, hint = "Step 1: o = look/|look| width/(2 tan(fov/2)) - width/2 u - height/2 v")
    void theLeftAndRightEdgeRaysMakeHalfTheFieldOfViewWithTheLook() {
        // The look-at point 7 units away: look = a - eye is not a unit vector here.
        Camera camera = new Camera(EYE, EYE.plus(LOOK.times(7)), UP, 70, FovAxis.HORIZONTAL, 200, 100);
        double left = angleDegrees(camera.direction(0, 50), LOOK);
        double right = angleDegrees(camera.direction(200, 50), LOOK);
        assertEquals(35, left, 1e-9, "the ray through the left edge (x = 0, y = height/2) should make fov/2 = 35 degrees with look");
        assertEquals(35, right, 1e-9, "the ray through the right edge (x = width, y = height/2) should make fov/2 = 35 degrees with look");
        double across = angleDegrees(camera.direction(0, 50), camera.direction(200, 50));
        assertEquals(70, across, 1e-9, "the left and right edge rays should be fov = 70 degrees apart");
        double planeDistance = 200 / (2 * Math.tan(Math.toRadians(35)));
        assertEquals(planeDistance, camera.direction(100, 50).length(), 1e-9,
                "v(width/2, height/2) is not normalised: its length should be the image plane's distance in pixels, width/(2 tan(fov/2))");
    }

    @Test
    @Graded(lab = "raytrace-camera", points = 1, hint = "Step 1: u = look x up / |look x up|, v = look x u / |look x u|")
    void rasterYGrowsDownwardsAndXToTheRight() {
        Camera camera = new Camera(Vec3.ZERO, new Vec3(0, 0, -1), UP, 60, FovAxis.HORIZONTAL, 64, 48);
        Vec3 top = camera.direction(32, 0), bottom = camera.direction(32, 48);
        Vec3 left = camera.direction(0, 24), right = camera.direction(64, 24);
        assertTrue(top.y() > 0 && bottom.y() < 0, "looking along -z with up +y, row y = 0 should look up (+y) and row y = height down; saw "
                + top + " at the top and " + bottom + " at the bottom");
        assertTrue(left.x() < 0 && right.x() > 0, "column x = 0 should look left (-x) and x = width right; saw " + left + " and " + right);
        Camera.RasterBasis b = camera.basis();
        assertEquals(1, b.u().length(), 1e-12, "u is a unit vector");
        assertEquals(1, b.v().length(), 1e-12, "v is a unit vector");
    }

    @Test
    void aVerticalFieldOfViewIsMeasuredAcrossTheHeight() {
        Camera camera = new Camera(Vec3.ZERO, new Vec3(0, 0, -1), UP, 45, FovAxis.VERTICAL, 640, 480);
        assertEquals(45, angleDegrees(camera.direction(320, 0), camera.direction(320, 480)), 1e-9, "fovy spans the image's height");
        double fovX = Math.toDegrees(2 * Math.atan(Math.tan(Math.toRadians(22.5)) * 640 / 480));
        assertEquals(fovX, camera.horizontalFovDegrees(), 1e-9);
    }

    @Test
    void aCameraWithoutADirectionOrWithUpAlongTheLookIsRejected() {
        assertThrows(IllegalArgumentException.class,
                () -> new Camera(Vec3.ZERO, new Vec3(0, 0, -1), Vec3.ZERO, 60, FovAxis.HORIZONTAL, 10, 10));
        assertThrows(IllegalArgumentException.class,
                () -> new Camera(Vec3.ZERO, new Vec3(0, 3, 0), Vec3.Y, 60, FovAxis.HORIZONTAL, 10, 10));
        assertThrows(IllegalArgumentException.class, () -> new Camera(Vec3.ZERO, Vec3.ZERO, Vec3.Y, 60, FovAxis.HORIZONTAL, 10, 10));
        assertThrows(IllegalArgumentException.class, () -> new Camera(Vec3.ZERO, Vec3.X, Vec3.Y, 180, FovAxis.HORIZONTAL, 10, 10));
    }
}
