package viscomp.view;

import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.CameraSpec;

/**
 * The camera of {@code view} turned about its look-at point a: the eye moves on a sphere around a (a mouse drag),
 * nearer or farther (the wheel); the look-at point, the up vector and the field of view stay the scene's. Angles are
 * spherical coordinates about the up vector, so a drag across turns the scene about its vertical and a drag down
 * shows it from higher up.
 */
public final class Orbit {
    /** Degrees the camera turns per pixel of drag. */
    public static final double DEGREES_PER_PIXEL = 0.4;
    /** The distance changes by this factor per notch of the wheel. */
    public static final double ZOOM_PER_NOTCH = 1.1;
    /** The eye keeps this far (degrees) from the up vector's axis: on it, the camera has no left and right. */
    private static final double POLE_MARGIN = 1;

    private final CameraSpec home;
    private final Vec3 up, across, side; // an orthonormal frame: up, and two directions perpendicular to it
    private final double homePolar, homeDistance;
    private double azimuth, polar, distance;

    public Orbit(CameraSpec home) {
        this.home = home;
        Vec3 offset = home.eye().minus(home.lookAt());
        up = home.up().normalized();
        Vec3 flat = offset.minus(up.times(offset.dot(up)));
        across = flat.normalized(); // not zero: the scene reader refuses a look direction parallel to up
        side = up.cross(across);
        homeDistance = offset.length();
        homePolar = Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, offset.dot(up) / homeDistance))));
        reset();
    }

    /** Back to the scene's own camera. */
    public void reset() {
        azimuth = 0;
        polar = homePolar;
        distance = homeDistance;
    }

    /** Turns the camera for a drag of (dx, dy) pixels: right turns the scene to the right, down raises the eye. */
    public void drag(double dx, double dy) {
        azimuth -= dx * DEGREES_PER_PIXEL;
        polar = Math.max(POLE_MARGIN, Math.min(180 - POLE_MARGIN, polar - dy * DEGREES_PER_PIXEL));
    }

    /** Moves the eye {@link #ZOOM_PER_NOTCH} times farther per notch (negative: nearer), within 1/50 and 20 times the scene's distance. */
    public void zoom(double notches) {
        distance = Math.max(homeDistance / 50, Math.min(homeDistance * 20, distance * Math.pow(ZOOM_PER_NOTCH, notches)));
    }

    /** Whether the camera is the scene's own. */
    public boolean isHome() {
        return azimuth == 0 && polar == homePolar && distance == homeDistance;
    }

    /** The degrees turned about the up vector since the scene's camera (for the caption). */
    public double azimuthDegrees() {
        return azimuth;
    }

    /** The eye's distance from the look-at point as a share of the scene's. */
    public double zoomFactor() {
        return distance / homeDistance;
    }

    /** The camera now. */
    public CameraSpec camera() {
        if (isHome()) return home;
        double p = Math.toRadians(polar), a = Math.toRadians(azimuth);
        Vec3 direction = up.times(Math.cos(p)).plus(across.times(Math.sin(p) * Math.cos(a))).plus(side.times(Math.sin(p) * Math.sin(a)));
        return new CameraSpec(home.lookAt().plus(direction.times(distance)), home.lookAt(), home.up(), home.fovDegrees(), home.fovAxis());
    }
}
