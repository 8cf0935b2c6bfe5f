package viscomp.texture;

import static com.jogamp.opengl.GL.*;

import com.jogamp.math.Matrix4f;
import com.jogamp.opengl.GL3;

import java.util.List;

import viscomp.gl.Counters;
import viscomp.gl.Frame;
import viscomp.gl.GlLab;
import viscomp.gl.LabKey;
import viscomp.gl.LabMode;
import viscomp.gl.Mesh;
import viscomp.gl.GeneratedMesh;
import viscomp.gl.Shaders;
import viscomp.raytrace.math.Vec3;

/**
 * The lecture's "Shadow Maps": "render scene from the viewpoint of each light source and only keep depth
 * buffer values in shadow buffers; when shading each pixel compute vector L from the visible point to the
 * light source, compute the length of L, compare this length with the corresponding value in the shadow
 * buffers: if the shadow buffer value is less, the point is in the shadow".
 *
 * <p>Two passes. The shadow pass draws the scene from the light into a framebuffer object whose only
 * attachment is a depth texture (the shadow buffer); it runs again only when the light or the geometry
 * moved or the resolution changed, not every frame ({@link #SHADOW_PASSES}). The shading pass draws the
 * camera's view and does the test per pixel. The pitfalls are parameters: the shadow map's resolution,
 * the depth bias (acne at 0, peter panning when large) and percentage-closer filtering.
 *
 * <p>The scene is data ({@link ShadowMapScene}); {@link Mode#SHADOW_MASK} draws the shadow test alone, so
 * another renderer can be compared with it:
 * <pre>
 * ShadowMapLab lab = new ShadowMapLab();
 * lab.setResolution(1024); lab.setBias(0.02f); lab.setPcf(false);
 * BufferedImage mask = Snapshots.render(gl, lab, ShadowMapLab.Mode.SHADOW_MASK, w, h, 1, timeout);
 * </pre>
 */
public final class ShadowMapLab extends GlLab<ShadowMapLab.Mode> {

    /** Counter: shadow passes drawn (the light's view into the shadow buffer). */
    public static final String SHADOW_PASSES = "shadowPasses";
    /** Counter: shadow buffers (depth textures) allocated: once, and again when the resolution changes. */
    public static final String SHADOW_MAP_ALLOCATIONS = "shadowMapAllocations";

    /** The mask's colour where no surface is: not a grey, so it cannot be mistaken for a lit fraction. */
    public static final int MASK_BACKGROUND = 0xff0000;

    /** Resolution, bias and filtering: what the modes set and the keys change. */
    public record Settings(int resolution, float bias, boolean pcf) {
        public Settings {
            if (resolution < 16 || resolution > 8192)
                throw new IllegalArgumentException("shadow map resolution " + resolution
                        + " outside 16..8192");
            if (!(bias >= 0)) throw new IllegalArgumentException("bias must be 0 or more, not " + bias);
        }
    }

    /** What a mode draws. */
    public enum View { SHADED, LIGHT_DEPTH, MASK }

    /** The settings of {@link Mode#SHADOWED}, also used by the modes that only change the view. */
    public static final Settings DEFAULT_SETTINGS = new Settings(2048, 0.02f, false);

    public enum Mode implements LabMode {
        SHADOWED(View.SHADED, DEFAULT_SETTINGS, "the slide's shadow buffer test: a 2048 x 2048 map, bias 0.02, hard shadows"), LIGHT_DEPTH(
                View.LIGHT_DEPTH, DEFAULT_SETTINGS,
                "the shadow buffer itself, as the light sees the scene: the length of L, near = bright"), LOW_RESOLUTION(View.SHADED,
                        new Settings(256, 0.08f, false),
                        "a 256 x 256 map: each texel covers a patch of floor and the shadow's edge turns to steps"), NO_BIAS(View.SHADED,
                                new Settings(1024, 0f, false),
                                "bias 0: shadow acne, the lit surfaces shadow themselves in stripes"), LARGE_BIAS(View.SHADED,
                                        new Settings(1024, 0.5f, false),
                                        "bias 0.5: peter panning, the thin wall's shadow comes loose from its foot"), PCF(View.SHADED,
                                                new Settings(512, 0.12f, true),
                                                "percentage-closer filtering: the 3 x 3 tests around each point averaged, soft steps on a 512 map"), SHADOW_MASK(
                                                        View.MASK, DEFAULT_SETTINGS,
                                                        "the shadow test alone: white lit, black in shadow, red where no surface is");

        private final View view;
        private final Settings settings;
        private final String description;

        Mode(View view, Settings settings, String description) {
            this.view = view;
            this.settings = settings;
            this.description = description;
        }

        public View view() {
            return view;
        }

        public Settings settings() {
            return settings;
        }

        @Override
        public String description() {
            return description;
        }
    }

    static final int[] RESOLUTIONS = {256, 512, 1024, 2048, 4096};
    private static final float[] FLOOR_COLOUR = {0.82f, 0.8f, 0.74f};
    private static final float[] BOX_COLOUR = {0.8f, 0.33f, 0.25f};
    private static final float[] SPHERE_COLOUR = {0.3f, 0.45f, 0.8f};
    private static final float[] SKY = {0.55f, 0.68f, 0.85f};

    /** The floor's, the boxes' and the spheres' albedo (r, g, b), for a renderer that draws this lab's picture to check it. */
    public static float[] albedo(ShadowMapScene.Kind kind) {
        return (switch (kind) {
            case FLOOR -> FLOOR_COLOUR;
            case BOX -> BOX_COLOUR;
            case SPHERE -> SPHERE_COLOUR;
        }).clone();
    }
    /** The spheres' tessellation (GeneratedMesh.sphere), public so that a renderer that checks this lab can draw the same triangles. */
    public static final int SPHERE_SLICES = 96;
    public static final int SPHERE_STACKS = 48;

    private ShadowMapScene scene = ShadowMapScene.standard();
    private Integer resolutionOverride; // set by a key or by code, until the mode changes; null = the mode's
    private Float biasOverride;
    private Boolean pcfOverride;
    private Mode lastMode;

    private int depthProgram;
    private int shadeProgram;
    private int showDepthProgram;
    private Mesh floorMesh;
    private Mesh boxMesh;
    private Mesh sphereMesh;
    private final int[] emptyVertexArray = new int[1];
    private final int[] shadowFramebuffer = new int[1];
    private final int[] shadowMap = new int[1];
    private int allocatedResolution;
    private ShadowMapScene sceneInShadowMap; // what the shadow buffer shows; null = nothing yet

    public ShadowMapLab() {
        super("shadow-map", Mode.class,
                "Shadow maps: depth from the light into a depth texture, then the shadow buffer test per pixel");
    }

    /** Keys that a command above this package adds (demo's X, the picture against the ray tracer's), after the lab's own. */
    private final List<LabKey> addedKeys = new java.util.ArrayList<>();

    public void addKey(LabKey key) { addedKeys.add(key); }

    @Override
    public List<LabKey> keys() {
        List<LabKey> keys = new java.util.ArrayList<>(ownKeys());
        keys.addAll(addedKeys);
        return keys;
    }

    private List<LabKey> ownKeys() {
        return List.of(
                new LabKey('b', "bias up (x 2, from 0 to 0.005)",
                        () -> tell(() -> setBias(settings().bias() == 0 ? 0.005f : settings().bias() * 2))),
                new LabKey('v', "bias down (/ 2, to 0 below 0.005)",
                        () -> tell(() -> setBias(settings().bias() <= 0.005f ? 0 : settings().bias() / 2))),
                new LabKey('r', "shadow map resolution: next of 256, 512, 1024, 2048, 4096", () -> tell(this::nextResolution)),
                new LabKey('f', "percentage-closer filtering on/off", () -> tell(() -> setPcf(!settings().pcf()))),
                new LabKey('l', "move the light (15 degrees about the vertical)", () -> setScene(scene.withLightTurned(15))),
                new LabKey('g', "move the geometry (raise the sphere, from 0.8 to 2.3 and round)", this::raiseSphere));
    }

    /** Runs a key's change and prints the settings it leads to, so the demo's audience knows the numbers. */
    private void tell(Runnable change) {
        change.run();
        Settings s = settings();
        System.out.println(name() + ": resolution " + s.resolution() + ", bias " + s.bias() + ", PCF " + (s.pcf() ? "on" : "off"));
    }

    // ---- parameters ---------------------------------------------------------------------------------------

    /** The settings in effect: the mode's, with what keys or code changed since the mode was selected. */
    public Settings settings() {
        Settings m = mode().settings();
        return new Settings(resolutionOverride != null ? resolutionOverride : m.resolution(),
                biasOverride != null ? biasOverride : m.bias(), pcfOverride != null ? pcfOverride : m.pcf());
    }

    /** The shadow map's width and height in texels (until the mode changes). */
    public void setResolution(int texels) {
        new Settings(texels, 0, false); // validates
        resolutionOverride = texels;
    }

    /** The depth bias in world units: a point counts as shadowed only if it lies this much behind the shadow buffer. */
    public void setBias(float bias) {
        new Settings(256, bias, false); // validates
        biasOverride = bias;
    }

    public void setPcf(boolean on) { pcfOverride = on; }

    public ShadowMapScene scene() {
        return scene;
    }

    /** Replaces the scene (its light, boxes or spheres moved): the next frame draws the shadow pass again. */
    public void setScene(ShadowMapScene scene) {
        this.scene = scene;
    }

    private void nextResolution() {
        int current = settings().resolution();
        int next = RESOLUTIONS[0];
        for (int r : RESOLUTIONS) if (r > current) { next = r; break; }
        setResolution(next);
    }

    private void raiseSphere() {
        ShadowMapScene.Ball ball = scene.spheres().get(0);
        Vec3 c = ball.centre();
        double y = c.y() + 0.3 > 2.3 ? 0.8 : c.y() + 0.3;
        setScene(scene.withSphere(0, new ShadowMapScene.Ball(new Vec3(c.x(), y, c.z()), ball.radius())));
    }

    // ---- the lifecycle ------------------------------------------------------------------------------------

    @Override
    protected void initProgram(GL3 gl) {
        depthProgram = Shaders.loadProgram(gl, "shadow-map", "depth");
        shadeProgram = Shaders.loadProgram(gl, "shadow-map", "shade");
        showDepthProgram = Shaders.loadProgram(gl, "shadow-map", "show-depth");
    }

    @Override
    protected void initBuffers(GL3 gl) {
        // Unit shapes; each object's model matrix places and sizes them, so moving geometry needs no new buffers.
        floorMesh = Mesh.upload(gl, GeneratedMesh.grid(1, 1, 2, 2), counters);
        boxMesh = Mesh.upload(gl, GeneratedMesh.box(0, 0, 0, 1, 1, 1), counters);
        sphereMesh = Mesh.upload(gl, GeneratedMesh.sphere(SPHERE_SLICES, SPHERE_STACKS, 1, GeneratedMesh.UvLayout.WRAP), counters);
    }

    @Override
    protected void initVertexArray(GL3 gl) {
        // The full-screen triangle of show-depth needs no buffer, but a core profile draws nothing without a VAO.
        gl.glGenVertexArrays(1, emptyVertexArray, 0);
    }

    @Override
    protected void initUniforms(GL3 gl) {
        gl.glUseProgram(shadeProgram);
        gl.glUniform1i(gl.glGetUniformLocation(shadeProgram, "shadowMap"), 0);
        gl.glUseProgram(showDepthProgram);
        gl.glUniform1i(gl.glGetUniformLocation(showDepthProgram, "shadowMap"), 0);
    }

    @Override
    protected void render(GL3 gl, Frame frame) {
        Mode mode = mode();
        if (lastMode != null && mode != lastMode) { // a new mode starts from its own settings
            resolutionOverride = null;
            biasOverride = null;
            pcfOverride = null;
        }
        lastMode = mode;
        Settings settings = settings();

        // Pass 1, only when what it would draw changed.
        if (allocatedResolution != settings.resolution()) allocateShadowMap(gl, settings.resolution());
        if (!scene.equals(sceneInShadowMap)) {
            drawShadowPass(gl, settings.resolution());
            // Back to the frame's own target: in a snapshot that is the harness's framebuffer object, not 0.
            frame.bindTarget(gl);
        }

        // Pass 2.
        if (mode.view() == View.LIGHT_DEPTH) {
            drawShadowMapAsImage(gl, frame);
        } else {
            drawShadingPass(gl, frame, settings, mode.view() == View.MASK);
        }
        counters.increment(Counters.PASSES_DRAWN);
    }

    /** Step 1a: a depth texture as the shadow buffer, attached to a framebuffer object with no colour. */
    private void allocateShadowMap(GL3 gl, int resolution) {
        if (shadowMap[0] == 0) {
            gl.glGenTextures(1, shadowMap, 0);
            gl.glGenFramebuffers(1, shadowFramebuffer, 0);
        }
        gl.glBindTexture(GL_TEXTURE_2D, shadowMap[0]);
        gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, resolution, resolution, 0, GL3.GL_DEPTH_COMPONENT, GL_FLOAT, null);
        // NEAREST: a shadow buffer holds lengths, and a blend of two lengths is no surface's (PCF blends test results instead).
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        // Beyond the map's edge read "farthest", so nothing outside the light's view is shadowed.
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL3.GL_CLAMP_TO_BORDER);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL3.GL_CLAMP_TO_BORDER);
        gl.glTexParameterfv(GL_TEXTURE_2D, GL3.GL_TEXTURE_BORDER_COLOR, new float[] {1, 1, 1, 1}, 0);
        gl.glBindTexture(GL_TEXTURE_2D, 0);

        gl.glBindFramebuffer(GL_FRAMEBUFFER, shadowFramebuffer[0]);
        gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadowMap[0], 0);
        gl.glDrawBuffer(GL_NONE); // depth only: no colour is written ...
        gl.glReadBuffer(GL_NONE); // ... or read
        int status = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            throw new IllegalStateException("shadow framebuffer incomplete: 0x" + Integer.toHexString(status));
        }
        allocatedResolution = resolution;
        sceneInShadowMap = null; // the new texture holds nothing yet
        counters.increment(SHADOW_MAP_ALLOCATIONS);
    }

    /** Step 1b: "render scene from the viewpoint of the light source and only keep depth buffer values". */
    private void drawShadowPass(GL3 gl, int resolution) {
        gl.glBindFramebuffer(GL_FRAMEBUFFER, shadowFramebuffer[0]);
        gl.glViewport(0, 0, resolution, resolution);
        gl.glClearDepth(1);
        gl.glClear(GL_DEPTH_BUFFER_BIT);
        gl.glEnable(GL_DEPTH_TEST);
        gl.glUseProgram(depthProgram);
        float[] m = new float[16];
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(depthProgram, "lightSpaceMatrix"), 1, false, scene.lightSpaceMatrix().get(m), 0);
        gl.glUniform3fv(gl.glGetUniformLocation(depthProgram, "lightPosition"), 1, toFloats(scene.light().position()), 0);
        gl.glUniform1f(gl.glGetUniformLocation(depthProgram, "farPlane"), (float) scene.light().far());
        int model = gl.glGetUniformLocation(depthProgram, "Model");
        drawObjects(gl, model, -1, -1);
        gl.glDisable(GL_DEPTH_TEST);
        sceneInShadowMap = scene;
        counters.increment(SHADOW_PASSES);
        counters.increment(Counters.PASSES_DRAWN);
    }

    /** Step 2 is in shade.frag: the shadow buffer test per pixel. */
    private void drawShadingPass(GL3 gl, Frame frame, Settings settings, boolean mask) {
        int bg = mask ? MASK_BACKGROUND : 0;
        if (mask) gl.glClearColor((bg >> 16 & 0xff) / 255f, (bg >> 8 & 0xff) / 255f, (bg & 0xff) / 255f, 1);
        else gl.glClearColor(SKY[0], SKY[1], SKY[2], 1);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glEnable(GL_DEPTH_TEST);
        gl.glUseProgram(shadeProgram);
        float[] m = new float[16];
        gl.glUniformMatrix4fv(location(shadeProgram, gl, "View"), 1, false, scene.cameraView().get(m), 0);
        gl.glUniformMatrix4fv(location(shadeProgram, gl, "Projection"), 1, false, scene.cameraProjection(frame.aspect()).get(m), 0);
        gl.glUniformMatrix4fv(location(shadeProgram, gl, "lightSpaceMatrix"), 1, false, scene.lightSpaceMatrix().get(m), 0);
        gl.glUniform3fv(location(shadeProgram, gl, "lightPosition"), 1, toFloats(scene.light().position()), 0);
        gl.glUniform3fv(location(shadeProgram, gl, "eyePosition"), 1, toFloats(scene.camera().eye()), 0);
        gl.glUniform1f(location(shadeProgram, gl, "farPlane"), (float) scene.light().far());
        gl.glUniform1f(location(shadeProgram, gl, "bias"), settings.bias());
        gl.glUniform1i(location(shadeProgram, gl, "pcf"), settings.pcf() ? 1 : 0);
        gl.glUniform1i(location(shadeProgram, gl, "maskOnly"), mask ? 1 : 0);
        gl.glActiveTexture(GL_TEXTURE0);
        gl.glBindTexture(GL_TEXTURE_2D, shadowMap[0]);
        drawObjects(gl, location(shadeProgram, gl, "Model"), location(shadeProgram, gl, "NormalMatrix"),
                location(shadeProgram, gl, "albedo"));
        gl.glBindTexture(GL_TEXTURE_2D, 0);
        gl.glDisable(GL_DEPTH_TEST);
    }

    /** The shadow buffer shown as an image, in a square in the middle of the frame. */
    private void drawShadowMapAsImage(GL3 gl, Frame frame) {
        gl.glClearColor(0.1f, 0.1f, 0.12f, 1);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        int side = Math.min(frame.width(), frame.height());
        gl.glViewport((frame.width() - side) / 2, (frame.height() - side) / 2, side, side);
        gl.glUseProgram(showDepthProgram);
        double toTarget = scene.light().target().minus(scene.light().position()).length();
        gl.glUniform1f(location(showDepthProgram, gl, "farPlane"), (float) scene.light().far());
        gl.glUniform1f(location(showDepthProgram, gl, "nearest"), (float) (toTarget - 3));
        gl.glUniform1f(location(showDepthProgram, gl, "farthest"), (float) (toTarget + 4));
        gl.glActiveTexture(GL_TEXTURE0);
        gl.glBindTexture(GL_TEXTURE_2D, shadowMap[0]);
        gl.glBindVertexArray(emptyVertexArray[0]);
        gl.glDrawArrays(GL_TRIANGLES, 0, 3);
        counters.increment(Counters.DRAW_CALLS);
        gl.glBindTexture(GL_TEXTURE_2D, 0);
        gl.glViewport(0, 0, frame.width(), frame.height());
    }

    /** Draws floor, boxes and spheres with their model matrices (a location of -1 is skipped). */
    private void drawObjects(GL3 gl, int modelLocation, int normalMatrixLocation, int albedoLocation) {
        ShadowMapScene.Floor floor = scene.floor();
        float h = (float) floor.halfSize();
        drawOne(gl, floorMesh, placed(0, floor.y(), 0, h, 1, h),
                FLOOR_COLOUR, modelLocation, normalMatrixLocation, albedoLocation);
        for (ShadowMapScene.Box box : scene.boxes()) {
            Vec3 lo = box.min(), size = box.max().minus(box.min());
            drawOne(gl, boxMesh, placed(lo.x(), lo.y(), lo.z(),
                    size.x(), size.y(), size.z()), BOX_COLOUR, modelLocation, normalMatrixLocation, albedoLocation);
        }
        for (ShadowMapScene.Ball ball : scene.spheres()) {
            Vec3 c = ball.centre();
            float r = (float) ball.radius();
            drawOne(gl, sphereMesh, placed(c.x(), c.y(), c.z(), r, r, r),
                    SPHERE_COLOUR, modelLocation, normalMatrixLocation, albedoLocation);
        }
    }

    /** Translation times scale: the unit shape sized, then moved into place. */
    private static Matrix4f placed(double x, double y, double z, double sx, double sy, double sz) {
        return new Matrix4f().setToTranslation((float) x, (float) y, (float) z)
                .mul(new Matrix4f().setToScale((float) sx, (float) sy, (float) sz));
    }

    private static void drawOne(GL3 gl, Mesh mesh, Matrix4f model, float[] colour, int modelLocation, int normalMatrixLocation,
            int albedoLocation) {
        float[] m = new float[16];
        gl.glUniformMatrix4fv(modelLocation, 1, false, model.get(m), 0);
        if (normalMatrixLocation >= 0) {
            Matrix4f normalMatrix = new Matrix4f(model);
            normalMatrix.invert();
            normalMatrix.transpose();
            gl.glUniformMatrix4fv(normalMatrixLocation, 1, false, normalMatrix.get(m), 0);
        }
        if (albedoLocation >= 0) gl.glUniform3fv(albedoLocation, 1, colour, 0);
        mesh.draw(gl);
    }

    private static int location(int program, GL3 gl, String name) {
        return gl.glGetUniformLocation(program, name);
    }

    private static float[] toFloats(Vec3 p) {
        return new float[] {(float) p.x(), (float) p.y(), (float) p.z()};
    }

    @Override
    protected void release(GL3 gl) {
        for (Mesh mesh : new Mesh[] {floorMesh, boxMesh, sphereMesh}) if (mesh != null) mesh.dispose(gl);
        floorMesh = boxMesh = sphereMesh = null;
        gl.glDeleteVertexArrays(1, emptyVertexArray, 0);
        gl.glDeleteFramebuffers(1, shadowFramebuffer, 0);
        gl.glDeleteTextures(1, shadowMap, 0);
        shadowFramebuffer[0] = shadowMap[0] = 0;
        allocatedResolution = 0;
        sceneInShadowMap = null;
        gl.glDeleteProgram(depthProgram);
        gl.glDeleteProgram(shadeProgram);
        gl.glDeleteProgram(showDepthProgram);
    }
}
