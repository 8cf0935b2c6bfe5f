package viscomp.texture;

import static com.jogamp.opengl.GL.*;

import com.jogamp.math.Matrix4f;
import com.jogamp.opengl.GL3;

import java.io.File;
import java.util.List;

import viscomp.gl.Frame;
import viscomp.gl.GlLab;
import viscomp.gl.LabKey;
import viscomp.gl.LabMode;
import viscomp.gl.Mesh;
import viscomp.gl.GeneratedMesh;

/**
 * The lecture's "Bump Mapping": "texture can be used to alter surface normals of an object; it does not
 * change shape, but illumination computation; changes in texture (partial derivatives) tell how to change
 * the height of the normals". The slides' three pictures are modes (the sphere with a texture, the bump
 * map, the bumpy sphere); a normal-map mode reads a normal map of round studs through the per-vertex
 * tangent frame; a last mode puts the plain and the bumpy sphere side by side to show the silhouette does
 * not change.
 *
 * <p>The sphere's texture is mirrored about the meridian facing the viewer ({@link GeneratedMesh.UvLayout#MIRRORED}),
 * so the right half has tangent handedness w = -1: ignoring w (a parameter here, and a mode) lights the
 * studs on that half from below, so they look pressed in. The normal-map modes show the studs on plain clay,
 * so that the lighting is all there is to see (the gravel hid it).
 */
public final class BumpMappingLab extends GlLab<BumpMappingLab.Mode> {

    public enum Mode implements LabMode {
        TEXTURED("Sphere w/Texture: the gravel colour map, Phong per pixel with the sphere's own normals"), BUMP_MAP(
                "Bump Map: the height map itself on the sphere, white = high (unlit)"), BUMPY_SPHERE(
                        "Bumpy Sphere: the normal perturbed per pixel from the height map's partial derivatives"), NORMAL_MAP(
                                "a normal map of round studs through the per-vertex tangent frame T, B = w * cross(N, T), N: both halves raised"), IGNORED_HANDEDNESS(
                                        "pitfall: the same with the tangent's w ignored: on the mirrored right half the studs are lit from below and look dented"), SILHOUETTE(
                                                "plain sphere (left) beside the bumpy sphere (right): the shape, and so the outline, does not change");

        private final String description;

        Mode(String description) {
            this.description = description;
        }

        @Override
        public String description() {
            return description;
        }
    }

    /** Where the bitangent's sign comes from (LearnOpenGL's TBN handedness pitfall). */
    public enum Handedness {
        /** B = w * cross(N, T): right on mirrored texture coordinates. */
        FROM_TANGENT_W,
        /** B = cross(N, T) everywhere: wrong wherever the texture is mirrored (w = -1). */
        IGNORED
    }

    /** The sphere: 128 x 64 quads is smooth at any window size; the bumps are per pixel, not per vertex. */
    static final int SLICES = 128;
    static final int STACKS = 64;
    /** The sphere mirrors its texture at s = 0 and s = 1, so lookups past either edge must mirror too. */
    static final int WRAP_S = GL_MIRRORED_REPEAT;
    /** Camera distance from the unit sphere's centre, and the half-angle the view keeps free around it. */
    static final float VIEW_DISTANCE = 3.2f;
    private static final double HALF_FOV_DEGREES = 20;
    static final float[] BACKGROUND = {0.1f, 0.1f, 0.12f};
    static final float[] SILHOUETTE_BACKGROUND = {0.85f, 0.86f, 0.9f};
    static final float[] DEFAULT_LIGHT = normalize(-0.55f, 0.55f, 0.63f);
    /** The studs' plain clay in the normal-map modes (unless a colour map was given: then it is used everywhere). */
    static final float[] STUDS_BASE_COLOUR = {0.80f, 0.76f, 0.70f};
    /** Demo only: degrees a second the sphere turns about its axis (snapshots are at time 0). */
    private static final double TURN_DEGREES_PER_SECOND = 12;

    private File colourFile = TextureFiles.file("gravel_color.jpg");
    private File heightFile = TextureFiles.file("gravel_height.png");
    private File normalFile = TextureFiles.file(DemoTextures.STUDS_NORMAL);
    private boolean colourMapInEveryMode; // a colour map given with setColourMapFile shows in the normal-map modes too
    private float bumpScale = 12;
    private float[] lightDirection = DEFAULT_LIGHT.clone();
    private Handedness handednessOverride; // set by a key or by code; null = the mode's own
    private Mode lastMode;
    private boolean maskOnly;

    private BumpProgram program;
    private Mesh sphere;
    private final int[] textures = new int[3]; // colour, height, normal

    public BumpMappingLab() {
        super("bump-mapping", Mode.class,
                "Bump mapping: normals perturbed per pixel from a height map's derivatives, and a normal map through the tangent frame");
        // --texture replaces the height map, the image this technique is about
        acceptTextureFile(file -> heightFile = TextureFiles.requireReadable(file));
    }

    @Override
    public List<LabKey> keys() {
        return List.of(
                new LabKey('b', "bumps higher (bump scale x 1.5)", () -> tell(() -> setBumpScale(bumpScale * 1.5f))),
                new LabKey('v', "bumps lower (bump scale / 1.5)", () -> tell(() -> setBumpScale(bumpScale / 1.5f))),
                new LabKey('w', "handedness: use the tangent's w, or ignore it (the pitfall)", () -> tell(() -> setHandedness(
                        handedness() == Handedness.FROM_TANGENT_W ? Handedness.IGNORED : Handedness.FROM_TANGENT_W))),
                new LabKey('l', "move the light (45 degrees about the view axis)", this::turnLight));
    }

    /** Runs a key's change and prints the values it leads to, so the demo's audience knows the numbers. */
    private void tell(Runnable change) {
        change.run();
        System.out.println(name() + ": bump scale " + bumpScale + ", handedness " + handedness());
    }

    // ---- parameters a student (or a test) turns ---------------------------------------------------------

    /** The colour map of every mode (by default the gravel's, and plain clay under the studs of the normal-map modes). */
    public void setColourMapFile(File file) {
        colourFile = TextureFiles.requireReadable(file);
        colourMapInEveryMode = true;
    }

    public void setNormalMapFile(File file) { normalFile = TextureFiles.requireReadable(file); }

    /** How high a white texel stands above a black one, in texel widths (the slope of the bumps). */
    public void setBumpScale(float scale) {
        bumpScale = scale;
    }

    public float bumpScale() {
        return bumpScale;
    }

    /** Overrides the mode's handedness until the mode changes. */
    public void setHandedness(Handedness handedness) {
        handednessOverride = handedness;
    }

    public Handedness handedness() {
        if (handednessOverride != null) return handednessOverride;
        return mode() == Mode.IGNORED_HANDEDNESS ? Handedness.IGNORED : Handedness.FROM_TANGENT_W;
    }

    /** The direction towards the (directional) light, in view space: x right, y up, z towards the viewer. */
    public void setLightDirection(float x, float y, float z) {
        lightDirection = normalize(x, y, z);
    }

    /** Draws every pixel the sphere covers white on black: its silhouette (for tests of the outline). */
    public void setMaskOnly(boolean on) {
        maskOnly = on;
    }

    private void turnLight() {
        float c = (float) Math.cos(Math.PI / 4), s = (float) Math.sin(Math.PI / 4);
        float[] l = lightDirection;
        setLightDirection(c * l[0] - s * l[1], s * l[0] + c * l[1], l[2]);
    }

    // ---- the lifecycle ----------------------------------------------------------------------------------

    @Override
    protected void initProgram(GL3 gl) {
        program = BumpProgram.load(gl);
    }

    @Override
    protected void initTextures(GL3 gl) {
        // The colour map is a picture; the height and normal maps are data (see SurfaceMaps). Each is uploaded once.
        textures[0] = SurfaceMaps.upload(gl, colourFile, SurfaceMaps.Kind.COLOUR, WRAP_S, counters).texture();
        textures[1] = SurfaceMaps.upload(gl, heightFile, SurfaceMaps.Kind.HEIGHT, WRAP_S, counters).texture();
        textures[2] = SurfaceMaps.upload(gl, normalFile, SurfaceMaps.Kind.NORMAL, WRAP_S, counters).texture();
    }

    @Override
    protected void initBuffers(GL3 gl) {
        // Positions, normals, texture coordinates and tangents with handedness, in one buffer (viscomp.gl.Mesh).
        sphere = Mesh.upload(gl, GeneratedMesh.sphere(SLICES, STACKS, 1, GeneratedMesh.UvLayout.MIRRORED), counters);
    }

    @Override
    protected void render(GL3 gl, Frame frame) {
        Mode mode = mode();
        if (lastMode != null && mode != lastMode) handednessOverride = null; // a new mode starts from its own settings
        lastMode = mode;

        float[] bg = maskOnly ? new float[] {0, 0, 0} : mode == Mode.SILHOUETTE ? SILHOUETTE_BACKGROUND : BACKGROUND;
        gl.glClearColor(bg[0], bg[1], bg[2], 1);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glEnable(GL_DEPTH_TEST);
        gl.glEnable(GL_CULL_FACE);
        bindMaps(gl);

        Matrix4f modelView = sphereModelView(frame.timeSeconds() * TURN_DEGREES_PER_SECOND);
        boolean useW = handedness() == Handedness.FROM_TANGENT_W;
        if (mode == Mode.SILHOUETTE) {
            // Two viewports of one size and one camera: a pixel on the left and its twin on the right see the same ray.
            int half = frame.width() / 2;
            Matrix4f projection = sphereProjection(half / (float) frame.height());
            gl.glViewport(0, 0, half, frame.height());
            program.draw(gl, sphere, modelView, projection, look(BumpProgram.Shading.SPHERE_NORMAL, useW));
            gl.glViewport(half, 0, half, frame.height());
            program.draw(gl, sphere, modelView, projection, look(BumpProgram.Shading.BUMP, useW));
            gl.glViewport(0, 0, frame.width(), frame.height());
        } else {
            BumpProgram.Shading shading = switch (mode) {
                case TEXTURED -> BumpProgram.Shading.SPHERE_NORMAL;
                case BUMP_MAP -> BumpProgram.Shading.HEIGHT_AS_GREY;
                case BUMPY_SPHERE -> BumpProgram.Shading.BUMP;
                default -> BumpProgram.Shading.NORMAL_MAP;
            };
            program.draw(gl, sphere, modelView, sphereProjection(frame.aspect()), look(shading, useW));
        }
        gl.glDisable(GL_CULL_FACE);
        gl.glDisable(GL_DEPTH_TEST);
    }

    /** The gravel modes show the colour map; the normal-map modes plain clay under the studs, unless a colour map was given. */
    private BumpProgram.Look look(BumpProgram.Shading shading, boolean useW) {
        boolean colourMap = shading != BumpProgram.Shading.NORMAL_MAP || colourMapInEveryMode;
        return new BumpProgram.Look(shading, bumpScale, useW, lightDirection, colourMap, STUDS_BASE_COLOUR, maskOnly);
    }

    private void bindMaps(GL3 gl) {
        gl.glActiveTexture(GL_TEXTURE0 + BumpProgram.COLOUR_UNIT);
        gl.glBindTexture(GL_TEXTURE_2D, textures[0]);
        gl.glActiveTexture(GL_TEXTURE0 + BumpProgram.HEIGHT_UNIT);
        gl.glBindTexture(GL_TEXTURE_2D, textures[1]);
        gl.glActiveTexture(GL_TEXTURE0 + BumpProgram.NORMAL_UNIT);
        gl.glBindTexture(GL_TEXTURE_2D, textures[2]);
        gl.glActiveTexture(GL_TEXTURE0);
    }

    @Override
    protected void release(GL3 gl) {
        if (sphere != null) sphere.dispose(gl);
        gl.glDeleteTextures(3, textures, 0);
        if (program != null) program.delete(gl);
        sphere = null;
        program = null;
    }

    // ---- the camera, shared with the displacement lab ---------------------------------------------------

    /** The unit sphere turned {@code degrees} about its (vertical) axis, seen from {@link #VIEW_DISTANCE} on +z. */
    static Matrix4f sphereModelView(double degrees) {
        Matrix4f view = new Matrix4f().setToTranslation(0, 0, -VIEW_DISTANCE);
        return view.mul(new Matrix4f().setToRotationAxis((float) Math.toRadians(degrees), 0, 1, 0));
    }

    /** A perspective projection that fits the unit sphere with a margin whatever the aspect ratio. */
    static Matrix4f sphereProjection(float aspect) {
        return new Matrix4f().setToPerspective(sphereFovY(aspect), aspect, 0.1f, 20f);
    }

    /** The vertical field of view (radians) {@link #sphereProjection} uses: wider when the view is narrow. */
    static float sphereFovY(float aspect) {
        double t = Math.tan(Math.toRadians(HALF_FOV_DEGREES)) / Math.min(1, aspect);
        return (float) (2 * Math.atan(t));
    }

    static float[] normalize(float x, float y, float z) {
        float l = (float) Math.sqrt(x * x + y * y + z * z);
        return new float[] {x / l, y / l, z / l};
    }
}
