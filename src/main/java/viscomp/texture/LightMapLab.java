package viscomp.texture;

import static com.jogamp.opengl.GL.*;

import com.jogamp.math.Matrix4f;
import com.jogamp.opengl.GL3;

import java.io.File;
import java.nio.FloatBuffer;
import java.util.ArrayList;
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
 * The slide "Light Maps": "In Quake texture and light maps are used. Light map contains precomputed
 * illumination at low resolution. Multiply light map with texture map at run-time (and cache it)."
 * A sandstone wall (a seamless brick texture, repeated twice across) lit by two point lights, with a
 * wooden post standing in front of it: the light map (16 luxels high) is computed once on the CPU, with a
 * shadow ray from every luxel to every light, so the post's two shadows are baked into it (the reason to
 * precompute: the shadow rays are the expensive part, and the lights do not move). The product with the
 * texture map is drawn into a surface cache (a texture of the wall's full resolution) and redrawn only when
 * one of the two inputs changes.
 */
public final class LightMapLab extends GlLab<LightMapLab.Mode> {

    public enum Mode implements LabMode {
        TEXTURE_ONLY(0, "only the texture map: the wall unlit (the slide's \"Only Texture Map\")"), LIGHT_MAP_ONLY(1,
                "only the light map: the precomputed illumination and the post's baked shadows, luxels blended with GL_LINEAR"), LIGHT_MAP_LUXELS(
                        2, "the light map's luxels one by one (as GL_NEAREST): how low its resolution is, shadows included"), BOTH(3,
                                "texture map x light map from the surface cache (the slide's \"Texture and Light Map\"): lit, with the baked shadows");

        /** The value of the wall shader's {@code show} for this mode. */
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

    /**
     * A point light in front of the wall, in wall units: {@code u} across and {@code v} up the wall (0..1),
     * {@code distance} from the wall in units of the wall's height; {@code intensity} per colour channel.
     */
    public record PointLight(float u, float v, float distance, float red, float green, float blue) {}

    /**
     * Something standing in front of the wall that casts a shadow on it: a flat rectangle parallel to the wall,
     * {@code u0..u1} across and {@code v0..v1} up it (wall units, as {@link PointLight}), {@code distance} in front.
     */
    public record Occluder(float u0, float v0, float u1, float v1, float distance) {}

    /** The wall shader's {@code show} for the occluders drawn in front of the wall. */
    private static final int OCCLUDER_SHADER_VALUE = 4;

    /** Counter: light maps uploaded (once at init, again only after a light changed). */
    public static final String LIGHT_MAP_UPLOADS = "lightMapUploads";
    /** Counter: products of texture map and light map drawn into the surface cache. */
    public static final String PRODUCT_RENDERS = "productRenders";

    /** How often the texture map repeats across and up the wall. */
    public static final int TILES_S = 2, TILES_T = 1;
    /** Luxels up the wall; across it as many as keep them square. Quake had one luxel for 16 x 16 texels. */
    public static final int LIGHT_MAP_HEIGHT = 16;
    /** The surface cache is at most this many texels on a side (the texture map's resolution times the tiles, if smaller). */
    private static final int MAX_CACHE_SIDE = 2048;

    public static final float[] AMBIENT = {0.16f, 0.16f, 0.17f};
    /**
     * A warm torch on the left, a cool lamp on the right (the L key switches the lamp), far enough from the
     * wall to light it broadly. At its foot each gives about 0.8 in its strongest channel: below 1 with the
     * ambient, so no channel clips and the hue stays the light's (a clipped red beside a growing green
     * turns a dimmed orange olive).
     */
    public static final PointLight TORCH = new PointLight(0.20f, 0.64f, 0.62f, 0.300f, 0.225f, 0.140f);
    public static final PointLight LAMP = new PointLight(0.80f, 0.44f, 0.70f, 0.215f, 0.265f, 0.350f);
    /** A wooden post left of the middle, a quarter of the wall's height in front of it: a shadow from each light. */
    public static final Occluder POST = new Occluder(0.36f, 0f, 0.42f, 1f, 0.25f);
    /** A shelf below the lamp: its shadow falls down the wall. */
    public static final Occluder SHELF = new Occluder(0.62f, 0.22f, 0.94f, 0.30f, 0.3f);
    private static final float[] POST_COLOUR = {0.36f, 0.22f, 0.12f};

    private File textureFile = TextureFiles.file(DemoTextures.BRICKS_SANDSTONE);
    private List<Occluder> occluders = List.of(POST, SHELF);
    private int wallProgram;
    private int productProgram;
    private int texture;
    private int lightMapTexture;
    private int cacheTexture;
    private final int[] cacheFramebuffer = new int[1];
    private int cacheWidth;
    private int cacheHeight;
    private int lightMapWidth;
    private VertexArray wall;
    private VertexArray coverCache;
    private VertexArray occluderQuads; // null without occluders
    private boolean lampOn = true;
    private boolean lightMapStale = true;
    private boolean productStale = true;

    public LightMapLab() {
        super("light-map", Mode.class,
                "Light maps (Quake): precomputed low-resolution illumination times the texture map, the product cached");
        acceptTextureFile(file -> textureFile = TextureFiles.requireReadable(file));
    }

    @Override
    public List<LabKey> keys() {
        return List.of(new LabKey('l', "switch the blue lamp on or off: the light map is recomputed, the cache redrawn",
                () -> setLampOn(!lampOn)));
    }

    /** Switches the lamp: an input of the light map changes, so the light map and the cached product are made again. */
    public void setLampOn(boolean on) {
        if (on != lampOn) lightMapStale = true;
        lampOn = on;
    }

    /** What casts shadows on the wall and is drawn in front of it (before init); tests of the product take the post away. */
    public void setOccluders(List<Occluder> occluders) {
        this.occluders = List.copyOf(occluders);
    }

    /** The lights the light map is computed from. */
    public List<PointLight> lights() {
        List<PointLight> lights = new ArrayList<>(List.of(TORCH));
        if (lampOn) lights.add(LAMP);
        return lights;
    }

    // ---- Step 1: precompute the illumination (on the CPU, once, as Quake's light tool did) ----------

    /** {@link #computeLightMap(int, int, float, float[], List, List)} with nothing in front of the wall. */
    public static float[] computeLightMap(int width, int height, float aspect, float[] ambient, List<PointLight> lights) {
        return computeLightMap(width, height, aspect, ambient, lights, List.of());
    }

    /**
     * The light map: the irradiance at the centre of each luxel of a wall {@code aspect} times as wide as
     * it is high, facing the lights, E = ambient + sum over the lights the luxel sees of I cos(theta) / r^2.
     *
     * @return RGB floats, {@code width * height * 3}, row 0 at the bottom of the wall; values clamped to 1
     */
    public static float[] computeLightMap(int width, int height, float aspect, float[] ambient, List<PointLight> lights,
            List<Occluder> occluders) {
        float[] rgb = new float[width * height * 3];
        for (int j = 0; j < height; j++) {
            for (int i = 0; i < width; i++) {
                // The luxel's centre on the wall, in units of the wall's height (the wall is the plane z = 0).
                float x = (i + 0.5f) / width * aspect, y = (j + 0.5f) / height;
                float[] e = ambient.clone();
                for (PointLight light : lights) {
                    if (shadowed(x, y, aspect, light, occluders)) continue; // the shadow ray: done once here, not per frame
                    // BEGIN SOLUTION
                    // STUB: throw new UnsupportedOperationException("Lab 9 (light-map) step 1: add the light's I cos(theta) / r^2 to the luxel's irradiance e");
                    float dx = light.u() * aspect - x, dy = light.v() - y, dz = light.distance();
                    float r2 = dx * dx + dy * dy + dz * dz;
                    float cosTheta = dz / (float) Math.sqrt(r2); // the wall's normal is +z
                    e[0] += light.red() * cosTheta / r2;
                    e[1] += light.green() * cosTheta / r2;
                    e[2] += light.blue() * cosTheta / r2;
                    // END SOLUTION
                }
                int k = 3 * (j * width + i);
                for (int c = 0; c < 3; c++) rgb[k + c] = Math.min(1, e[c]);
            }
        }
        return rgb;
    }

    /**
     * A shadow ray: whether the segment from the wall's point (x, y, 0) to the light crosses an occluder.
     * It meets an occluder's plane z = distance at the fraction distance / (the light's distance) of the way.
     */
    static boolean shadowed(float x, float y, float aspect, PointLight light, List<Occluder> occluders) {
        float lx = light.u() * aspect, ly = light.v(), lz = light.distance();
        for (Occluder o : occluders) {
            if (o.distance() <= 0 || o.distance() >= lz) continue; // behind the wall or behind the light: no shadow
            float f = o.distance() / lz;
            float qx = x + f * (lx - x), qy = y + f * (ly - y);
            if (qx >= o.u0() * aspect && qx <= o.u1() * aspect && qy >= o.v0() && qy <= o.v1()) return true;
        }
        return false;
    }

    @Override
    protected void initProgram(GL3 gl) {
        wallProgram = Shaders.loadProgram(gl, "light-map", "wall");
        productProgram = Shaders.loadProgram(gl, "light-map", "product");
    }

    @Override
    protected void initTextures(GL3 gl) {
        // The texture map, repeated over the wall.
        TextureImage image = TextureImage.readBottomRowFirst(textureFile);
        texture = TextureObjects.create(gl, image);
        counters.increment(Counters.TEXTURE_UPLOADS);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        gl.glGenerateMipmap(GL_TEXTURE_2D);
        counters.increment(Counters.MIP_GENERATIONS);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);

        // The surface cache: the wall at the texture map's resolution (Quake's surface cache), capped.
        float scale = Math.min(1, MAX_CACHE_SIDE / (float) Math.max(image.width() * TILES_S, image.height() * TILES_T));
        cacheWidth = Math.max(1, Math.round(image.width() * TILES_S * scale));
        cacheHeight = Math.max(1, Math.round(image.height() * TILES_T * scale));
        lightMapWidth = Math.max(1, Math.round(LIGHT_MAP_HEIGHT * aspect()));

        int[] ids = new int[2];
        gl.glGenTextures(2, ids, 0);
        lightMapTexture = ids[0];
        cacheTexture = ids[1];
        gl.glBindTexture(GL_TEXTURE_2D, lightMapTexture);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        uploadLightMap(gl);

        gl.glBindTexture(GL_TEXTURE_2D, cacheTexture);
        gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, cacheWidth, cacheHeight, 0, GL_RGBA, GL_UNSIGNED_BYTE, null);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl.glGenFramebuffers(1, cacheFramebuffer, 0);
        gl.glBindFramebuffer(GL_FRAMEBUFFER, cacheFramebuffer[0]);
        gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, cacheTexture, 0);
        int status = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
        gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            throw new IllegalStateException("surface cache framebuffer incomplete: 0x" + Integer.toHexString(status));
        }
    }

    /** The wall's width over its height: the texture map's, times the tiles. */
    private float aspect() {
        return cacheWidth / (float) cacheHeight;
    }

    /** Computes the light map from the lights now on and uploads it into the bound light-map texture. */
    private void uploadLightMap(GL3 gl) {
        float[] rgb = computeLightMap(lightMapWidth, LIGHT_MAP_HEIGHT, aspect(), AMBIENT, lights(), occluders);
        gl.glBindTexture(GL_TEXTURE_2D, lightMapTexture);
        // 8 bits a channel, as Quake stored its light maps; GL converts the floats (rows of 12-byte luxels, 4-aligned).
        gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, lightMapWidth, LIGHT_MAP_HEIGHT, 0, GL_RGB, GL_FLOAT, FloatBuffer.wrap(rgb));
        counters.increment(LIGHT_MAP_UPLOADS);
        lightMapStale = false;
        productStale = true; // an input of the product changed
    }

    @Override
    protected void initBuffers(GL3 gl) {
        float a = aspect();
        float[] position = {-a, -1, 0, 1, a, -1, 0, 1, a, 1, 0, 1, -a, 1, 0, 1};
        float[] texCoord = {0, 0, 1, 0, 1, 1, 0, 1};
        wall = VertexArray.of(4)
                .attribute("vPosition", 4, position)
                .attribute("vTexCoord", 2, texCoord)
                .build(gl, wallProgram);
        coverCache = VertexArray.of(3).build(gl, productProgram); // vertices from gl_VertexID
        // The occluders as rectangles in front of the wall (seen straight on, each covers its own u, v range).
        if (!occluders.isEmpty()) {
            float[] positions = new float[16 * occluders.size()], corners = new float[8 * occluders.size()];
            for (int i = 0; i < occluders.size(); i++) {
                Occluder o = occluders.get(i);
                float x0 = -a + 2 * a * o.u0(), x1 = -a + 2 * a * o.u1(), y0 = -1 + 2 * o.v0(), y1 = -1 + 2 * o.v1();
                System.arraycopy(new float[] {x0, y0, 0, 1, x1, y0, 0, 1, x1, y1, 0, 1, x0, y1, 0, 1}, 0, positions, 16 * i, 16);
                System.arraycopy(new float[] {0, 0, 1, 0, 1, 1, 0, 1}, 0, corners, 8 * i, 8);
            }
            occluderQuads = VertexArray.of(4 * occluders.size())
                    .attribute("vPosition", 4, positions)
                    .attribute("vTexCoord", 2, corners)
                    .build(gl, wallProgram);
        }
    }

    @Override
    protected void initUniforms(GL3 gl) {
        // Texture units: 0 the texture map, 1 the light map, 2 the surface cache.
        gl.glUseProgram(wallProgram);
        gl.glUniform1i(gl.glGetUniformLocation(wallProgram, "tex"), 0);
        gl.glUniform1i(gl.glGetUniformLocation(wallProgram, "lightMap"), 1);
        gl.glUniform1i(gl.glGetUniformLocation(wallProgram, "surfaceCache"), 2);
        gl.glUniform2f(gl.glGetUniformLocation(wallProgram, "tiles"), TILES_S, TILES_T);
        gl.glUniform3fv(gl.glGetUniformLocation(wallProgram, "occluderColour"), 1, POST_COLOUR, 0);
        gl.glUseProgram(productProgram);
        gl.glUniform1i(gl.glGetUniformLocation(productProgram, "tex"), 0);
        gl.glUniform1i(gl.glGetUniformLocation(productProgram, "lightMap"), 1);
        gl.glUniform2f(gl.glGetUniformLocation(productProgram, "tiles"), TILES_S, TILES_T);
    }

    @Override
    protected void render(GL3 gl, Frame frame) {
        Mode mode = mode();
        if (lightMapStale) uploadLightMap(gl); // a light changed since the last frame
        bindTextures(gl);

        if (mode == Mode.BOTH) {
            // Step 3: the product is cached; draw it again only when the texture map or the light map changed.
            // BEGIN SOLUTION
            // STUB: renderProductIntoCache(gl, frame); // Lab 9 (light-map) step 3: correct but wasteful: render the product only when an input changed
            if (productStale) renderProductIntoCache(gl, frame);
            // END SOLUTION
        }

        gl.glClearColor(0.1f, 0.1f, 0.12f, 1);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glUseProgram(wallProgram);
        gl.glUniform1i(gl.glGetUniformLocation(wallProgram, "show"), mode.shaderValue);
        float[] m = new float[16];
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(wallProgram, "ModelView"), 1, false, new Matrix4f().get(m), 0);
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(wallProgram, "Projection"), 1, false,
                Letterbox.projection(aspect(), frame).get(m), 0);
        wall.draw(gl, GL_TRIANGLE_FAN);
        counters.increment(Counters.DRAW_CALLS);
        if (occluderQuads != null) {
            // The post in front of the wall, in every mode: the thing whose shadows the light map holds.
            gl.glUniform1i(gl.glGetUniformLocation(wallProgram, "show"), OCCLUDER_SHADER_VALUE);
            for (int i = 0; i < occluders.size(); i++) {
                occluderQuads.draw(gl, GL_TRIANGLE_FAN, 4 * i, 4);
                counters.increment(Counters.DRAW_CALLS);
            }
        }
    }

    private void bindTextures(GL3 gl) {
        gl.glActiveTexture(GL_TEXTURE0);
        gl.glBindTexture(GL_TEXTURE_2D, texture);
        gl.glActiveTexture(GL_TEXTURE1);
        gl.glBindTexture(GL_TEXTURE_2D, lightMapTexture);
        gl.glActiveTexture(GL_TEXTURE2);
        gl.glBindTexture(GL_TEXTURE_2D, cacheTexture);
        gl.glActiveTexture(GL_TEXTURE0);
    }

    /** Draws texture map x light map into the surface cache, one fragment a cache texel, and makes its MIP levels. */
    private void renderProductIntoCache(GL3 gl, Frame frame) {
        gl.glBindFramebuffer(GL_FRAMEBUFFER, cacheFramebuffer[0]);
        gl.glViewport(0, 0, cacheWidth, cacheHeight);
        gl.glUseProgram(productProgram);
        coverCache.draw(gl, GL_TRIANGLES);
        counters.increment(PRODUCT_RENDERS);
        counters.increment(Counters.PASSES_DRAWN);
        frame.bindTarget(gl); // back to the window's (or the snapshot's) framebuffer

        gl.glActiveTexture(GL_TEXTURE2);
        gl.glGenerateMipmap(GL_TEXTURE_2D); // the cache is drawn smaller than its size on screen
        counters.increment(Counters.MIP_GENERATIONS);
        gl.glActiveTexture(GL_TEXTURE0);
        productStale = false;
    }

    @Override
    protected void release(GL3 gl) {
        TextureObjects.delete(gl, texture);
        TextureObjects.delete(gl, lightMapTexture);
        TextureObjects.delete(gl, cacheTexture);
        texture = lightMapTexture = cacheTexture = 0;
        if (cacheFramebuffer[0] != 0) gl.glDeleteFramebuffers(1, cacheFramebuffer, 0);
        cacheFramebuffer[0] = 0;
        if (wall != null) wall.delete(gl);
        if (coverCache != null) coverCache.delete(gl);
        if (occluderQuads != null) occluderQuads.delete(gl);
        wall = coverCache = occluderQuads = null;
        gl.glDeleteProgram(wallProgram);
        gl.glDeleteProgram(productProgram);
    }

    // ---- for tests ----------------------------------------------------------------------------------

    /** The surface cache's size in texels (after init): the texture map's times the tiles, capped at 2048. */
    public int cacheWidth() {
        return cacheWidth;
    }

    public int cacheHeight() {
        return cacheHeight;
    }

    /** Luxels across the light map (after init); {@link #LIGHT_MAP_HEIGHT} up it. */
    public int lightMapWidth() {
        return lightMapWidth;
    }
}
