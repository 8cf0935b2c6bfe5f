package viscomp.gl;

import viscomp.BadInputException;

/**
 * A shader that does not compile or a program that does not link. The message names the shader's
 * file, the first line the driver complains about, and carries the driver's whole log.
 */
public final class ShaderException extends BadInputException {
    private final String log;

    public ShaderException(String file, int line, String what, String log) {
        super(file, line, what + ":\n" + log.strip());
        this.log = log;
    }

    /** The driver's info log, verbatim. */
    public String log() {
        return log;
    }
}
