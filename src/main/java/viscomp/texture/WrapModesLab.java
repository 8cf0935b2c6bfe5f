package viscomp.texture;

import static com.jogamp.opengl.GL.*;

import com.jogamp.math.Matrix4f;
import com.jogamp.opengl.GL3;

import java.io.File;
import java.util.List;

import viscomp.gl.Counters;
import viscomp.gl.Frame;
import viscomp.gl.GlLab;
import viscomp.gl.LabKey;
import viscomp.gl.Letterbox;
import viscomp.gl.LabMode;
import viscomp.gl.Shaders;
import viscomp.gl.VertexArray;
import viscomp.sampling.WrapMode;

/**
 * The slide "Wrapping Modes": a quad whose texture coordinates run from -1 to 2, so the texture's own
 * square [0, 1] x [0, 1] sits in the middle and the wrap mode decides the eight squares around it.
 * Each axis has its own parameter, set as the slide does:
 * {@code glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)} and
 * {@code glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)}.
 */
public final class WrapModesLab extends GlLab<WrapModesLab.Mode> {

    public enum Mode implements LabMode {
        REPEAT(WrapMode.REPEAT, WrapMode.REPEAT,
                "GL_REPEAT in s and t: the texture tiles (s and s + 1 show the same texel)"), MIRRORED_REPEAT(WrapMode.MIRRORED_REPEAT,
                        WrapMode.MIRRORED_REPEAT,
                        "GL_MIRRORED_REPEAT in s and t: every other tile is mirrored"), CLAMP_TO_EDGE(WrapMode.CLAMP_TO_EDGE,
                                WrapMode.CLAMP_TO_EDGE,
                                "GL_CLAMP_TO_EDGE in s and t: the edge texels stretch outwards (the edge stripes become streaks)"), CLAMP_TO_BORDER(
                                        WrapMode.CLAMP_TO_BORDER, WrapMode.CLAMP_TO_BORDER,
                                        "GL_CLAMP_TO_BORDER in s and t: orange border colour outside [0, 1]"), REPEAT_S_CLAMP_TO_EDGE_T(
                                                WrapMode.REPEAT, WrapMode.CLAMP_TO_EDGE,
                                                "the slide's code: GL_REPEAT in s, GL_CLAMP_TO_EDGE in t");

        /** The wrap mode of each axis (the slide's wrapping parameters, by their GL names): S across, T up. */
        public final WrapMode s;
        public final WrapMode t;
        private final String description;

        Mode(WrapMode s, WrapMode t, String description) {
            this.s = s;
            this.t = t;
            this.description = description;
        }

        @Override
        public String description() {
            return description;
        }
    }

    /** Counter: how often the wrap parameters were set (at init, then only when the mode changes). */
    public static final String WRAP_PARAMETER_SETS = "wrapParameterSets";

    /** The border colour of GL_CLAMP_TO_BORDER (RGBA): orange, unlike any texel of the card. */
    public static final float[] BORDER_COLOUR = {1.0f, 0.5f, 0.0f, 1.0f};

    // A card made for the wrap modes (DemoTextures.wrapCard): stripes across its edge, which GL_CLAMP_TO_EDGE
    // stretches into streaks, and an "F" with the s and t axes, which a mirrored copy shows backwards.
    private File textureFile = TextureFiles.file(DemoTextures.WRAP_CARD);
    private int program;
    private int texture;
    private VertexArray quad;
    private float aspect = 1;
    private Mode wrapInTexture;
    private boolean showUnitSquare = true;

    public WrapModesLab() {
        super("wrap-modes", Mode.class,
                "Wrapping modes: GL_TEXTURE_WRAP_S and _T set apart, texture coordinates from -1 to 2");
        acceptTextureFile(file -> textureFile = TextureFiles.requireReadable(file));
    }

    @Override
    public List<LabKey> keys() {
        return List.of(new LabKey('u', "show or hide the lines s = 0, 1 and t = 0, 1 (the unit square)",
                () -> showUnitSquare = !showUnitSquare));
    }

    /** Draws the lines s = 0, 1 and t = 0, 1 over the texture (on by default; tests comparing texels turn it off). */
    public void setShowUnitSquare(boolean show) {
        showUnitSquare = show;
    }

    @Override
    protected void initProgram(GL3 gl) {
        program = Shaders.loadProgram(gl, "wrap-modes", "quad");
    }

    @Override
    protected void initTextures(GL3 gl) {
        // Step 0 and 1 as in Lab 2, rows bottom first: t = 0 is the image's bottom row, so t grows upwards on screen.
        TextureImage image = TextureImage.readBottomRowFirst(textureFile);
        texture = TextureObjects.create(gl, image);
        counters.increment(Counters.TEXTURE_UPLOADS);
        aspect = image.width() / (float) image.height();

        // MIP maps (Lab 4), so a large image drawn at a third of the window does not sparkle.
        gl.glGenerateMipmap(GL_TEXTURE_2D);
        counters.increment(Counters.MIP_GENERATIONS);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

        // Step 2: indicate what happens outside [0, 1], per axis.
        applyWrap(gl, mode());
    }

    /** Sets the wrap parameters of the bound texture for this mode. */
    private void applyWrap(GL3 gl, Mode mode) {
        counters.increment(WRAP_PARAMETER_SETS);
        wrapInTexture = mode;
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Lab 3 (wrap-modes) step 2: set GL_TEXTURE_WRAP_S and GL_TEXTURE_WRAP_T from mode.s and mode.t, and the border colour");
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, mode.s.glEnum());
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, mode.t.glEnum());
        gl.glTexParameterfv(GL_TEXTURE_2D, GL3.GL_TEXTURE_BORDER_COLOR, BORDER_COLOUR, 0);
        // END SOLUTION
    }

    @Override
    protected void initBuffers(GL3 gl) {
        // Step 1: the quad has the image's aspect ratio, so every tile is the image undistorted.
        // Corners bottom-left, bottom-right, top-right, top-left.
        float a = aspect;
        float[] position = {-a, -1, 0, 1, a, -1, 0, 1, a, 1, 0, 1, -a, 1, 0, 1};
        // BEGIN SOLUTION
        // STUB: float[] texCoord = {0, 0, 1, 0, 1, 1, 0, 1}; // Lab 3 (wrap-modes) step 1: let s and t run from -1 to 2
        float[] texCoord = {-1, -1, 2, -1, 2, 2, -1, 2};
        // END SOLUTION
        quad = VertexArray.of(4)
                .attribute("vPosition", 4, position)
                .attribute("vTexCoord", 2, texCoord)
                .build(gl, program);
    }

    @Override
    protected void initUniforms(GL3 gl) {
        gl.glUseProgram(program);
        gl.glUniform1i(gl.glGetUniformLocation(program, "tex"), 0);
    }

    @Override
    protected void render(GL3 gl, Frame frame) {
        gl.glClearColor(0.1f, 0.1f, 0.12f, 1);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glUseProgram(program);
        gl.glActiveTexture(GL_TEXTURE0);
        gl.glBindTexture(GL_TEXTURE_2D, texture);
        if (mode() != wrapInTexture) applyWrap(gl, mode()); // texture parameters change only with the mode

        float[] m = new float[16];
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "ModelView"), 1, false, new Matrix4f().get(m), 0);
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "Projection"), 1, false, Letterbox.projection(aspect, frame).get(m), 0);
        gl.glUniform1i(gl.glGetUniformLocation(program, "showUnitSquare"), showUnitSquare ? 1 : 0);
        quad.draw(gl, GL_TRIANGLE_FAN);
        counters.increment(Counters.DRAW_CALLS);
    }

    @Override
    protected void release(GL3 gl) {
        TextureObjects.delete(gl, texture);
        texture = 0;
        if (quad != null) quad.delete(gl);
        quad = null;
        gl.glDeleteProgram(program);
    }
}
