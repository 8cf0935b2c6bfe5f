package viscomp.raytrace.scene;

import viscomp.raytrace.camera.Camera;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.math.Vec3;

/** The slides' input: viewing position v, look-at point a, up vector u, and the field of view. */
public record CameraSpec(Vec3 eye, Vec3 lookAt, Vec3 up, double fovDegrees, FovAxis fovAxis) {
    /** Throws IllegalArgumentException for a camera that cannot be made (a zero up vector, up parallel to the look, ...). */
    public void validate(int width, int height) {
        Camera.validate(eye, lookAt, up, fovDegrees, width, height);
    }

    /** The camera for an image of this size (checked when the scene is read, so this does not throw then). */
    public Camera camera(int width, int height) {
        return new Camera(eye, lookAt, up, fovDegrees, fovAxis, width, height);
    }
}
