package viscomp.gl;

import com.jogamp.opengl.GL3;

import java.io.File;
import java.math.BigDecimal;
import java.math.MathContext;
import java.util.List;
import java.util.Objects;
import java.util.function.Consumer;
import java.util.stream.Collectors;

import viscomp.BadInputException;

/**
 * A lab is its lifecycle (as in jogl-samples): the lab class supplies the steps, the harness supplies
 * the window or the offscreen target. The same lab object runs in a NEWT window ({@link WindowRunner})
 * and offscreen ({@link Snapshots}) without change.
 *
 * <p>The harness calls, in this order: {@link #initProgram}, {@link #initTextures}, {@link #initBuffers},
 * {@link #initVertexArray}, {@link #initUniforms} (the order of the lecture's "Typical Code in Main
 * Program": texture, texture coordinates into buffers, attributes, sampler uniform), then
 * {@link #render} once per frame, then {@link #release}. With error checks on (always in tests and
 * snapshots, with {@code --debug} in demos) {@code glGetError} is checked after every step.
 */
public abstract class GlLab<M extends Enum<M> & LabMode> {
    private final String name;
    private final String technique;
    private final List<M> modes;
    private M mode;
    private boolean errorChecks = true;
    private Consumer<File> textureFileTaker; // what takes --texture's file; null: the lab has no main image to replace
    protected final Counters counters = new Counters();

    /**
     * @param name      the command-line name: the class name without "Lab", in kebab-case
     * @param modeType  the lab's modes: its enum's constants, in the order Space/Right steps through them
     * @param technique one line: the technique and the slide it comes from
     */
    protected GlLab(String name, Class<M> modeType, String technique) {
        this.name = name;
        this.technique = technique;
        modes = List.of(modeType.getEnumConstants());
        if (modes.isEmpty()) throw new IllegalArgumentException(modeType.getName() + " has no constants: a lab needs a mode");
        mode = modes.get(0);
    }

    /** The command-line name: the class name without "Lab", in kebab-case. */
    public final String name() {
        return name;
    }

    /** One line: the technique and the slide it comes from. */
    public final String technique() {
        return technique;
    }

    /** The lab's modes, in the order Space/Right steps through them. Never empty. */
    public final List<M> modes() {
        return modes;
    }

    /** Keys of the lab's own, beside the common ones. */
    public List<LabKey> keys() {
        return List.of();
    }

    /**
     * The values this frame was drawn with that the lecture talks about (what the mode set and the keys changed
     * since), for the demo's caption and title, e.g. "bias 0.04", "PCF on". Called on the GL thread after a frame.
     */
    public List<String> liveParameters() {
        return List.of();
    }

    /** A number as the caption shows it: three significant digits, no trailing zeros (0.02, 12, 0.00533). */
    protected static String decimal(double value) {
        if (value == 0) return "0";
        return new BigDecimal(value).round(new MathContext(3)).stripTrailingZeros().toPlainString();
    }

    // ---- the lifecycle a lab supplies -------------------------------------------------------------

    /** Compile and link the shaders. */
    protected abstract void initProgram(GL3 gl);

    /** Create texture objects and set their parameters. */
    protected void initTextures(GL3 gl) {}

    /** Create buffers and fill them with vertex data. */
    protected void initBuffers(GL3 gl) {}

    /** Describe the vertex attributes (a vertex array object: core profile draws nothing without one). */
    protected void initVertexArray(GL3 gl) {}

    /** Set uniforms that do not change from frame to frame (e.g. the sampler's texture unit). */
    protected void initUniforms(GL3 gl) {}

    /** Draw one frame into {@code frame}'s target (already bound, viewport set). */
    protected abstract void render(GL3 gl, Frame frame);

    /** Delete every GL object this lab made. */
    protected abstract void release(GL3 gl);

    // ---- what the harness calls ---------------------------------------------------------------------

    public final void init(GL3 gl) {
        step(gl, "initProgram", () -> initProgram(gl));
        step(gl, "initTextures", () -> initTextures(gl));
        step(gl, "initBuffers", () -> initBuffers(gl));
        step(gl, "initVertexArray", () -> initVertexArray(gl));
        step(gl, "initUniforms", () -> initUniforms(gl));
    }

    public final void display(GL3 gl, Frame frame) {
        frame.bindTarget(gl);
        step(gl, "render (mode " + mode().id() + ")", () -> render(gl, frame));
    }

    public final void dispose(GL3 gl) {
        step(gl, "release", () -> release(gl));
    }

    private void step(GL3 gl, String name, Runnable body) {
        body.run();
        if (errorChecks) GlCheck.check(gl, name() + " " + name);
    }

    /** Turns {@code glGetError} checks after each step on or off. */
    public void setErrorChecks(boolean on) { errorChecks = on; }

    // ---- modes --------------------------------------------------------------------------------------

    public final M mode() {
        return mode;
    }

    public final void selectMode(M mode) {
        this.mode = Objects.requireNonNull(mode, "mode");
    }

    /** Space/Right ({@code +1}) and Left ({@code -1}) in a demo: wraps around, so Left from the first goes to the last. */
    public final void stepMode(int steps) {
        mode = modes.get(Math.floorMod(modes.indexOf(mode) + steps, modes.size()));
    }

    /** Selects a mode by its kebab-case name; an unknown name is bad input listing the valid ones. */
    public final void selectMode(String id) {
        for (M m : modes) {
            if (m.id().equals(id)) {
                selectMode(m);
                return;
            }
        }
        throw new BadInputException("unknown mode '" + id + "' for lab " + name() + "; expected one of: "
                + modes.stream().map(LabMode::id).collect(Collectors.joining(", ")));
    }

    /** Counters of work done (uploads, MIP generations, passes), for tests and the demo's H key. */
    public final Counters counters() {
        return counters;
    }

    // ---- the main image file, replaceable with --texture -------------------------------------------

    /**
     * A lab whose main image {@code --texture FILE} may replace says so from its constructor, with what takes the
     * file (checking it, and keeping it for {@link #initTextures}).
     */
    protected final void acceptTextureFile(Consumer<File> taker) {
        textureFileTaker = Objects.requireNonNull(taker, "taker");
    }

    /** Whether {@code --texture FILE} replaces this lab's main image. */
    public final boolean acceptsTextureFile() {
        return textureFileTaker != null;
    }

    /** Replaces the lab's main image (before {@link #init}). */
    public final void setTextureFile(File file) {
        if (textureFileTaker == null) {
            throw new BadInputException("lab " + name() + " has no main texture to replace (--texture is not for it)");
        }
        textureFileTaker.accept(file);
    }
}
