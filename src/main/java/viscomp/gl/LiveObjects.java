package viscomp.gl;

import com.jogamp.opengl.GL3;

/**
 * Counts the GL objects alive in the current context, asking the driver itself ({@code glIsTexture},
 * {@code glIsBuffer}, ...) for every name up to the newest one it hands out. Tests use it to show that a lab's
 * dispose deletes everything its init made; {@code bench soak} to show that thousands of cycles leave nothing.
 *
 * <p>Mesa hands out names in increasing order and does not reuse deleted ones (unless told to, driconf's
 * {@code force_gl_names_reuse}): a context that made and deleted many objects has its live ones far above the
 * first few thousand names (a snapshot cycle of a lab takes one buffer name, one texture name and three program
 * and shader names), so the scan goes up to the newest name, found by making one object of each kind.
 */
public final class LiveObjects {
    private LiveObjects() {}

    /** The scan covers at least names 1 to 4096, even where a driver reuses names (then the newest may be small). */
    public static final int NAME_LIMIT = 4096;

    public record Count(int textures, int buffers, int vertexArrays, int programs, int shaders,
            int framebuffers, int renderbuffers) {
        public int total() {
            return textures + buffers + vertexArrays + programs + shaders + framebuffers + renderbuffers;
        }
    }

    public static Count count(GL3 gl) {
        int tex = 0, buf = 0, vao = 0, prog = 0, sh = 0, fbo = 0, rbo = 0;
        int limit = Math.max(NAME_LIMIT, newestName(gl));
        for (int name = 1; name <= limit; name++) {
            if (gl.glIsTexture(name)) tex++;
            if (gl.glIsBuffer(name)) buf++;
            if (gl.glIsVertexArray(name)) vao++;
            if (gl.glIsProgram(name)) prog++;
            if (gl.glIsShader(name)) sh++;
            if (gl.glIsFramebuffer(name)) fbo++;
            if (gl.glIsRenderbuffer(name)) rbo++;
        }
        GlCheck.drain(gl);
        return new Count(tex, buf, vao, prog, sh, fbo, rbo);
    }

    /**
     * The largest name the driver hands out now, over the kinds counted: one texture, buffer, vertex array,
     * framebuffer, renderbuffer, program and shader made and deleted again. Where names are handed out in
     * increasing order (Mesa), every live object's name is below it.
     */
    public static int newestName(GL3 gl) {
        int newest = Math.max(probe(gl::glGenTextures, gl::glDeleteTextures), probe(gl::glGenBuffers, gl::glDeleteBuffers));
        newest = Math.max(newest, probe(gl::glGenVertexArrays, gl::glDeleteVertexArrays));
        newest = Math.max(newest, probe(gl::glGenFramebuffers, gl::glDeleteFramebuffers));
        newest = Math.max(newest, probe(gl::glGenRenderbuffers, gl::glDeleteRenderbuffers));
        int program = gl.glCreateProgram(), shader = gl.glCreateShader(GL3.GL_VERTEX_SHADER);
        newest = Math.max(newest, Math.max(program, shader));
        gl.glDeleteProgram(program);
        gl.glDeleteShader(shader);
        GlCheck.drain(gl);
        return newest;
    }

    /** {@code glGen*} and {@code glDelete*} of one kind: (count, names, offset). */
    private interface NameCall {
        void call(int count, int[] names, int offset);
    }

    /** The name {@code gen} hands out now, deleted again at once. */
    private static int probe(NameCall gen, NameCall delete) {
        int[] one = new int[1];
        gen.call(1, one, 0);
        delete.call(1, one, 0);
        return one[0];
    }
}
