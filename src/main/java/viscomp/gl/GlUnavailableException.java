package viscomp.gl;

/** No OpenGL context can be made here: no X display, or no core profile. */
public final class GlUnavailableException extends RuntimeException {
    public GlUnavailableException(String message, Throwable cause) {
        super(message, cause);
    }
}
