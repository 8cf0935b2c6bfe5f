package viscomp.gl;

/** One way a lab can show its technique (an enum constant per lab), named in kebab-case on the command line. */
public interface LabMode {
    /** The command-line name, e.g. {@code clamp-to-edge}. */
    String id();

    /** One line for the window title and the {@code labs} table. */
    String description();

    /** Turns an enum constant name such as {@code CLAMP_TO_EDGE} into {@code clamp-to-edge}. */
    static String kebab(String enumName) {
        return enumName.toLowerCase(java.util.Locale.ROOT).replace('_', '-');
    }
}
