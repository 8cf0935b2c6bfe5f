package viscomp.texture;

import static com.jogamp.opengl.GL.*;

import com.jogamp.math.Matrix4f;
import com.jogamp.opengl.GL3;

import java.io.File;
import java.nio.FloatBuffer;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import viscomp.gl.Counters;
import viscomp.gl.Frame;
import viscomp.gl.GlLab;
import viscomp.gl.LabKey;
import viscomp.gl.LabMode;
import viscomp.gl.Shaders;

/**
 * The lecture's core-function path ("Using OpenGL Core functions to apply a texture"): Step 0 read the
 * image into a ByteBuffer, Step 1 glGenTextures / glBindTexture / glTexImage2D, Step 2 glTexParameteri,
 * Step 3 (glEnable(GL_TEXTURE_2D), which core profile no longer has), Step 4 draw.
 *
 * <p>The whole image is minified (2048 texels into a window), where GL_NEAREST and GL_LINEAR look alike; so
 * a loupe in the corner draws the same quad again, magnified around one point (the Sinai, where sand meets
 * the Red Sea), each texel a square of several pixels: there the mode's GL_TEXTURE_MAG_FILTER shows, as
 * blocks or as a blend. The Z key steps its magnification, or hides it.
 */
public final class TextureObjectLab extends GlLab<TextureObjectLab.Mode> {

    public enum Mode implements LabMode {
        LINEAR("GL_LINEAR for minification and magnification: texels blended (smooth in the loupe)"), NEAREST(
                "GL_NEAREST: each pixel takes the one texel its centre falls in (square blocks in the loupe)");

        private final String description;

        Mode(String description) {
            this.description = description;
        }

        @Override
        public String description() {
            return description;
        }
    }

    /** Which of the two row orders Step 0 delivers; the lab draws the image upright with either. */
    public enum RowOrder {
        TOP_ROW_FIRST, BOTTOM_ROW_FIRST
    }

    /** The loupe's magnifications, in pixels a texel, that the Z key steps through; 0 hides the loupe. */
    public static final int[] LOUPE_MAGNIFICATIONS = {8, 16, 4, 0};
    /** The point the loupe magnifies, as fractions of the image from its top-left corner (on the earth: the Sinai). */
    static final float LOUPE_S = 0.595f, LOUPE_FROM_TOP = 0.346f;
    /** The loupe's side as a fraction of the frame's shorter side. */
    private static final float LOUPE_SIZE = 0.45f;
    private static final float[] LOUPE_FRAME_COLOUR = {1, 1, 1};

    private File textureFile = TextureFiles.file("earth_day.jpg");
    private int loupeIndex;
    private RowOrder rowOrder = RowOrder.TOP_ROW_FIRST;
    private final int[] texids = new int[1];
    private final int[] buffers = new int[1];
    private final int[] vertexArrays = new int[1];
    private int program;
    private int texWidth;
    private int texHeight;
    private boolean topRowFirst;
    private Mode filterInTexture;

    public TextureObjectLab() {
        super("texture-object", Mode.class,
                "OpenGL core functions: glGenTextures, glBindTexture, glTexImage2D, glTexParameteri");
        acceptTextureFile(file -> textureFile = TextureFiles.requireReadable(file));
    }

    @Override
    public List<LabKey> keys() {
        return List.of(new LabKey('z', "the loupe: each texel 8, 16 or 4 pixels wide, or no loupe",
                () -> loupeIndex = (loupeIndex + 1) % LOUPE_MAGNIFICATIONS.length));
    }

    /** The loupe's magnification in pixels a texel (one of {@link #LOUPE_MAGNIFICATIONS}); 0 hides it (tests that compare texels do). */
    public void setLoupeMagnification(int pixelsPerTexel) {
        for (int i = 0; i < LOUPE_MAGNIFICATIONS.length; i++) {
            if (LOUPE_MAGNIFICATIONS[i] == pixelsPerTexel) {
                loupeIndex = i;
                return;
            }
        }
        throw new IllegalArgumentException("loupe magnification must be 8, 16, 4 or 0, not " + pixelsPerTexel);
    }

    /** Pixels a texel in the loupe; 0 when the loupe is hidden. */
    public int loupeMagnification() {
        return LOUPE_MAGNIFICATIONS[loupeIndex];
    }

    /** Chooses the row order Step 0 produces (ImageIO's top-first, or OpenGL's bottom-first). */
    public void setRowOrder(RowOrder order) {
        rowOrder = order;
    }

    @Override
    protected void initProgram(GL3 gl) {
        program = Shaders.loadProgram(gl, "texture-object", "quad");
    }

    @Override
    protected void initTextures(GL3 gl) {
        // Step 0: read in texture image
        TextureImage image = rowOrder == RowOrder.TOP_ROW_FIRST
                ? TextureImage.read(textureFile)
                : TextureImage.readBottomRowFirst(textureFile);
        texWidth = image.width();
        texHeight = image.height();
        topRowFirst = image.topRowFirst();

        // Step 1: create a texture object and specify a texture for that object
        try {
            createTextureObject(gl, image);
        } catch (IndexOutOfBoundsException e) {
            throw rowAlignmentTrap(e, image); // JOGL's own words name no GL setting
        }
        counters.increment(Counters.TEXTURE_UPLOADS);

        // Step 2: indicate how the texture is to be applied to each pixel
        applyParameters(gl, mode());

        // Step 3: enable texture mapping. glEnable(GL_TEXTURE_2D) is fixed-function state: in a core
        // profile it is GL_INVALID_ENUM, and the sampler in the fragment shader does the job instead.
    }

    /** Step 1: a texture object named in texids[0], bound, with the image as its level 0 (the slide's example code). */
    private void createTextureObject(GL3 gl, TextureImage image) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Lab 2 (texture-object) step 1: generate a texture object into texids[0], bind it, and give it the image with glTexImage2D");
        gl.glGenTextures(1, texids, 0);
        gl.glBindTexture(GL_TEXTURE_2D, texids[0]);
        // GL assumes each row starts on a 4-byte boundary; our rows are 3 * width bytes, packed.
        gl.glPixelStorei(GL_UNPACK_ALIGNMENT, image.rowBytes() % 4 == 0 ? 4 : 1);
        gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB,
                texWidth, texHeight, 0, GL3.GL_BGR,
                GL_UNSIGNED_BYTE, image.bgr());
        gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4); // back to GL's default for whoever uploads next
        // END SOLUTION
    }

    /** JOGL's check that a buffer holds what glTexImage2D will read: "Required 15199 remaining bytes in buffer, only had 15150". */
    private static final Pattern SHORT_BUFFER = Pattern.compile("Required (\\d+) remaining bytes in buffer, only had (\\d+)");

    /**
     * Step 1's trap in a sentence: JOGL refuses a glTexImage2D that would read past the end of the buffer, and with
     * GL_UNPACK_ALIGNMENT at its default of 4 that is what packed rows whose length is not a multiple of 4 make it do
     * (each row but the last padded to the next multiple of 4). Any other exception is passed on unchanged.
     */
    static RuntimeException rowAlignmentTrap(IndexOutOfBoundsException e, TextureImage image) {
        Matcher m = SHORT_BUFFER.matcher(String.valueOf(e.getMessage()));
        if (!m.find()) return e;
        int row = image.rowBytes();
        int padded = (row + 3) / 4 * 4;
        String why = row % 4 != 0
                ? String.format("its rows are %d bytes (3 x %d texels, packed), but with GL_UNPACK_ALIGNMENT at its default"
                        + " of 4 OpenGL starts every row on a multiple of 4 bytes, %d apart, and so reads past the end of"
                        + " the image. Call glPixelStorei(GL_UNPACK_ALIGNMENT, 1) before glTexImage2D for such an image"
                        + " (and set it back to 4 after)", row, image.width(), padded)
                : String.format("the image is %d x %d texels of 3 bytes (%d bytes): check the width, height, format and"
                        + " type given to glTexImage2D, and GL_UNPACK_ALIGNMENT", image.width(), image.height(),
                        row * image.height());
        IndexOutOfBoundsException explained = new IndexOutOfBoundsException(String.format(
                "Lab 2, step 1: glTexImage2D would read %s bytes from a buffer of %s: %s",
                m.group(1), m.group(2), why));
        explained.initCause(e);
        return explained;
    }

    /** Step 2: the bound texture's parameters: the mode's filter, clamped to the edge. Again when the mode changes. */
    private void applyParameters(GL3 gl, Mode mode) {
        filterInTexture = mode;
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Lab 2 (texture-object) step 2: set the min and mag filters to the mode's (GL_NEAREST or GL_LINEAR) and both wrap modes to GL_CLAMP_TO_EDGE with glTexParameteri");
        int filter = mode == Mode.NEAREST ? GL_NEAREST : GL_LINEAR;
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        // END SOLUTION
    }

    @Override
    protected void initBuffers(GL3 gl) {
        // Step 4: draw the scene, supplying both texture and geometric coordinates.
        float a = texWidth / (float) texHeight;
        float[] position = {-a, -1, 0, 1, a, -1, 0, 1, a, 1, 0, 1, -a, 1, 0, 1};
        float[] colour = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
        float[] texCoord = cornerTexCoords(topRowFirst);
        int pBytes = position.length * Float.BYTES, cBytes = colour.length * Float.BYTES, tBytes = texCoord.length * Float.BYTES;
        gl.glGenBuffers(1, buffers, 0);
        gl.glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
        gl.glBufferData(GL_ARRAY_BUFFER, pBytes + cBytes + tBytes, null, GL_STATIC_DRAW);
        gl.glBufferSubData(GL_ARRAY_BUFFER, 0, pBytes, FloatBuffer.wrap(position));
        gl.glBufferSubData(GL_ARRAY_BUFFER, pBytes, cBytes, FloatBuffer.wrap(colour));
        gl.glBufferSubData(GL_ARRAY_BUFFER, pBytes + cBytes, tBytes, FloatBuffer.wrap(texCoord));
    }

    /** Step 4: each corner's (s, t), corners bottom-left, bottom-right, top-right, top-left. */
    private static float[] cornerTexCoords(boolean topRowFirst) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Lab 2 (texture-object) step 4: give each corner its texture coordinate (s, t); t = 0 is the first row glTexImage2D read");
        // t = 0 is the first row uploaded: if that is the image's top row, the top corners get t = 0.
        float tTop = topRowFirst ? 0 : 1;
        float tBottom = 1 - tTop;
        return new float[] {0, tBottom, 1, tBottom, 1, tTop, 0, tTop};
        // END SOLUTION
    }

    @Override
    protected void initVertexArray(GL3 gl) {
        // Core profile: attribute state lives in a vertex array object, and nothing is drawn without one.
        gl.glGenVertexArrays(1, vertexArrays, 0);
        gl.glBindVertexArray(vertexArrays[0]);
        gl.glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
        int vPosition = gl.glGetAttribLocation(program, "vPosition");
        gl.glEnableVertexAttribArray(vPosition);
        gl.glVertexAttribPointer(vPosition, 4, GL_FLOAT, false, 0, 0);
        int vColour = gl.glGetAttribLocation(program, "vColour");
        gl.glEnableVertexAttribArray(vColour);
        gl.glVertexAttribPointer(vColour, 3, GL_FLOAT, false, 0, 16L * Float.BYTES);
        int vTexCoord = gl.glGetAttribLocation(program, "vTexCoord");
        gl.glEnableVertexAttribArray(vTexCoord);
        gl.glVertexAttribPointer(vTexCoord, 2, GL_FLOAT, false, 0, 28L * Float.BYTES);
    }

    @Override
    protected void initUniforms(GL3 gl) {
        gl.glUseProgram(program);
        // send texture sampler to fragment shader: "tex" reads texture unit 0
        gl.glUniform1i(gl.glGetUniformLocation(program, "tex"), 0);
    }

    @Override
    protected void render(GL3 gl, Frame frame) {
        gl.glClearColor(0.1f, 0.1f, 0.12f, 1);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glUseProgram(program);
        gl.glActiveTexture(GL_TEXTURE0);
        gl.glBindTexture(GL_TEXTURE_2D, texids[0]);
        if (mode() != filterInTexture) applyParameters(gl, mode()); // parameters change only with the mode

        float a = texWidth / (float) texHeight;
        float va = frame.aspect();
        Matrix4f projection = va >= a
                ? new Matrix4f().setToOrtho(-va, va, -1, 1, -1, 1)
                : new Matrix4f().setToOrtho(-a, a, -a / va, a / va, -1, 1);
        drawQuad(gl, projection);
        if (loupeMagnification() > 0) drawLoupe(gl, loupeMagnification());
    }

    private void drawQuad(GL3 gl, Matrix4f projection) {
        float[] m = new float[16];
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "ModelView"), 1, false, new Matrix4f().get(m), 0);
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "Projection"), 1, false, projection.get(m), 0);
        gl.glBindVertexArray(vertexArrays[0]);
        gl.glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
        counters.increment(Counters.DRAW_CALLS);
    }

    /**
     * The loupe: the same quad and texture drawn again into a square in the bottom-right corner, through a
     * projection that shows only a few texels around the loupe's point, each {@code pixelsPerTexel} pixels wide.
     * A white frame round it, and a small white square on the image where it looks.
     */
    private void drawLoupe(GL3 gl, int pixelsPerTexel) {
        int[] viewport = new int[4];
        gl.glGetIntegerv(GL_VIEWPORT, viewport, 0);
        int vx = viewport[0], vy = viewport[1], vw = viewport[2], vh = viewport[3];
        int side = Math.max(8, Math.round(LOUPE_SIZE * Math.min(vw, vh))), border = Math.max(1, side / 60);
        int x = vx + vw - side - 2 * border, y = vy + 2 * border;

        // Where the loupe looks, in the quad's units (x from -a to a, y from -1 to 1, the image's top at +1).
        float a = texWidth / (float) texHeight;
        float cx = -a + 2 * a * LOUPE_S, cy = 1 - 2 * LOUPE_FROM_TOP;
        float half = side / (float) pixelsPerTexel / texHeight; // half the loupe's side, in quad units (a texel is 2 / texHeight)
        markWhereTheLoupeLooks(gl, viewport, a, cx, cy, half);

        gl.glEnable(GL_SCISSOR_TEST);
        gl.glScissor(x - border, y - border, side + 2 * border, side + 2 * border);
        gl.glClearColor(LOUPE_FRAME_COLOUR[0], LOUPE_FRAME_COLOUR[1], LOUPE_FRAME_COLOUR[2], 1);
        gl.glClear(GL_COLOR_BUFFER_BIT);
        gl.glScissor(x, y, side, side);
        gl.glViewport(x, y, side, side);
        drawQuad(gl, new Matrix4f().setToOrtho(cx - half, cx + half, cy - half, cy + half, -1, 1));
        gl.glDisable(GL_SCISSOR_TEST);
        gl.glViewport(vx, vy, vw, vh);
    }

    /** A white square outline on the whole image round what the loupe shows ({@code half}: the loupe's half side in quad units). */
    private void markWhereTheLoupeLooks(GL3 gl, int[] viewport, float a, float cx, float cy, float half) {
        // The letterbox's scale: pixels per quad unit (the same as the projection of render).
        float va = viewport[2] / (float) viewport[3];
        float pixelsPerUnit = va >= a ? viewport[3] / 2f : viewport[2] / (2 * a);
        half = Math.max(half, 4 / pixelsPerUnit); // at least 8 pixels across, to be seen
        int px = Math.round(viewport[0] + viewport[2] / 2f + (cx - half) * pixelsPerUnit);
        int py = Math.round(viewport[1] + viewport[3] / 2f + (cy - half) * pixelsPerUnit);
        int size = Math.round(2 * half * pixelsPerUnit), line = Math.max(1, size / 12);
        gl.glEnable(GL_SCISSOR_TEST);
        gl.glClearColor(LOUPE_FRAME_COLOUR[0], LOUPE_FRAME_COLOUR[1], LOUPE_FRAME_COLOUR[2], 1);
        int[][] edges = {{px - line, py - line, size + 2 * line, line}, {px - line, py + size, size + 2 * line, line},
                {px - line, py, line, size}, {px + size, py, line, size}};
        for (int[] e : edges) {
            gl.glScissor(e[0], e[1], e[2], e[3]);
            gl.glClear(GL_COLOR_BUFFER_BIT);
        }
        gl.glDisable(GL_SCISSOR_TEST);
    }

    @Override
    protected void release(GL3 gl) {
        gl.glDeleteTextures(1, texids, 0);
        gl.glDeleteBuffers(1, buffers, 0);
        gl.glDeleteVertexArrays(1, vertexArrays, 0);
        gl.glDeleteProgram(program);
    }
}
