package viscomp.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;

/**
 * What a lab needs to draw one frame: the size of the target, the time, and the framebuffer to draw
 * into. A lab that renders into its own framebuffer (a shadow pass) calls {@link #bindTarget} to come back.
 *
 * @param framebuffer the target framebuffer object: the window's default one in a demo, the harness's
 *                    offscreen FBO in a snapshot
 * @param timeSeconds seconds since the demo started; always 0 in a snapshot, so snapshots are repeatable
 */
public record Frame(int width, int height, int framebuffer, double timeSeconds, long frameNumber) {

    /** Binds the target framebuffer and sets the viewport to cover it. */
    public void bindTarget(GL3 gl) {
        gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer);
        gl.glViewport(0, 0, width, height);
    }

    public float aspect() {
        return width / (float) height;
    }
}
