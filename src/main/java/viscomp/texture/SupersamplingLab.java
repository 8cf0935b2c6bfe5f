package viscomp.texture;

import static com.jogamp.opengl.GL.*;

import com.jogamp.math.Matrix4f;
import com.jogamp.math.Vec3f;
import com.jogamp.opengl.GL3;

import java.util.ArrayList;
import java.util.List;

import viscomp.gl.Counters;
import viscomp.gl.Frame;
import viscomp.gl.GlLab;
import viscomp.gl.LabKey;
import viscomp.gl.LabMode;
import viscomp.gl.Shaders;
import viscomp.gl.VertexArray;

/**
 * The slides "Alias Effects" and "Anti-aliasing": "Most successful approach: supersampling. Compute
 * picture at a higher resolution; average the supersamples to find pixel colour." The scene (a
 * checkerboard floor to the horizon and a star of thin wedges) is drawn into a framebuffer k x k times
 * the window's resolution, k = 1, 2, 4, and a second pass averages each k x k block into one pixel.
 * Beside it the driver's multisample anti-aliasing (MSAA), which samples coverage k times but shades
 * once a pixel: it smooths the edges of polygons, not the checkerboard inside the floor.
 */
public final class SupersamplingLab extends GlLab<SupersamplingLab.Mode> {

    public enum Mode implements LabMode {
        ONE_SAMPLE(1, 0, "k = 1, one sample a pixel: jagged edges, the far checkerboard breaks into moire"), SUPERSAMPLE_2X2(2, 0,
                "k = 2: drawn at 2 x 2 the resolution, 4 samples averaged per pixel"), SUPERSAMPLE_4X4(4, 0,
                        "k = 4: drawn at 4 x 4 the resolution, 16 samples averaged: smooth edges, grey far floor"), MSAA_4X(1, 4,
                                "the driver's 4x MSAA: edges smoothed, but the floor is shaded once a pixel and still aliases");

        /** Supersamples per pixel along each axis. */
        public final int k;
        /** Multisamples a pixel asked of the driver (0 = no MSAA). */
        public final int msaaSamples;
        private final String description;

        Mode(int k, int msaaSamples, String description) {
            this.k = k;
            this.msaaSamples = msaaSamples;
            this.description = description;
        }

        @Override
        public String description() {
            return description;
        }
    }

    /** Counter: offscreen framebuffers made (once for a size and mode, not each frame). */
    public static final String FRAMEBUFFER_ALLOCATIONS = "framebufferAllocations";
    /** The magnifications the Z key steps through: each pixel drawn as a zoom x zoom square. */
    public static final int[] ZOOMS = {1, 2, 4, 8};

    private static final int STAR_WEDGES = 24; // black wedges; as many white ones between them
    private static final float[] SKY = {0.55f, 0.65f, 0.8f};

    private int sceneProgram;
    private int resolveProgram;
    private VertexArray floor;
    private VertexArray star;
    private VertexArray coverTarget;
    private int zoomIndex;
    private int maxSamples;
    private OffscreenTarget scene; // the picture at k x k the resolution, or multisampled
    private OffscreenTarget resolved; // a multisampled picture after glBlitFramebuffer, one sample a pixel

    public SupersamplingLab() {
        super("supersampling", Mode.class,
                "Anti-aliasing by supersampling: render at k x k the resolution and average (k = 1, 2, 4), beside the driver's MSAA");
    }

    @Override
    public List<LabKey> keys() {
        return List.of(new LabKey('z', "magnify the pixels (1, 2, 4, 8 times) to see the jaggies",
                () -> zoomIndex = (zoomIndex + 1) % ZOOMS.length));
    }

    @Override
    public List<String> liveParameters() {
        int samples = Math.min(mode().msaaSamples, maxSamples);
        return List.of("k = " + mode().k, "MSAA " + (samples < 2 ? "off" : samples + "x"), "zoom " + ZOOMS[zoomIndex] + "x");
    }

    /** Each pixel of the picture drawn as a zoom x zoom square (1, 2, 4 or 8); snapshots use 1. */
    public void setZoom(int zoom) {
        for (int i = 0; i < ZOOMS.length; i++) {
            if (ZOOMS[i] == zoom) {
                zoomIndex = i;
                return;
            }
        }
        throw new IllegalArgumentException("zoom must be one of 1, 2, 4, 8, not " + zoom);
    }

    @Override
    protected void initProgram(GL3 gl) {
        sceneProgram = Shaders.loadProgram(gl, "supersampling", "scene");
        resolveProgram = Shaders.loadProgram(gl, "supersampling", "resolve");
        int[] max = new int[1];
        gl.glGetIntegerv(GL3.GL_MAX_SAMPLES, max, 0);
        maxSamples = max[0];
    }

    @Override
    protected void initBuffers(GL3 gl) {
        // The floor: y = 0, squares of 1 x 1 to far beyond the horizon; its colour comes from the shader.
        float w = 400, near = 4, far = -800;
        float[] floorPosition = {-w, 0, near, 1, w, 0, near, 1, w, 0, far, 1, -w, 0, far, 1};
        floor = VertexArray.of(4)
                .attribute("vPosition", 4, floorPosition)
                .attribute("vColour", 3, new float[12])
                .build(gl, sceneProgram);

        // The star: 2 * STAR_WEDGES thin triangles round a centre, black and white by turns (a Siemens star).
        List<float[]> positions = new ArrayList<>(), colours = new ArrayList<>();
        float cx = 0, cy = 1.35f, cz = -4.5f, radius = 1.0f;
        int wedges = 2 * STAR_WEDGES;
        for (int i = 0; i < wedges; i++) {
            double a0 = 2 * Math.PI * i / wedges, a1 = 2 * Math.PI * (i + 1) / wedges;
            float c = i % 2 == 0 ? 0.05f : 0.98f;
            positions.add(new float[] {cx, cy, cz, 1});
            positions.add(new float[] {cx + radius * (float) Math.cos(a0), cy + radius * (float) Math.sin(a0), cz, 1});
            positions.add(new float[] {cx + radius * (float) Math.cos(a1), cy + radius * (float) Math.sin(a1), cz, 1});
            for (int v = 0; v < 3; v++) colours.add(new float[] {c, c, c});
        }
        star = VertexArray.of(3 * wedges)
                .attribute("vPosition", 4, flatten(positions))
                .attribute("vColour", 3, flatten(colours))
                .build(gl, sceneProgram);
        coverTarget = VertexArray.of(3).build(gl, resolveProgram); // vertices from gl_VertexID
    }

    private static float[] flatten(List<float[]> rows) {
        int n = 0;
        for (float[] r : rows) n += r.length;
        float[] out = new float[n];
        int i = 0;
        for (float[] r : rows) {
            System.arraycopy(r, 0, out, i, r.length);
            i += r.length;
        }
        return out;
    }

    @Override
    protected void initUniforms(GL3 gl) {
        gl.glUseProgram(resolveProgram);
        gl.glUniform1i(gl.glGetUniformLocation(resolveProgram, "scene"), 0);
    }

    @Override
    protected void render(GL3 gl, Frame frame) {
        Mode mode = mode();
        int zoom = ZOOMS[zoomIndex];
        int samples = Math.min(mode.msaaSamples, maxSamples);
        if (samples < 2) samples = 0; // no MSAA on this driver: the MSAA mode shows one sample a pixel
        // The picture's size: the frame's, divided by the magnification (each picture pixel is zoom x zoom on screen).
        int width = Math.max(1, (frame.width() + zoom - 1) / zoom), height = Math.max(1, (frame.height() + zoom - 1) / zoom);

        if (mode.k == 1 && samples == 0 && zoom == 1) {
            // One sample a pixel at the frame's own size: nothing to average, so no offscreen pass at all.
            drawScene(gl, frame.aspect());
            releaseTargets(gl);
            return;
        }

        // Step 1: compute the picture at a higher resolution (k x k), or with MSAA samples.
        // BEGIN SOLUTION
        // STUB: scene = ensureTarget(gl, scene, width, height, samples); // Lab 11 (supersampling) step 1: make the picture k x k times larger (mode.k)
        scene = ensureTarget(gl, scene, width * mode.k, height * mode.k, samples);
        // END SOLUTION
        gl.glBindFramebuffer(GL_FRAMEBUFFER, scene.framebuffer);
        gl.glViewport(0, 0, scene.width, scene.height);
        drawScene(gl, frame.aspect());

        OffscreenTarget picture = scene;
        if (samples > 0) {
            // The driver's resolve: glBlitFramebuffer averages each pixel's samples into a one-sample texture.
            resolved = ensureTarget(gl, resolved, width, height, 0);
            gl.glBindFramebuffer(GL3.GL_READ_FRAMEBUFFER, scene.framebuffer);
            gl.glBindFramebuffer(GL3.GL_DRAW_FRAMEBUFFER, resolved.framebuffer);
            gl.glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
            counters.increment(Counters.PASSES_DRAWN);
            picture = resolved;
        }

        // Step 2: average the supersamples to find each pixel's colour, drawn into the frame.
        frame.bindTarget(gl);
        gl.glDisable(GL_DEPTH_TEST);
        gl.glUseProgram(resolveProgram);
        gl.glUniform1i(gl.glGetUniformLocation(resolveProgram, "k"), samples > 0 ? 1 : mode.k);
        gl.glUniform1i(gl.glGetUniformLocation(resolveProgram, "zoom"), zoom);
        gl.glActiveTexture(GL_TEXTURE0);
        gl.glBindTexture(GL_TEXTURE_2D, picture.colourTexture);
        coverTarget.draw(gl, GL_TRIANGLES);
        counters.increment(Counters.PASSES_DRAWN);
        counters.increment(Counters.DRAW_CALLS);
    }

    /** The scene pass: sky, floor, star, into whatever framebuffer is bound. */
    private void drawScene(GL3 gl, float aspect) {
        gl.glClearColor(SKY[0], SKY[1], SKY[2], 1);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glEnable(GL_DEPTH_TEST);
        gl.glUseProgram(sceneProgram);
        Matrix4f view = new Matrix4f().setToLookAt(new Vec3f(0.3f, 1.2f, 2.0f), new Vec3f(0, 1.0f, -6), new Vec3f(0, 1, 0), new Matrix4f());
        float[] m = new float[16];
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(sceneProgram, "ModelView"), 1, false, view.get(m), 0);
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(sceneProgram, "Projection"), 1, false,
                new Matrix4f().setToPerspective((float) Math.toRadians(50), aspect, 0.1f, 2000f).get(m), 0);
        int checkerboard = gl.glGetUniformLocation(sceneProgram, "checkerboard");
        gl.glUniform1i(checkerboard, 1);
        floor.draw(gl, GL_TRIANGLE_FAN);
        gl.glUniform1i(checkerboard, 0);
        star.draw(gl, GL_TRIANGLES);
        gl.glDisable(GL_DEPTH_TEST);
        counters.increment(Counters.PASSES_DRAWN);
        counters.add(Counters.DRAW_CALLS, 2);
    }

    /** The target if it has this size and sample count, else a new one (the old one deleted). */
    private OffscreenTarget ensureTarget(GL3 gl, OffscreenTarget target, int width, int height, int samples) {
        if (target != null && target.width == width && target.height == height && target.samples == samples) return target;
        if (target != null) target.delete(gl);
        counters.increment(FRAMEBUFFER_ALLOCATIONS);
        return OffscreenTarget.create(gl, width, height, samples);
    }

    private void releaseTargets(GL3 gl) {
        if (scene != null) scene.delete(gl);
        if (resolved != null) resolved.delete(gl);
        scene = resolved = null;
    }

    @Override
    protected void release(GL3 gl) {
        releaseTargets(gl);
        if (floor != null) floor.delete(gl);
        if (star != null) star.delete(gl);
        if (coverTarget != null) coverTarget.delete(gl);
        floor = star = coverTarget = null;
        gl.glDeleteProgram(sceneProgram);
        gl.glDeleteProgram(resolveProgram);
    }

    /** The driver's GL_MAX_SAMPLES (after init): the MSAA mode asks for min(4, this); below 2 it has no MSAA. */
    public int maxSamples() {
        return maxSamples;
    }

    /**
     * A framebuffer to draw the scene into: a colour texture (sampled by the averaging pass) and a depth
     * buffer, or, with samples > 0, multisampled colour and depth renderbuffers (resolved with a blit).
     */
    private static final class OffscreenTarget {
        final int width;
        final int height;
        final int samples;
        final int framebuffer;
        final int colourTexture; // 0 when multisampled
        final int colourRenderbuffer; // 0 when not multisampled
        final int depthRenderbuffer;

        private OffscreenTarget(int width, int height, int samples, int framebuffer, int colourTexture, int colourRenderbuffer,
                int depthRenderbuffer) {
            this.width = width;
            this.height = height;
            this.samples = samples;
            this.framebuffer = framebuffer;
            this.colourTexture = colourTexture;
            this.colourRenderbuffer = colourRenderbuffer;
            this.depthRenderbuffer = depthRenderbuffer;
        }

        static OffscreenTarget create(GL3 gl, int width, int height, int samples) {
            int[] ids = new int[2];
            gl.glGenFramebuffers(1, ids, 0);
            int fbo = ids[0];
            gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
            int texture = 0, colour = 0;
            if (samples > 0) {
                gl.glGenRenderbuffers(1, ids, 0);
                colour = ids[0];
                gl.glBindRenderbuffer(GL_RENDERBUFFER, colour);
                gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
                gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
            } else {
                gl.glGenTextures(1, ids, 0);
                texture = ids[0];
                gl.glBindTexture(GL_TEXTURE_2D, texture);
                gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, null);
                gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); // read with texelFetch only
                gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
                gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
            }
            gl.glGenRenderbuffers(1, ids, 0);
            int depth = ids[0];
            gl.glBindRenderbuffer(GL_RENDERBUFFER, depth);
            if (samples > 0) {
                gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
            } else {
                gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
            }
            gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
            gl.glBindRenderbuffer(GL_RENDERBUFFER, 0);
            int status = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
            OffscreenTarget target = new OffscreenTarget(width, height, samples, fbo, texture, colour, depth);
            if (status != GL_FRAMEBUFFER_COMPLETE) {
                target.delete(gl);
                throw new IllegalStateException("supersampling framebuffer " + width + "x" + height + " with " + samples
                        + " samples is incomplete: 0x" + Integer.toHexString(status));
            }
            return target;
        }

        void delete(GL3 gl) {
            gl.glDeleteFramebuffers(1, new int[] {framebuffer}, 0);
            if (colourTexture != 0) gl.glDeleteTextures(1, new int[] {colourTexture}, 0);
            if (colourRenderbuffer != 0) gl.glDeleteRenderbuffers(1, new int[] {colourRenderbuffer}, 0);
            gl.glDeleteRenderbuffers(1, new int[] {depthRenderbuffer}, 0);
        }
    }
}
