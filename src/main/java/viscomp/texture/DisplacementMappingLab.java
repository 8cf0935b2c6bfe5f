package viscomp.texture;

import static com.jogamp.opengl.GL.*;

import com.jogamp.math.Matrix4f;
import com.jogamp.math.Vec3f;
import com.jogamp.opengl.GL3;

import java.io.File;
import java.util.List;

import viscomp.gl.Frame;
import viscomp.gl.GlLab;
import viscomp.gl.LabKey;
import viscomp.gl.LabMode;
import viscomp.gl.Mesh;
import viscomp.gl.GeneratedMesh;
import viscomp.gl.Shaders;

/**
 * The lecture's "Displacement Mapping": "use texture map to move surface points". The gravel height map
 * that the bump-mapping lab only lights with moves the vertices of a finely tessellated sphere (and a grid)
 * along their normals in the vertex shader. Beside a bump-mapped sphere with the same heights, the
 * difference the bump-mapping slide warns about shows: here the silhouette changes.
 *
 * <p>The bump-mapped sphere is drawn with the bump-mapping lab's own shader ({@link BumpProgram}), so a
 * student sees their Lab 7 beside their Lab 8.
 */
public final class DisplacementMappingLab extends GlLab<DisplacementMappingLab.Mode> {

    public enum Mode implements LabMode {
        DISPLACED("the height map moves each vertex of a " + FINE_SLICES + " x " + FINE_STACKS
                + " sphere along its normal (vertex shader)"), SIDE_BY_SIDE(
                        "bump mapping (left) beside displacement mapping (right), same heights: only the displaced outline is bumpy"), COARSE(
                                "the same heights on a " + COARSE_SLICES + " x " + COARSE_STACKS
                                        + " sphere: one flat triangle between vertices, the stones become facets"), DISPLACED_GRID(
                                                "a " + GRID_CELLS + " x " + GRID_CELLS
                                                        + " grid displaced into relief: the height map as terrain");

        private final String description;

        Mode(String description) {
            this.description = description;
        }

        @Override
        public String description() {
            return description;
        }
    }

    static final int FINE_SLICES = 256;
    static final int FINE_STACKS = 128;
    static final int COARSE_SLICES = 48;
    static final int COARSE_STACKS = 24;
    static final int GRID_CELLS = 256;
    static final float GRID_SIZE = 2.4f;
    /** The default distance between black and white on the unit sphere (model units). */
    public static final float DEFAULT_HEIGHT_SCALE = 0.16f;
    static final float[] CLAY = {0.78f, 0.72f, 0.64f};
    private static final float[] LINE_COLOUR = {0.15f, 0.15f, 0.18f};
    private static final double TURN_DEGREES_PER_SECOND = 12;

    private File heightFile = TextureFiles.file("gravel_height.png");
    private float heightScale = DEFAULT_HEIGHT_SCALE;
    private float[] lightDirection = BumpMappingLab.DEFAULT_LIGHT.clone();
    private boolean maskOnly;
    private boolean coarseAveraged; // coarse reads the MIP level of its own vertex spacing (A), not the fine sphere's
    private boolean coarseEdges; // coarse draws its triangles' edges (W)

    private int program;
    private BumpProgram bumpProgram;
    private SurfaceMaps.Uploaded heightMap;
    private Mesh fineSphere;
    private Mesh coarseSphere;
    private Mesh grid;

    public DisplacementMappingLab() {
        super("displacement-mapping", Mode.class,
                "Displacement mapping: the height map moves the vertices in the vertex shader, beside bump mapping");
        // --texture replaces the height map
        acceptTextureFile(file -> heightFile = TextureFiles.requireReadable(file));
    }

    @Override
    public List<LabKey> keys() {
        return List.of(
                new LabKey('u', "heights up (height scale x 1.5)", () -> tell(heightScale * 1.5f)),
                new LabKey('d', "heights down (height scale / 1.5)", () -> tell(heightScale / 1.5f)),
                new LabKey('l', "move the light (45 degrees about the view axis)", () -> {
                    float c = (float) Math.cos(Math.PI / 4), s = (float) Math.sin(Math.PI / 4);
                    float[] l = lightDirection;
                    lightDirection = BumpMappingLab.normalize(c * l[0] - s * l[1], s * l[0] + c * l[1], l[2]);
                }),
                new LabKey('a', "coarse: heights averaged to its own vertex spacing / the fine sphere's heights", () -> {
                    setCoarseAveraged(!coarseAveraged);
                    System.out.println(name() + ": coarse reads MIP level " + coarseLod() + (coarseAveraged
                            ? " (averaged to its own vertex spacing: the stones flatten out)"
                            : " (the fine sphere's heights)"));
                }),
                new LabKey('w', "coarse: the triangles' edges on/off", () -> coarseEdges = !coarseEdges));
    }

    private void tell(float scale) {
        setHeightScale(scale);
        System.out.println(name() + ": height scale " + scale + " (the unit sphere's radius is 1)");
    }

    // ---- parameters ---------------------------------------------------------------------------------------

    /** How far apart black and white are, in model units (the unit sphere's radius is 1). */
    public void setHeightScale(float scale) {
        heightScale = scale;
    }

    public float heightScale() {
        return heightScale;
    }

    /**
     * Whether the coarse sphere reads the MIP level of its own vertex spacing (heights averaged over the
     * texels between its vertices: the stones flatten out and it looks undisplaced) instead of the fine
     * sphere's level (by default: the same heights at fewer vertices, so the surface facets).
     */
    public void setCoarseAveraged(boolean averaged) { coarseAveraged = averaged; }

    /** Draws every pixel a surface covers white on black: its silhouette (for tests of the outline). */
    public void setMaskOnly(boolean on) {
        maskOnly = on;
    }

    /**
     * The bump scale (texel widths, see {@link BumpMappingLab#setBumpScale}) whose slopes match this lab's
     * displacement on the unit sphere: one texel spans pi / width of a half circumference (the mirrored
     * layout puts the image once on each half), so a height step of heightScale over that arc is a slope of
     * heightScale * width / pi.
     */
    public static float matchingBumpScale(float heightScale, int heightMapWidth) {
        return (float) (heightScale * heightMapWidth / Math.PI);
    }

    // ---- the lifecycle ------------------------------------------------------------------------------------

    @Override
    protected void initProgram(GL3 gl) {
        program = Shaders.loadProgram(gl, "displacement-mapping", "displaced");
        bumpProgram = BumpProgram.load(gl);
    }

    @Override
    protected void initTextures(GL3 gl) {
        heightMap = SurfaceMaps.upload(gl, heightFile, SurfaceMaps.Kind.HEIGHT, BumpMappingLab.WRAP_S, counters);
    }

    @Override
    protected void initBuffers(GL3 gl) {
        // The same layout as the bump-mapping lab's sphere, so the heights land on the same places.
        fineSphere = Mesh.upload(gl, GeneratedMesh.sphere(FINE_SLICES, FINE_STACKS, 1, GeneratedMesh.UvLayout.MIRRORED), counters);
        coarseSphere = Mesh.upload(gl, GeneratedMesh.sphere(COARSE_SLICES, COARSE_STACKS, 1, GeneratedMesh.UvLayout.MIRRORED), counters);
        grid = Mesh.upload(gl, GeneratedMesh.grid(GRID_CELLS, GRID_CELLS, GRID_SIZE, GRID_SIZE), counters);
    }

    @Override
    protected void initUniforms(GL3 gl) {
        gl.glUseProgram(program);
        gl.glUniform1i(gl.glGetUniformLocation(program, "heightMap"), BumpProgram.HEIGHT_UNIT);
    }

    @Override
    protected void render(GL3 gl, Frame frame) {
        Mode mode = mode();
        float bg = maskOnly ? 0 : 1;
        float[] background = mode == Mode.SIDE_BY_SIDE ? BumpMappingLab.SILHOUETTE_BACKGROUND : BumpMappingLab.BACKGROUND;
        gl.glClearColor(background[0] * bg, background[1] * bg, background[2] * bg, 1);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glEnable(GL_DEPTH_TEST);
        gl.glEnable(GL_CULL_FACE);
        gl.glActiveTexture(GL_TEXTURE0 + BumpProgram.HEIGHT_UNIT);
        gl.glBindTexture(GL_TEXTURE_2D, heightMap.texture());
        gl.glActiveTexture(GL_TEXTURE0);

        Matrix4f sphereView = BumpMappingLab.sphereModelView(frame.timeSeconds() * TURN_DEGREES_PER_SECOND);
        switch (mode) {
            case DISPLACED -> drawDisplaced(gl, fineSphere, sphereView, BumpMappingLab.sphereProjection(frame.aspect()),
                    sphereLod(FINE_SLICES));
            case SIDE_BY_SIDE -> {
                // Two viewports of one size and one camera: a pixel on the left and its twin on the right see the same ray.
                int half = frame.width() / 2;
                Matrix4f projection = BumpMappingLab.sphereProjection(half / (float) frame.height());
                gl.glViewport(0, 0, half, frame.height());
                float bumpScale = matchingBumpScale(heightScale, heightMap.width());
                bumpProgram.draw(gl, fineSphere, sphereView, projection, new BumpProgram.Look(
                        BumpProgram.Shading.BUMP, bumpScale, true, lightDirection, false, CLAY, maskOnly));
                gl.glViewport(half, 0, half, frame.height());
                drawDisplaced(gl, fineSphere, sphereView, projection, sphereLod(FINE_SLICES));
                gl.glViewport(0, 0, frame.width(), frame.height());
            }
            case COARSE -> {
                Matrix4f projection = BumpMappingLab.sphereProjection(frame.aspect());
                float lod = coarseLod();
                // Pull the filled triangles back a little so their edges, drawn after at the same depth, stay in front.
                gl.glEnable(GL_POLYGON_OFFSET_FILL);
                gl.glPolygonOffset(1, 1);
                drawDisplaced(gl, coarseSphere, sphereView, projection, lod);
                gl.glDisable(GL_POLYGON_OFFSET_FILL);
                if (coarseEdges && !maskOnly) {
                    gl.glPolygonMode(GL_FRONT_AND_BACK, GL3.GL_LINE);
                    gl.glUseProgram(program);
                    gl.glUniform1i(gl.glGetUniformLocation(program, "lines"), 1);
                    drawDisplaced(gl, coarseSphere, sphereView, projection, lod);
                    gl.glUniform1i(gl.glGetUniformLocation(program, "lines"), 0);
                    gl.glPolygonMode(GL_FRONT_AND_BACK, GL3.GL_FILL);
                }
            }
            case DISPLACED_GRID -> {
                Matrix4f view = new Matrix4f().setToLookAt(new Vec3f(0, 1.5f, 2.3f), new Vec3f(0, -0.1f, 0), new Vec3f(0, 1, 0),
                        new Matrix4f());
                Matrix4f projection = new Matrix4f().setToPerspective((float) Math.toRadians(45), frame.aspect(), 0.1f, 20f);
                float lod = (float) Math.max(0, log2(heightMap.width() / (double) GRID_CELLS));
                gl.glDisable(GL_CULL_FACE); // the grid is one-sided; its edges show the back when the relief is steep
                drawDisplaced(gl, grid, view, projection, lod);
            }
        }
        gl.glDisable(GL_CULL_FACE);
        gl.glDisable(GL_DEPTH_TEST);
    }

    private float coarseLod() {
        return sphereLod(coarseAveraged ? COARSE_SLICES : FINE_SLICES);
    }

    /** The MIP level whose texels
    are as far apart as the sphere's vertices: the mirrored image spans slices / 2 columns. */
    private float sphereLod(int slices) {
        return (float) Math.max(0, log2(heightMap.width() / (slices / 2.0)));
    }

    private static double log2(double x) {
        return Math.log(x) / Math.log(2);
    }

    private void drawDisplaced(GL3 gl, Mesh mesh, Matrix4f modelView, Matrix4f projection, float heightLod) {
        gl.glUseProgram(program);
        float[] m = new float[16];
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "ModelView"), 1, false, modelView.get(m), 0);
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "Projection"), 1, false, projection.get(m), 0);
        gl.glUniform1f(gl.glGetUniformLocation(program, "heightScale"), heightScale);
        gl.glUniform1f(gl.glGetUniformLocation(program, "heightLod"), heightLod);
        gl.glUniform3fv(gl.glGetUniformLocation(program, "lightDirection"), 1, lightDirection, 0);
        gl.glUniform3fv(gl.glGetUniformLocation(program, "baseColour"), 1, CLAY, 0);
        gl.glUniform3fv(gl.glGetUniformLocation(program, "lineColour"), 1, LINE_COLOUR, 0);
        gl.glUniform1i(gl.glGetUniformLocation(program, "maskOnly"), maskOnly ? 1 : 0);
        mesh.draw(gl);
    }

    @Override
    protected void release(GL3 gl) {
        for (Mesh mesh : new Mesh[] {fineSphere, coarseSphere, grid}) if (mesh != null) mesh.dispose(gl);
        fineSphere = coarseSphere = grid = null;
        if (heightMap != null) TextureObjects.delete(gl, heightMap.texture());
        heightMap = null;
        if (bumpProgram != null) bumpProgram.delete(gl);
        bumpProgram = null;
        gl.glDeleteProgram(program);
    }
}
