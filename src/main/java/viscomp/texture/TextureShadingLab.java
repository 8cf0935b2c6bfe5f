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
import viscomp.gl.LabMode;
import viscomp.gl.Letterbox;
import viscomp.gl.Shaders;
import viscomp.gl.VertexArray;

/**
 * The slide "Shading and Texture Interaction": old OpenGL's {@code glTexEnvf(GL_TEXTURE_ENV,
 * GL_TEXTURE_ENV_MODE, mode)} with GL_REPLACE, GL_BLEND ({@code C = Cf(1 - Ct) + Cc Ct}) and GL_MODULATE
 * ({@code C = Cf Ct}), written in the fragment shader as the shader version of OpenGL must. Cf is the
 * pixel colour (the vertex colours red, green, blue and white, interpolated), Ct the texture colour and
 * Cc a constant colour.
 */
public final class TextureShadingLab extends GlLab<TextureShadingLab.Mode> {

    public enum Mode implements LabMode {
        VERTEX_COLOUR(0, "no texture: the pixel colour Cf alone (red, green, blue and white corners)"), REPLACE(1,
                "GL_REPLACE: C = Ct, the texture replaces the pixel colour"), BLEND(2,
                        "GL_BLEND: C = Cf (1 - Ct) + Cc Ct, dark texels show Cf, bright ones the constant colour Cc"), MODULATE(3,
                                "GL_MODULATE (the default): C = Cf Ct, the texture darkens the pixel colour");

        /** The value of the fragment shader's {@code envMode} for this mode. */
        public final int shaderValue;
        private final String description;

        Mode(int shaderValue, String description) {
            this.shaderValue = shaderValue;
            this.description = description;
        }

        @Override
        public String description() {
            return description;
        }
    }

    /** The constant colours Cc of GL_BLEND the C key steps through (RGBA); the first is the default. */
    public static final float[][] CONSTANT_COLOURS = {
            {1.0f, 0.8f, 0.2f, 1}, // warm yellow
            {0.2f, 0.9f, 1.0f, 1}, // cyan
            {1.0f, 1.0f, 1.0f, 1}, // white
    };
    private static final String[] CONSTANT_COLOUR_NAMES = {"yellow", "cyan", "white"};

    /** The pixel colour Cf at the corners bottom-left, bottom-right, top-right, top-left (RGB): as in Lab 1. */
    public static final float[] CORNER_COLOURS = TexturedQuadLab.CORNER_COLOURS.clone();

    private File textureFile = TextureFiles.file("brick_gray.png");
    private int program;
    private int texture;
    private float aspect = 1;
    private VertexArray quad;
    private int constantColour;

    public TextureShadingLab() {
        super("texture-shading", Mode.class,
                "Shading and texture interaction: GL_REPLACE, GL_BLEND and GL_MODULATE in the fragment shader");
        acceptTextureFile(file -> textureFile = TextureFiles.requireReadable(file));
    }

    @Override
    public List<LabKey> keys() {
        return List.of(new LabKey('c', "next constant colour Cc of GL_BLEND (yellow, cyan, white)",
                () -> constantColour = (constantColour + 1) % CONSTANT_COLOURS.length));
    }

    @Override
    public List<String> liveParameters() {
        return List.of("GL_BLEND's Cc " + CONSTANT_COLOUR_NAMES[constantColour]);
    }

    /** The constant colour Cc now in use (RGBA). */
    public float[] constantColour() {
        return CONSTANT_COLOURS[constantColour].clone();
    }

    @Override
    protected void initProgram(GL3 gl) {
        program = Shaders.loadProgram(gl, "texture-shading", "quad");
    }

    @Override
    protected void initTextures(GL3 gl) {
        TextureImage image = TextureImage.readBottomRowFirst(textureFile);
        texture = TextureObjects.create(gl, image);
        counters.increment(Counters.TEXTURE_UPLOADS);
        aspect = image.width() / (float) image.height();
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl.glGenerateMipmap(GL_TEXTURE_2D); // Lab 4: a large image drawn small needs its MIP levels
        counters.increment(Counters.MIP_GENERATIONS);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    }

    @Override
    protected void initBuffers(GL3 gl) {
        float a = aspect;
        float[] position = {-a, -1, 0, 1, a, -1, 0, 1, a, 1, 0, 1, -a, 1, 0, 1};
        float[] texCoord = {0, 0, 1, 0, 1, 1, 0, 1}; // rows bottom first: t = 0 is the image's bottom row
        quad = VertexArray.of(4)
                .attribute("vPosition", 4, position)
                .attribute("vColour", 3, CORNER_COLOURS)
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

        // The mode is one uniform: what glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, ...) was in old OpenGL.
        gl.glUniform1i(gl.glGetUniformLocation(program, "envMode"), mode().shaderValue);
        gl.glUniform4fv(gl.glGetUniformLocation(program, "constantColour"), 1, CONSTANT_COLOURS[constantColour], 0);

        float[] m = new float[16];
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "ModelView"), 1, false, new Matrix4f().get(m), 0);
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "Projection"), 1, false, Letterbox.projection(aspect, frame).get(m), 0);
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
