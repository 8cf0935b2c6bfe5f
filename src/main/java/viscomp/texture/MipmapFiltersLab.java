package viscomp.texture;

import static com.jogamp.opengl.GL.*;

import com.jogamp.common.nio.Buffers;
import com.jogamp.math.Matrix4f;
import com.jogamp.math.Vec3f;
import com.jogamp.opengl.GL3;

import java.io.File;
import java.nio.ByteBuffer;
import java.util.List;

import viscomp.gl.Counters;
import viscomp.gl.Frame;
import viscomp.gl.GlLab;
import viscomp.gl.LabKey;
import viscomp.gl.LabMode;
import viscomp.gl.Shaders;
import viscomp.gl.VertexArray;
import viscomp.sampling.MagFilter;
import viscomp.sampling.MinFilter;
import viscomp.sampling.MipPyramid;

/**
 * The slides "Alias Effects", "MIP Mapping" and "Texture Filtering": a textured ground plane receding
 * to the horizon, where each pixel covers many texels (minification) and point sampling aliases. The
 * modes set {@code GL_TEXTURE_MIN_FILTER} to each of the six filters, {@code GL_TEXTURE_MAG_FILTER} to
 * GL_NEAREST or GL_LINEAR on a close-up, and anisotropic filtering at 2, 4, 8 and 16 where
 * GL_EXT_texture_filter_anisotropic exists. The MIP levels come from {@code glGenerateMipmap}, made
 * only when a filter first needs them; two false-colour modes show which level each pixel reads.
 */
public final class MipmapFiltersLab extends GlLab<MipmapFiltersLab.Mode> {

    /** Where the camera is: looking along the plane to the horizon (minification) or down at a few texels (magnification). */
    public enum View {
        HORIZON, CLOSE_UP
    }

    public enum Mode implements LabMode {
        NEAREST(MinFilter.NEAREST, MagFilter.LINEAR, 1, View.HORIZON, false,
                "GL_NEAREST: one texel per pixel, picked from hundreds; the far plane is noise (aliasing)"), LINEAR(MinFilter.LINEAR,
                        MagFilter.LINEAR, 1, View.HORIZON, false,
                        "GL_LINEAR: four texels per pixel from level 0; still aliases where a pixel covers many"), NEAREST_MIPMAP_NEAREST(
                                MinFilter.NEAREST_MIPMAP_NEAREST, MagFilter.LINEAR, 1, View.HORIZON, false,
                                "GL_NEAREST_MIPMAP_NEAREST: the nearest texel of the level that fits the pixel"), LINEAR_MIPMAP_NEAREST(
                                        MinFilter.LINEAR_MIPMAP_NEAREST, MagFilter.LINEAR, 1, View.HORIZON, false,
                                        "GL_LINEAR_MIPMAP_NEAREST: bilinear within the level that fits; bands where the level steps"), NEAREST_MIPMAP_LINEAR(
                                                MinFilter.NEAREST_MIPMAP_LINEAR, MagFilter.LINEAR, 1, View.HORIZON, false,
                                                "GL_NEAREST_MIPMAP_LINEAR: nearest texel of the two levels around the fit, blended"), LINEAR_MIPMAP_LINEAR(
                                                        MinFilter.LINEAR_MIPMAP_LINEAR, MagFilter.LINEAR, 1, View.HORIZON, false,
                                                        "GL_LINEAR_MIPMAP_LINEAR (trilinear): bilinear in two levels, blended; smooth but blurred far away"), MAG_NEAREST(
                                                                MinFilter.LINEAR_MIPMAP_LINEAR, MagFilter.NEAREST, 1, View.CLOSE_UP, false,
                                                                "close-up, GL_TEXTURE_MAG_FILTER GL_NEAREST: each texel a square block"), MAG_LINEAR(
                                                                        MinFilter.LINEAR_MIPMAP_LINEAR, MagFilter.LINEAR, 1, View.CLOSE_UP,
                                                                        false,
                                                                        "close-up, GL_TEXTURE_MAG_FILTER GL_LINEAR: texels blended, blurry but not blocky"), ANISOTROPIC_2X(
                                                                                MinFilter.LINEAR_MIPMAP_LINEAR, MagFilter.LINEAR, 2,
                                                                                View.HORIZON, false,
                                                                                "trilinear with GL_TEXTURE_MAX_ANISOTROPY 2 (GL_EXT_texture_filter_anisotropic)"), ANISOTROPIC_4X(
                                                                                        MinFilter.LINEAR_MIPMAP_LINEAR, MagFilter.LINEAR, 4,
                                                                                        View.HORIZON, false,
                                                                                        "trilinear with anisotropy 4: more samples along the pixel's long footprint"), ANISOTROPIC_8X(
                                                                                                MinFilter.LINEAR_MIPMAP_LINEAR,
                                                                                                MagFilter.LINEAR, 8, View.HORIZON, false,
                                                                                                "trilinear with anisotropy 8"), ANISOTROPIC_16X(
                                                                                                        MinFilter.LINEAR_MIPMAP_LINEAR,
                                                                                                        MagFilter.LINEAR, 16, View.HORIZON,
                                                                                                        false,
                                                                                                        "trilinear with anisotropy 16: sharp towards the horizon without the aliasing"), MIP_LEVELS(
                                                                                                                MinFilter.LINEAR_MIPMAP_NEAREST,
                                                                                                                MagFilter.LINEAR, 1,
                                                                                                                View.HORIZON, true,
                                                                                                                "false colour: the MIP level read (0 red, 1 orange, 2 yellow, 3 green, 4 cyan, 5 blue, 6 violet, ...)"), MIP_LEVELS_ANISOTROPIC_16X(
                                                                                                                        MinFilter.LINEAR_MIPMAP_NEAREST,
                                                                                                                        MagFilter.LINEAR,
                                                                                                                        16, View.HORIZON,
                                                                                                                        true,
                                                                                                                        "false colour with anisotropy 16: finer levels reach further towards the horizon");

        /** The slide's filters, by their GL names: the minification filter, and the magnification one (nearest texel or four blended). */
        public final MinFilter min;
        public final MagFilter mag;
        /** GL_TEXTURE_MAX_ANISOTROPY_EXT asked for (1 = isotropic). */
        public final int anisotropy;
        public final View view;
        /** Whether the plane shows the false-colour pyramid instead of the image. */
        public final boolean falseColour;
        private final String description;

        Mode(MinFilter min, MagFilter mag, int anisotropy, View view, boolean falseColour, String description) {
            this.min = min;
            this.mag = mag;
            this.anisotropy = anisotropy;
            this.view = view;
            this.falseColour = falseColour;
            this.description = description;
        }

        @Override
        public String description() {
            return description;
        }
    }

    /** The false colour of each MIP level, 0xRRGGBB; levels past the end take the last. */
    public static final int[] LEVEL_COLOURS = {
            0xff0000, 0xff8000, 0xffff00, 0x00c000, 0x00ffff, 0x0040ff, 0x8000ff, 0xff00ff, 0xffffff, 0x808080, 0x000000,
    };

    /** World units one repeat of the texture covers on the ground. */
    public static final float TILE = 4.0f;
    /** Texture repeats the demo's camera slides forward per second (0 in snapshots: time is 0 there). */
    private static final float SLIDE_SPEED = 0.25f;
    /** The texture coordinates the close-up looks down at (where mortar lines of the brick image meet). */
    private static final float CLOSE_UP_S = 0.5f, CLOSE_UP_T = 0.5f;
    private static final float PLANE_HALF_WIDTH = 500;
    private static final float PLANE_LENGTH = 1000;

    private File textureFile = TextureFiles.file(DemoTextures.BRICKS_GREY);
    private int program;
    private int texture;
    private int falseColourTexture;
    private int textureWidth;
    private int textureHeight;
    private boolean mipmapsGenerated;
    private float maxAnisotropy = 1; // 1 = the extension is missing
    private Mode filtersInTexture;
    private Mode filtersInFalseColour;
    private VertexArray ground;
    private boolean sliding = true;

    public MipmapFiltersLab() {
        super("mipmap-filters", Mode.class,
                "Aliasing and MIP mapping: GL_TEXTURE_MIN_FILTER / _MAG_FILTER on a plane to the horizon, "
                        + "anisotropy, MIP levels in false colour");
        acceptTextureFile(file -> textureFile = TextureFiles.requireReadable(file));
    }

    @Override
    public List<LabKey> keys() {
        return List.of(new LabKey('m', "stop or start the camera sliding forward (aliasing shimmers when it moves)",
                () -> sliding = !sliding));
    }

    @Override
    protected void initProgram(GL3 gl) {
        program = Shaders.loadProgram(gl, "mipmap-filters", "ground");
    }

    @Override
    protected void initTextures(GL3 gl) {
        // Step 1: the texture object with level 0 only; the levels above are made when a filter needs them.
        TextureImage image = TextureImage.readBottomRowFirst(textureFile);
        texture = TextureObjects.create(gl, image);
        counters.increment(Counters.TEXTURE_UPLOADS);
        textureWidth = image.width();
        textureHeight = image.height();
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);

        if (gl.isExtensionAvailable("GL_EXT_texture_filter_anisotropic")) {
            float[] max = new float[1];
            gl.glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, max, 0);
            maxAnisotropy = Math.max(1, max[0]);
        }
    }

    /** Step 2: how the bound texture is filtered for this mode. */
    private void applyFilters(GL3 gl, Mode mode, boolean levelsExist) {
        if (mode.min.usesMipmaps() && !levelsExist) {
            // Without its levels the texture is incomplete and samples black: say why instead.
            // (Only a skeleton whose step 3 is not written yet gets here, hence "not done yet".)
            throw new UnsupportedOperationException("Lab 4 (mipmap-filters) step 3: GL_" + mode.min
                    + " reads MIP levels, but the texture has none yet (glGenerateMipmap)");
        }
        if (maxAnisotropy > 1) {
            // 1 switches anisotropic filtering off again; more than the driver's maximum is an error.
            gl.glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, Math.min(mode.anisotropy, maxAnisotropy));
        }
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Lab 4 (mipmap-filters) step 2: set GL_TEXTURE_MIN_FILTER and GL_TEXTURE_MAG_FILTER from mode.min and mode.mag");
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mode.min.glEnum());
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mode.mag.glEnum());
        // END SOLUTION
    }

    /** Step 3: the MIP pyramid of the image, made by the driver, once, and only when a filter reads it. */
    private void generateMipmapsIfNeeded(GL3 gl, Mode mode) {
        // BEGIN SOLUTION
        // STUB: // Lab 4 (mipmap-filters) step 3: a *_MIPMAP_* filter reads levels 1, 2, ...: make them with glGenerateMipmap, once, when first needed
        if (mode.min.usesMipmaps() && !mipmapsGenerated) {
            gl.glGenerateMipmap(GL_TEXTURE_2D);
            counters.increment(Counters.MIP_GENERATIONS);
            mipmapsGenerated = true;
        }
        // END SOLUTION
    }

    /**
     * A texture of the image's size whose every MIP level is one flat colour ({@link #LEVEL_COLOURS}),
     * given level by level with glTexImage2D: the colour on screen names the level the sampler read.
     */
    private void createFalseColourPyramid(GL3 gl) {
        int[] ids = new int[1];
        gl.glGenTextures(1, ids, 0);
        falseColourTexture = ids[0];
        gl.glBindTexture(GL_TEXTURE_2D, falseColourTexture);
        int levels = MipPyramid.levelCount(textureWidth, textureHeight);
        for (int level = 0; level < levels; level++) {
            int w = MipPyramid.levelSize(textureWidth, level), h = MipPyramid.levelSize(textureHeight, level);
            int rgb = LEVEL_COLOURS[Math.min(level, LEVEL_COLOURS.length - 1)];
            ByteBuffer texels = Buffers.newDirectByteBuffer(w * h * 4);
            for (int i = 0; i < w * h; i++) {
                texels.put((byte) (rgb >> 16)).put((byte) (rgb >> 8)).put((byte) rgb).put((byte) 255);
            }
            texels.flip();
            gl.glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        }
        counters.increment(Counters.TEXTURE_UPLOADS);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    }

    @Override
    protected void initBuffers(GL3 gl) {
        // The ground: y = 0, from just behind the camera to far beyond the horizon; one texture repeat per TILE.
        float w = PLANE_HALF_WIDTH, near = 2, far = -PLANE_LENGTH;
        float[] position = {-w, 0, near, 1, w, 0, near, 1, w, 0, far, 1, -w, 0, far, 1};
        float[] texCoord = {-w / TILE, -near / TILE, w / TILE, -near / TILE, w / TILE, -far / TILE, -w / TILE, -far / TILE};
        ground = VertexArray.of(4)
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
        Mode mode = mode();
        gl.glClearColor(0.62f, 0.72f, 0.85f, 1); // sky
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glUseProgram(program);
        gl.glActiveTexture(GL_TEXTURE0);

        // Parameters change only when the mode does; each texture object keeps its own.
        if (mode.falseColour) {
            if (falseColourTexture == 0) createFalseColourPyramid(gl);
            gl.glBindTexture(GL_TEXTURE_2D, falseColourTexture);
            if (filtersInFalseColour != mode) applyFilters(gl, mode, true);
            filtersInFalseColour = mode;
        } else {
            gl.glBindTexture(GL_TEXTURE_2D, texture);
            generateMipmapsIfNeeded(gl, mode);
            if (filtersInTexture != mode) applyFilters(gl, mode, mipmapsGenerated);
            filtersInTexture = mode;
        }

        float slide = sliding ? (float) (SLIDE_SPEED * frame.timeSeconds()) : 0;
        float[] m = new float[16];
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "ModelView"), 1, false, view(mode.view).get(m), 0);
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "Projection"), 1, false,
                new Matrix4f().setToPerspective((float) Math.toRadians(50), frame.aspect(), 0.01f, 2 * PLANE_LENGTH).get(m), 0);
        gl.glUniform2f(gl.glGetUniformLocation(program, "uvOffset"), 0, mode.view == View.HORIZON ? slide : 0);
        ground.draw(gl, GL_TRIANGLE_FAN);
        counters.increment(Counters.DRAW_CALLS);
    }

    private Matrix4f view(View view) {
        Matrix4f tmp = new Matrix4f();
        if (view == View.CLOSE_UP) {
            // Straight down from low enough that about 32 texels span the view's height: each texel many pixels.
            float texel = TILE / textureHeight;
            float height = 16 * texel / (float) Math.tan(Math.toRadians(25));
            float x = CLOSE_UP_S * TILE, z = -CLOSE_UP_T * TILE;
            return new Matrix4f().setToLookAt(new Vec3f(x, height, z), new Vec3f(x, 0, z), new Vec3f(0, 0, -1), tmp);
        }
        // Eye 1 unit above the ground, looking 10 degrees down: the horizon a third of the way from the top.
        return new Matrix4f().setToLookAt(new Vec3f(0, 1, 0), new Vec3f(0, 1 - (float) Math.tan(Math.toRadians(10)), -1),
                new Vec3f(0, 1, 0), tmp);
    }

    @Override
    protected void release(GL3 gl) {
        TextureObjects.delete(gl, texture);
        TextureObjects.delete(gl, falseColourTexture);
        texture = falseColourTexture = 0;
        if (ground != null) ground.delete(gl);
        ground = null;
        gl.glDeleteProgram(program);
    }

    // ---- for tests and the lab sheet ----------------------------------------------------------------

    /** The image's texture object (0 outside init..dispose). */
    public int texture() {
        return texture;
    }

    /** The driver's GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT after init; 1 when the extension is missing. */
    public float maxAnisotropy() {
        return maxAnisotropy;
    }
}
