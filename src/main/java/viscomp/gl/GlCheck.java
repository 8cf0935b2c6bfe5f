package viscomp.gl;

import com.jogamp.opengl.GL;

/** {@code glGetError} after a step: tests always check, demos when started with {@code --debug}. */
public final class GlCheck {
    private GlCheck() {}

    /** Throws {@link GlError} naming the step if the error flag is set; clears all pending flags. */
    public static void check(GL gl, String step) {
        int first = gl.glGetError();
        if (first == GL.GL_NO_ERROR) return;
        // glGetError returns one flag per call; drain the rest so the next step starts clean.
        for (int i = 0; i < 16 && gl.glGetError() != GL.GL_NO_ERROR; i++) { /* drain */ }
        throw new GlError(step, first);
    }

    /** Clears pending error flags and returns the first one (GL_NO_ERROR if none). */
    public static int drain(GL gl) {
        int first = gl.glGetError();
        for (int i = 0; i < 16 && gl.glGetError() != GL.GL_NO_ERROR; i++) { /* drain */ }
        return first;
    }
}
