package viscomp.gl;

import com.jogamp.opengl.GL;

/** An OpenGL error flag ({@code glGetError}) raised during a named lab step. */
public final class GlError extends RuntimeException {
    private final int code;

    public GlError(String step, int code) {
        super("OpenGL error " + name(code) + " (0x" + Integer.toHexString(code) + ") after " + step);
        this.code = code;
    }

    public int code() {
        return code;
    }

    public static String name(int code) {
        return switch (code) {
            case GL.GL_INVALID_ENUM -> "GL_INVALID_ENUM";
            case GL.GL_INVALID_VALUE -> "GL_INVALID_VALUE";
            case GL.GL_INVALID_OPERATION -> "GL_INVALID_OPERATION";
            case GL.GL_INVALID_FRAMEBUFFER_OPERATION -> "GL_INVALID_FRAMEBUFFER_OPERATION";
            case GL.GL_OUT_OF_MEMORY -> "GL_OUT_OF_MEMORY";
            default -> "GL error";
        };
    }
}
