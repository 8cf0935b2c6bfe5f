package viscomp.texture;

import static com.jogamp.opengl.GL.*;

import com.jogamp.math.Matrix4f;
import com.jogamp.math.Vec3f;
import com.jogamp.math.Vec4f;
import com.jogamp.opengl.GL3;

import java.io.File;
import java.util.List;

import viscomp.gl.Counters;
import viscomp.gl.Frame;
import viscomp.gl.GlLab;
import viscomp.gl.LabKey;
import viscomp.gl.LabMode;
import viscomp.gl.Shaders;
import viscomp.gl.GeneratedMesh;
import viscomp.gl.Mesh;

/**
 * The slide "Generalising Texture Mapping": so far the texture is a label (a colour for each pixel); it
 * can instead adjust the material properties used in the illumination, for all light terms or only some
 * of them. A globe (the earth's day texture on a sphere) under a point light, lit per pixel with Phong's
 * model; the modes show the material alone, the texture as label, and the texture as the diffuse, the
 * ambient and diffuse, or every reflection coefficient. A curved object, because the terms differ where
 * the light falls differently: the night side shows only the ambient term (grey material or the dim
 * earth), the lit side the diffuse, the highlight the specular (a flat panel, lit almost evenly, showed
 * the first two modes 2% apart).
 */
public final class TextureAsMaterialLab extends GlLab<TextureAsMaterialLab.Mode> {

    public enum Mode implements LabMode {
        MATERIAL(false, false, false, false, "Material: Phong with a grey material, no texture"), TEXTURE_AS_LABEL(true, false, false,
                false, "Texture as label: C = Ct, the light plays no part"), TEXTURE_AS_DIFFUSE(false, false, true, false,
                        "Texture as material, diffuse term only: kd = Ct; ka, ks the material's"), TEXTURE_AS_AMBIENT_AND_DIFFUSE(false,
                                true, true, false,
                                "Texture as material: ka = kd = Ct, the highlight stays the light's colour"), TEXTURE_IN_EVERY_TERM(false,
                                        true, true, true,
                                        "Texture in every term: ka = kd = ks = Ct, the highlight takes the texture's colour too");

        public final boolean label;
        public final boolean ambient;
        public final boolean diffuse;
        public final boolean specular;
        private final String description;

        Mode(boolean label, boolean ambient, boolean diffuse, boolean specular, String description) {
            this.label = label;
            this.ambient = ambient;
            this.diffuse = diffuse;
            this.specular = specular;
            this.description = description;
        }

        @Override
        public String description() {
            return description;
        }
    }

    // The light and the untextured material (RGB). Peak ambient + diffuse stays below 1 off the highlight,
    // so the terms add up without clamping and a test can take them apart.
    static final float[] AMBIENT_LIGHT = {0.25f, 0.25f, 0.25f};
    static final float[] LIGHT_COLOUR = {0.8f, 0.8f, 0.8f};
    static final float[] MATERIAL_AMBIENT = {0.6f, 0.6f, 0.6f};
    static final float[] MATERIAL_DIFFUSE = {0.6f, 0.6f, 0.6f};
    static final float[] MATERIAL_SPECULAR = {0.5f, 0.5f, 0.5f};
    static final float SHININESS = 24;

    /** Where the point light circles the globe (world space; the globe's centre is the origin, its radius 1). */
    private static final float LIGHT_RADIUS = 3f, LIGHT_HEIGHT = 1.6f;

    private File textureFile = TextureFiles.file("earth_day.jpg");
    private int program;
    private int texture;
    private Mesh globe;
    private boolean lightMoving = true;

    public TextureAsMaterialLab() {
        super("texture-as-material", Mode.class,
                "Generalising texture mapping: texture as label versus as material (ka, kd, ks of per-pixel Phong)");
        acceptTextureFile(file -> textureFile = TextureFiles.requireReadable(file));
    }

    @Override
    public List<LabKey> keys() {
        return List.of(new LabKey('l', "stop or start the light circling the globe", () -> lightMoving = !lightMoving));
    }

    @Override
    protected void initProgram(GL3 gl) {
        program = Shaders.loadProgram(gl, "texture-as-material", "phong");
    }

    @Override
    protected void initTextures(GL3 gl) {
        texture = TextureObjects.create(gl, TextureImage.readBottomRowFirst(textureFile));
        counters.increment(Counters.TEXTURE_UPLOADS);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        gl.glGenerateMipmap(GL_TEXTURE_2D); // Lab 4: the globe shows the image smaller than its size
        counters.increment(Counters.MIP_GENERATIONS);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    }

    @Override
    protected void initBuffers(GL3 gl) {
        // A unit sphere, the texture once around it (its seam at the back), fine enough that its outline is round.
        globe = Mesh.upload(gl, GeneratedMesh.sphere(96, 48, 1, GeneratedMesh.UvLayout.WRAP), counters);
    }

    @Override
    protected void initUniforms(GL3 gl) {
        gl.glUseProgram(program);
        gl.glUniform1i(gl.glGetUniformLocation(program, "tex"), 0);
        gl.glUniform3fv(gl.glGetUniformLocation(program, "ambientLight"), 1, AMBIENT_LIGHT, 0);
        gl.glUniform3fv(gl.glGetUniformLocation(program, "lightColour"), 1, LIGHT_COLOUR, 0);
        gl.glUniform3fv(gl.glGetUniformLocation(program, "materialAmbient"), 1, MATERIAL_AMBIENT, 0);
        gl.glUniform3fv(gl.glGetUniformLocation(program, "materialDiffuse"), 1, MATERIAL_DIFFUSE, 0);
        gl.glUniform3fv(gl.glGetUniformLocation(program, "materialSpecular"), 1, MATERIAL_SPECULAR, 0);
        gl.glUniform1f(gl.glGetUniformLocation(program, "shininess"), SHININESS);
    }

    @Override
    protected void render(GL3 gl, Frame frame) {
        Mode mode = mode();
        gl.glClearColor(0.1f, 0.1f, 0.12f, 1);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glUseProgram(program);
        gl.glActiveTexture(GL_TEXTURE0);
        gl.glBindTexture(GL_TEXTURE_2D, texture);

        Matrix4f tmp = new Matrix4f();
        Matrix4f view = new Matrix4f().setToLookAt(new Vec3f(0, 0, 3.4f), new Vec3f(0, 0, 0), new Vec3f(0, 1, 0), tmp);
        Matrix4f model = new Matrix4f().setToRotationAxis((float) Math.toRadians(20), 1, 0, 0); // the north a little towards us
        Matrix4f modelView = new Matrix4f(view).mul(model);
        float angle = (float) Math.toRadians(40 + (lightMoving ? 45 * frame.timeSeconds() : 0));
        Vec4f light = view.mulVec4f(new Vec4f(LIGHT_RADIUS * (float) Math.cos(angle), LIGHT_HEIGHT,
                LIGHT_RADIUS * (float) Math.sin(angle), 1), new Vec4f());

        float[] m = new float[16];
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "ModelView"), 1, false, modelView.get(m), 0);
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "Projection"), 1, false,
                new Matrix4f().setToPerspective((float) Math.toRadians(40), frame.aspect(), 0.1f, 20f).get(m), 0);
        gl.glUniform3f(gl.glGetUniformLocation(program, "lightPosition"), light.x(), light.y(), light.z());

        // Which of the reflection coefficients the texture supplies: the lab's one variable.
        gl.glUniform1i(gl.glGetUniformLocation(program, "textureAsLabel"), mode.label ? 1 : 0);
        gl.glUniform1i(gl.glGetUniformLocation(program, "textureInAmbient"), mode.ambient ? 1 : 0);
        gl.glUniform1i(gl.glGetUniformLocation(program, "textureInDiffuse"), mode.diffuse ? 1 : 0);
        gl.glUniform1i(gl.glGetUniformLocation(program, "textureInSpecular"), mode.specular ? 1 : 0);
        gl.glEnable(GL_DEPTH_TEST);
        gl.glEnable(GL_CULL_FACE);
        globe.draw(gl);
        counters.increment(Counters.DRAW_CALLS);
        gl.glDisable(GL_CULL_FACE);
        gl.glDisable(GL_DEPTH_TEST);

    }

    @Override
    protected void release(GL3 gl) {
        TextureObjects.delete(gl, texture);
        texture = 0;
        if (globe != null) globe.dispose(gl);
        globe = null;

        gl.glDeleteProgram(program);
    }
}
