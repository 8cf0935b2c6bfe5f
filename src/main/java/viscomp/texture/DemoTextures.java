package viscomp.texture;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Polygon;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;

import javax.imageio.ImageIO;

/**
 * The generated images in {@code textures/}, each made for what one lab shows (textures/README.md says
 * which): seamless bricks for the MIP floor and the light-map wall, a card with a striped edge for the
 * clamp modes, and a studded normal map for the handedness pitfall. They are generated, not drawn, so
 * that they tile exactly and their edges and normals are what the labs need; the PNGs are checked in and
 * the labs load them by file name like any other image. To make them again:
 * {@code java -cp target/viscomp-labs.jar viscomp.texture.DemoTextures textures}.
 */
public final class DemoTextures {
    private DemoTextures() {}

    /** The files this class makes, by name. */
    public static final String BRICKS_GREY = "bricks_gray.png", BRICKS_SANDSTONE = "bricks_sandstone.png",
            WRAP_CARD = "wrap_card.png", STUDS_NORMAL = "studs_normal.png";

    public static void main(String[] args) throws IOException {
        Path dir = Path.of(args.length > 0 ? args[0] : "textures");
        Files.createDirectories(dir);
        write(bricks(512, FLOOR_COURSES, false), dir.resolve(BRICKS_GREY));
        write(bricks(512, WALL_COURSES, true), dir.resolve(BRICKS_SANDSTONE));
        write(wrapCard(512), dir.resolve(WRAP_CARD));
        write(studsNormalMap(512, 8), dir.resolve(STUDS_NORMAL));
    }

    private static void write(BufferedImage image, Path file) {
        try {
            if (!ImageIO.write(image, "png", file.toFile())) throw new IOException("no PNG writer");
        } catch (IOException e) {
            throw new UncheckedIOException(file.toString(), e);
        }
        System.out.println("wrote " + file + " (" + image.getWidth() + "x" + image.getHeight() + ")");
    }

    // ---- bricks ---------------------------------------------------------------------------------------

    /**
     * Brick courses up the image: 16 for the MIP floor (mortar 6 texels wide at level 0, 3 at level 1, under one
     * texel by level 3, so each level looks different), 8 for the light-map wall. Bricks are twice as long as a
     * course is high, each course shifted by half a brick.
     */
    static final int FLOOR_COURSES = 16, WALL_COURSES = 8;

    /**
     * A running-bond brick wall that tiles seamlessly: whole bricks fit the square exactly, the bond shifts
     * by half a brick every course (an even number of courses), and the noise is periodic. Light mortar
     * lines on darker bricks, each brick its own shade: fine, regular, high-contrast detail, which is what
     * aliases on a floor to the horizon and what shows one MIP level from the next.
     *
     * @param courses rows of bricks up the image; {@code size} must be a multiple of it, and it must be even
     * @param colour  false: grey (one channel, 8 bits); true: warm sandstone in RGB
     */
    public static BufferedImage bricks(int size, int courses, boolean colour) {
        Random random = new Random(167);
        int bricksPerCourse = courses / 2, courseHeight = size / courses, brickWidth = size / bricksPerCourse;
        float[] shade = new float[courses * bricksPerCourse];
        for (int i = 0; i < shade.length; i++) shade[i] = random.nextFloat();
        float[][] noise = periodicNoise(size, 32, random);
        float mortarHalfWidth = size / 170f; // 3 texels at 512: about a twentieth of a course
        BufferedImage image = new BufferedImage(size, size, colour ? BufferedImage.TYPE_INT_RGB : BufferedImage.TYPE_BYTE_GRAY);
        for (int y = 0; y < size; y++) {
            int course = y / courseHeight;
            float inCourse = y % courseHeight + 0.5f;
            int shift = course % 2 == 0 ? 0 : brickWidth / 2;
            for (int x = 0; x < size; x++) {
                int xs = Math.floorMod(x + shift, size);
                int brick = course * bricksPerCourse + xs / brickWidth;
                float inBrick = xs % brickWidth + 0.5f;
                // Distance to the nearest joint, in texels: mortar within half its width, a darker bevel just inside.
                float toJoint = Math.min(Math.min(inCourse, courseHeight - inCourse), Math.min(inBrick, brickWidth - inBrick));
                // Grain: smooth blotches and a little texel-to-texel noise (what GL_NEAREST magnified shows as blocks).
                float grain = 0.10f * (noise[y][x] - 0.5f) + (colour ? 0.05f : 0.12f) * (random.nextFloat() - 0.5f);
                float value;
                boolean mortar = toJoint < mortarHalfWidth;
                if (mortar) {
                    value = (colour ? 0.82f : 0.88f) + grain;
                } else {
                    float bevel = Math.max(0, 1 - (toJoint - mortarHalfWidth) / 3f); // 1 at the joint, 0 three texels in
                    value = (colour ? 0.30f : 0.20f) + 0.18f * shade[brick] + grain - 0.08f * bevel;
                }
                if (colour) {
                    // Sandstone: warm bricks, pale mortar (brighter than the grey floor: the light map darkens them).
                    float r = mortar ? value : 0.44f + value, g = mortar ? value - 0.02f : 0.30f + 0.9f * value,
                            b = mortar ? value - 0.08f : 0.16f + 0.75f * value;
                    image.setRGB(x, y, rgb(r, g, b));
                } else {
                    image.getRaster().setSample(x, y, 0, channel(value));
                }
            }
        }
        return image;
    }

    /** Smooth value noise in 0..1 that repeats every {@code size} texels: a lattice of {@code cells} x {@code cells}, smoothstep between. */
    private static float[][] periodicNoise(int size, int cells, Random random) {
        float[][] lattice = new float[cells][cells];
        for (float[] row : lattice) for (int i = 0; i < cells; i++) row[i] = random.nextFloat();
        float[][] noise = new float[size][size];
        for (int y = 0; y < size; y++) {
            float v = y * cells / (float) size;
            int j = (int) v;
            float fy = smooth(v - j);
            for (int x = 0; x < size; x++) {
                float u = x * cells / (float) size;
                int i = (int) u;
                float fx = smooth(u - i);
                float a = lattice[j][i], b = lattice[j][(i + 1) % cells];
                float c = lattice[(j + 1) % cells][i], d = lattice[(j + 1) % cells][(i + 1) % cells];
                noise[y][x] = (a + (b - a) * fx) * (1 - fy) + (c + (d - c) * fx) * fy;
            }
        }
        return noise;
    }

    private static float smooth(float f) {
        return f * f * (3 - 2 * f);
    }

    // ---- the wrap-modes card ---------------------------------------------------------------------------

    /** The stripes' colours round the card's edge; none is orange, the colour of GL_CLAMP_TO_BORDER's border. */
    static final int[] EDGE_STRIPES = {0xd62828, 0xf7d21e, 0x2a9d3f, 0x1fb5d6, 0x2f4fc8, 0x9a3cc0};
    /** Stripes along each edge, and how deep the striped frame reaches into the card (in texels at 512). */
    static final int STRIPES_PER_EDGE = 16, FRAME_DEPTH = 40;

    /**
     * A card for the wrap modes: a frame of coloured stripes that cross the edge (so GL_CLAMP_TO_EDGE stretches
     * the edge texels into long coloured streaks, one per stripe, and the corner texels into four squares),
     * and inside it a big "F" and the s and t axes as arrows (so a mirrored copy reads backwards and a
     * repeated one does not).
     */
    public static BufferedImage wrapCard(int size) {
        BufferedImage image = new BufferedImage(size, size, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        float k = size / 512f;
        int depth = Math.round(FRAME_DEPTH * k), stripe = size / STRIPES_PER_EDGE;
        // The frame: stripes running across each edge, their colours stepping round the card.
        for (int i = 0; i < STRIPES_PER_EDGE; i++) {
            int x = i * stripe;
            fill(g, EDGE_STRIPES[i % EDGE_STRIPES.length], x, 0, stripe, depth); // top
            fill(g, EDGE_STRIPES[(i + 2) % EDGE_STRIPES.length], x, size - depth, stripe, depth); // bottom
            fill(g, EDGE_STRIPES[(i + 4) % EDGE_STRIPES.length], 0, x, depth, stripe); // left
            fill(g, EDGE_STRIPES[(i + 1) % EDGE_STRIPES.length], size - depth, x, depth, stripe); // right
        }
        // The card itself.
        fill(g, 0xf4efe2, depth, depth, size - 2 * depth, size - 2 * depth);
        g.setColor(new Color(0x2b2d42));
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, Math.round(300 * k)));
        g.drawString("F", Math.round(170 * k), Math.round(370 * k));
        // The axes: s to the right along the bottom, t up along the left, from the origin (0, 0) bottom-left.
        g.setColor(new Color(0xc1121f));
        g.setStroke(new BasicStroke(10 * k));
        int ox = Math.round(78 * k), oy = size - Math.round(78 * k), end = Math.round(400 * k);
        g.drawLine(ox, oy, ox + end - Math.round(20 * k), oy);
        g.drawLine(ox, oy, ox, oy - end + Math.round(20 * k));
        g.fill(arrowHead(ox + end, oy, 1, 0, 30 * k));
        g.fill(arrowHead(ox, oy - end, 0, -1, 30 * k));
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, Math.round(56 * k)));
        g.drawString("s", ox + end - Math.round(60 * k), oy - Math.round(22 * k));
        g.drawString("t", ox + Math.round(18 * k), oy - end + Math.round(40 * k));
        g.dispose();
        return image;
    }

    private static void fill(Graphics2D g, int rgb, int x, int y, int w, int h) {
        g.setColor(new Color(rgb));
        g.fillRect(x, y, w, h);
    }

    /** A triangle with its tip at (x, y), pointing along (dx, dy). */
    private static Polygon arrowHead(int x, int y, int dx, int dy, float length) {
        int l = Math.round(length), w = Math.round(length * 0.6f);
        Polygon p = new Polygon();
        p.addPoint(x, y);
        p.addPoint(x - dx * l - dy * w, y - dy * l + dx * w);
        p.addPoint(x - dx * l + dy * w, y - dy * l - dx * w);
        return p;
    }

    // ---- the studded normal map -----------------------------------------------------------------------

    /** The studs' height over their radius: steep enough that each stud has a clearly lit and a clearly dark side. */
    static final float STUD_HEIGHT = 0.6f;

    /**
     * A tangent-space normal map (OpenGL convention: red is +s, to the right; green is +t, up the image) of
     * {@code studs x studs} round studs on a flat plate, each the smooth bump h = H (1 - (r/R)^2)^2. Round
     * and symmetric, so a stud looks the same mirrored: only a wrong tangent frame can make it look dented.
     */
    public static BufferedImage studsNormalMap(int size, int studs) {
        BufferedImage image = new BufferedImage(size, size, BufferedImage.TYPE_INT_RGB);
        float cell = size / (float) studs, radius = 0.4f * cell, height = STUD_HEIGHT * radius;
        for (int y = 0; y < size; y++) {
            for (int x = 0; x < size; x++) {
                // (u, v) from the stud's centre in texels: u to the right, v up the image.
                float u = (x + 0.5f) % cell - cell / 2, v = cell / 2 - (y + 0.5f) % cell;
                float q = (u * u + v * v) / (radius * radius);
                float dhdu = 0, dhdv = 0;
                if (q < 1) {
                    // dh/dr = -4 H r / R^2 (1 - (r/R)^2), so dh/du = -4 H u / R^2 (1 - q), likewise v.
                    float f = -4 * height / (radius * radius) * (1 - q);
                    dhdu = f * u;
                    dhdv = f * v;
                }
                // A surface rising along u faces back against u: n = normalize(-dh/du, -dh/dv, 1).
                float nx = -dhdu, ny = -dhdv, nz = 1, l = (float) Math.sqrt(nx * nx + ny * ny + nz * nz);
                image.setRGB(x, y, rgb((nx / l + 1) / 2, (ny / l + 1) / 2, (nz / l + 1) / 2));
            }
        }
        return image;
    }

    // ---- pixels ---------------------------------------------------------------------------------------

    private static int channel(float value) {
        return Math.max(0, Math.min(255, Math.round(255 * value)));
    }

    private static int rgb(float r, float g, float b) {
        return channel(r) << 16 | channel(g) << 8 | channel(b);
    }
}
