package viscomp.gl;

/** One way a lab can show its technique (an enum constant per lab), named in kebab-case on the command line. */
public interface LabMode {
    /** The constant's name, e.g. {@code CLAMP_TO_EDGE} (an enum has it already). */
    String name();

    /** The command-line name, e.g. {@code clamp-to-edge}: the enum name in kebab-case. */
    default String id() {
        return kebab(name());
    }

    /** One line for the window title and the {@code labs} table. */
    String description();

    /** Turns an enum constant name such as {@code CLAMP_TO_EDGE} into {@code clamp-to-edge}. */
    static String kebab(String enumName) {
        return enumName.toLowerCase(java.util.Locale.ROOT).replace('_', '-');
    }
}
