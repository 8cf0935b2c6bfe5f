package viscomp.gl;

import com.jogamp.math.Matrix4f;

/**
 * The orthographic projection that fits a flat picture of a given aspect ratio (x from -aspect to
 * aspect, y from -1 to 1) into a frame of any shape, keeping its proportions (letterboxed), so a
 * snapshot of the picture's own size shows it texel for texel.
 */
public final class Letterbox {
    private Letterbox() {}

    public static Matrix4f projection(float aspect, Frame frame) {
        float va = frame.aspect();
        if (va >= aspect) return new Matrix4f().setToOrtho(-va, va, -1, 1, -1, 1);
        return new Matrix4f().setToOrtho(-aspect, aspect, -aspect / va, aspect / va, -1, 1);
    }
}
