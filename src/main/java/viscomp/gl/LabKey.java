package viscomp.gl;

/**
 * A key a lab adds to the common ones (Space/arrows/1-9/P/H/Esc): for example bias up and down.
 * The action runs on the GL thread with the context current, between frames.
 */
public record LabKey(char key, String description, Runnable action) {
    @Override
    public String toString() {
        return key + " = " + description;
    }
}
