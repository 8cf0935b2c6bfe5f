package viscomp.raytrace.io;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.Reader;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import viscomp.BadInputException;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.geometry.Sphere;
import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.geometry.TransformedShape;
import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.light.Attenuation;
import viscomp.raytrace.light.DirectionalLight;
import viscomp.raytrace.light.Light;
import viscomp.raytrace.light.PointLight;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.material.ShadingModel;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Transform;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.CameraSpec;
import viscomp.raytrace.scene.Quantization;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;
import viscomp.raytrace.scene.SceneObject;

/**
 * The scene format of the UCSD CSE167x / edX ray tracing assignment ({@code .test} files), read with that
 * course's semantics, which differ from the slides' in places:
 * <ul>
 *   <li>{@code camera} takes a vertical field of view (fovy);</li>
 *   <li>{@code translate}, {@code rotate}, {@code scale} right-multiply the current matrix (as OpenGL does)
 *       and apply to the geometry and lights that follow; {@code pushTransform}/{@code popTransform} save
 *       and restore it;</li>
 *   <li>materials ({@code ambient} default .2 .2 .2, {@code diffuse}, {@code specular}, {@code shininess},
 *       {@code emission}) and {@code attenuation} (default 1 0 0, point lights only) are state taken by what
 *       follows;</li>
 *   <li>the colour is ambient + emission + sum over visible lights of L / (c0 + c1 d + c2 d^2)
 *       (D max(N.L, 0) + S max(N.H, 0)^s), Blinn-Phong taken literally, plus S times the mirror-reflected
 *       colour up to {@code maxdepth} (default 5) bounces;</li>
 *   <li>bytes are (int) (255 c) after clamping (truncation), with no gamma.</li>
 * </ul>
 */
public final class Cse167Reader {
    private Cse167Reader() {}

    public static Scene read(String file, Reader text, SphereIntersector sphereForm) {
        return new Parser(file, sphereForm).parse(text);
    }

    private static final class Parser {
        private final String file;
        private final SphereIntersector sphereForm;
        private int line;
        private int width = -1, height = -1, maxDepth = 5;
        private CameraSpec camera;
        private int cameraLine;
        private Transform current = Transform.IDENTITY;
        private final Deque<Transform> stack = new ArrayDeque<>();
        private Color ambient = new Color(0.2, 0.2, 0.2), diffuse = Color.BLACK, specular = Color.BLACK, emission = Color.BLACK;
        private double shininess = 0; // the course's state starts at zero, except ambient
        private Attenuation attenuation = Attenuation.NONE;
        private int maxVerts = -1, maxVertNorms = -1;
        private final List<Vec3> vertices = new ArrayList<>();
        private final List<Vec3[]> vertexNormals = new ArrayList<>();
        private final List<Light> lights = new ArrayList<>();
        private final List<SceneObject> objects = new ArrayList<>();
        /** Triangles in world space, by material: each material's triangles become one mesh. */
        private final Map<MaterialKey, List<double[]>> flatTriangles = new LinkedHashMap<>();
        private final Map<MaterialKey, List<double[]>> smoothTriangles = new LinkedHashMap<>();
        private final Map<MaterialKey, Material> materials = new LinkedHashMap<>();

        private record MaterialKey(Color ambient, Color diffuse, Color specular, Color emission, double shininess) {}

        Parser(String file, SphereIntersector sphereForm) {
            this.file = file;
            this.sphereForm = sphereForm;
        }

        Scene parse(Reader text) {
            try (BufferedReader in = new BufferedReader(text)) {
                String raw;
                while ((raw = in.readLine()) != null) {
                    line++;
                    String s = raw.trim();
                    if (s.isEmpty() || s.startsWith("#")) continue;
                    command(s.split("\\s+"));
                }
            } catch (IOException e) {
                throw new BadInputException(file, line, "cannot read: " + e.getMessage(), e);
            }
            // A command that never came: the position is the end of the file, where it was still missing.
            int end = Math.max(1, line);
            if (width < 0) throw new BadInputException(file, end, "no 'size width height' command by the end of the file");
            if (camera == null) throw new BadInputException(file, end, "no 'camera' command by the end of the file");
            try {
                camera.validate(width, height);
            } catch (IllegalArgumentException e) {
                throw new BadInputException(file, cameraLine, e.getMessage());
            }
            long dropped = 0;
            dropped += meshes(flatTriangles, false);
            dropped += meshes(smoothTriangles, true);
            // The course's renderer: Blinn-Phong with the highlight not gated by N.L, truncated bytes, no dispersion.
            RenderSettings settings = RenderSettings.builder().size(width, height).set(RenderKey.MAX_DEPTH, maxDepth)
                    .set(RenderKey.SHADING, ShadingModel.BLINN_PHONG).set(RenderKey.SPECULAR_NEEDS_LIT_SIDE, false)
                    .set(RenderKey.QUANTIZATION, Quantization.TRUNCATE).set(RenderKey.WAVELENGTH_BANDS, 1)
                    .set(RenderKey.SPHERE_INTERSECTOR, sphereForm).build();
            return new Scene(file, camera, settings, objects, lights, null, dropped);
        }

        private long meshes(Map<MaterialKey, List<double[]>> byMaterial, boolean smooth) {
            long dropped = 0;
            for (Map.Entry<MaterialKey, List<double[]>> e : byMaterial.entrySet()) {
                List<double[]> tris = e.getValue();
                int n = tris.size();
                double[] positions = new double[9 * n];
                double[] normals = smooth ? new double[9 * n] : null;
                int[] indices = new int[3 * n];
                for (int k = 0; k < n; k++) {
                    System.arraycopy(tris.get(k), 0, positions, 9 * k, 9);
                    if (smooth) System.arraycopy(tris.get(k), 9, normals, 9 * k, 9);
                    for (int j = 0; j < 3; j++) indices[3 * k + j] = 3 * k + j;
                }
                TriangleMesh mesh = new TriangleMesh(positions, indices, normals, null, Transform.IDENTITY);
                dropped += mesh.droppedTriangles();
                if (mesh.triangleCount() > 0) objects.add(new SceneObject("triangles", mesh, materials.get(e.getKey())));
            }
            return dropped;
        }

        /** One command: its name, then its values. */
        private void command(String[] t) {
            switch (t[0]) {
                case "size" -> size(t);
                case "maxdepth" -> maxDepth(t);
                case "output" -> args(t, 1); // the file name the course wrote; here --out decides
                case "camera" -> camera(t);
                case "sphere" -> sphere(t);
                case "maxverts" -> {
                    args(t, 1);
                    maxVerts = integer(t[1], "maxverts");
                }
                case "maxvertnorms" -> {
                    args(t, 1);
                    maxVertNorms = integer(t[1], "maxvertnorms");
                }
                case "vertex" -> vertex(t);
                case "vertexnormal" -> vertexNormal(t);
                case "tri" -> triangle(t);
                case "trinormal" -> smoothTriangle(t);
                case "translate", "rotate", "scale" -> transform(t);
                case "pushTransform" -> {
                    args(t, 0);
                    stack.push(current);
                }
                case "popTransform" -> {
                    args(t, 0);
                    if (stack.isEmpty()) throw bad("popTransform without a matching pushTransform");
                    current = stack.pop();
                }
                case "directional", "point", "attenuation" -> light(t);
                case "ambient", "diffuse", "specular", "emission", "shininess" -> material(t);
                default -> throw bad("unknown command '" + t[0] + "'; expected one of size, output, maxdepth, camera, sphere, maxverts, "
                        + "vertex, tri, maxvertnorms, vertexnormal, trinormal, translate, rotate, scale, pushTransform, popTransform, "
                        + "directional, point, attenuation, ambient, diffuse, specular, shininess, emission");
            }
        }

        private void size(String[] t) {
            args(t, 2);
            width = integer(t[1], "width");
            height = integer(t[2], "height");
            if (width < 1 || height < 1 || width > 16384 || height > 16384) throw bad("size must be 1 to 16384 pixels on each side");
        }

        private void maxDepth(String[] t) {
            args(t, 1);
            maxDepth = integer(t[1], "maxdepth");
            if (maxDepth < 0 || maxDepth > RenderSettings.MAX_DEPTH_LIMIT) {
                throw bad("maxdepth must be 0 to " + RenderSettings.MAX_DEPTH_LIMIT);
            }
        }

        /** camera eye(3) center(3) up(3) fovy. */
        private void camera(String[] t) {
            args(t, 10);
            double fovy = number(t[10], "fovy");
            camera = new CameraSpec(vec(t, 1), vec(t, 4), vec(t, 7), fovy, FovAxis.VERTICAL);
            cameraLine = line;
            if (!(fovy > 0 && fovy < 180)) throw bad("fovy must be between 0 and 180 degrees, not " + t[10]);
        }

        /** A sphere under the current transform: a sphere still if that only moves and scales it uniformly. */
        private void sphere(String[] t) {
            args(t, 4);
            double r = number(t[4], "radius");
            if (!(r > 0)) throw bad("a sphere's radius must be positive, not " + t[4]);
            Vec3 c = vec(t, 1);
            Shape shape;
            if (current.isTranslationAndUniformScale()) {
                shape = new Sphere(current.point(c), r * current.get(0, 0), sphereForm);
            } else {
                shape = new TransformedShape(new Sphere(c, r, sphereForm), current);
            }
            objects.add(new SceneObject("sphere", shape, material()));
        }

        private void vertex(String[] t) {
            args(t, 3);
            if (maxVerts >= 0 && vertices.size() >= maxVerts) throw bad("more vertices than maxverts " + maxVerts);
            vertices.add(vec(t, 1));
        }

        private void vertexNormal(String[] t) {
            args(t, 6);
            if (maxVertNorms >= 0 && vertexNormals.size() >= maxVertNorms) {
                throw bad("more vertex normals than maxvertnorms " + maxVertNorms);
            }
            vertexNormals.add(new Vec3[] {vec(t, 1), vec(t, 4)});
        }

        /** A flat triangle of three vertices, in world space (the current transform applied). */
        private void triangle(String[] t) {
            args(t, 3);
            double[] tri = new double[9];
            for (int j = 0; j < 3; j++) put(tri, 3 * j, current.point(vertices.get(index(t[1 + j], vertices.size(), "tri"))));
            flatTriangles.computeIfAbsent(materialKey(), k -> new ArrayList<>()).add(tri);
        }

        /** A triangle of three vertices with normals: positions, then the normals by the inverse transpose, normalised. */
        private void smoothTriangle(String[] t) {
            args(t, 3);
            double[] tri = new double[18];
            for (int j = 0; j < 3; j++) {
                Vec3[] vn = vertexNormals.get(index(t[1 + j], vertexNormals.size(), "trinormal"));
                put(tri, 3 * j, current.point(vn[0]));
                put(tri, 9 + 3 * j, current.normal(vn[1]).normalized());
            }
            smoothTriangles.computeIfAbsent(materialKey(), k -> new ArrayList<>()).add(tri);
        }

        private static void put(double[] a, int o, Vec3 v) {
            a[o] = v.x();
            a[o + 1] = v.y();
            a[o + 2] = v.z();
        }

        /** translate, rotate and scale right-multiply the current matrix, as OpenGL does. */
        private void transform(String[] t) {
            Transform step;
            if (t[0].equals("rotate")) {
                args(t, 4);
                Vec3 axis = vec(t, 1);
                if (!(axis.length() > 0)) throw bad("a rotation axis of length zero has no direction");
                step = Transform.rotate(axis, number(t[4], "angle"));
            } else {
                args(t, 3);
                double x = number(t[1], "x"), y = number(t[2], "y"), z = number(t[3], "z");
                try {
                    step = t[0].equals("translate") ? Transform.translate(x, y, z) : Transform.scale(x, y, z);
                } catch (IllegalArgumentException e) {
                    throw bad(e.getMessage());
                }
            }
            current = current.times(step);
        }

        /** directional and point lights (under the current transform), and the attenuation of the point lights that follow. */
        private void light(String[] t) {
            switch (t[0]) {
                case "directional" -> {
                    args(t, 6);
                    Vec3 dir = current.vector(vec(t, 1));
                    if (!(dir.length() > 0)) throw bad("a directional light needs a non-zero direction");
                    lights.add(new DirectionalLight(dir, color(t, 4)));
                }
                case "point" -> {
                    args(t, 6);
                    lights.add(new PointLight(current.point(vec(t, 1)), color(t, 4), attenuation));
                }
                default -> {
                    args(t, 3);
                    try {
                        attenuation = new Attenuation(number(t[1], "constant"), number(t[2], "linear"), number(t[3], "quadratic"));
                    } catch (IllegalArgumentException e) {
                        throw bad(e.getMessage());
                    }
                }
            }
        }

        /** The material state that the geometry after it takes. */
        private void material(String[] t) {
            if (t[0].equals("shininess")) {
                args(t, 1);
                shininess = number(t[1], "shininess");
                if (shininess < 0) throw bad("shininess must not be negative");
                return;
            }
            args(t, 3);
            Color c = color(t, 1);
            switch (t[0]) {
                case "ambient" -> ambient = c;
                case "diffuse" -> diffuse = c;
                case "specular" -> specular = c;
                default -> emission = c;
            }
        }

        private MaterialKey materialKey() {
            MaterialKey key = new MaterialKey(ambient, diffuse, specular, emission, shininess);
            materials.computeIfAbsent(key, k -> Material.builder("material-" + (materials.size() + 1))
                    .ambient(k.ambient()).diffuse(k.diffuse()).specular(k.specular()).emission(k.emission()).shininess(k.shininess())
                    .reflective(k.specular()) // the course's mirror reflection is weighted by the specular colour
                    .build());
            return key;
        }

        private Material material() { return materials.get(materialKey()); }

        private void args(String[] t, int n) {
            if (t.length - 1 != n) throw bad("'" + t[0] + "' takes " + n + " value" + (n == 1 ? "" : "s") + ", found " + (t.length - 1));
        }

        private BadInputException bad(String problem) { return new BadInputException(file, line, problem); }

        private double number(String s, String what) { return MeshReaders.number(s, file, line, what); }

        private int integer(String s, String what) { return MeshReaders.integer(s, file, line, what); }

        private Vec3 vec(String[] t, int from) {
            return new Vec3(number(t[from], "x"), number(t[from + 1], "y"), number(t[from + 2], "z"));
        }

        private Color color(String[] t, int from) {
            Color c = new Color(number(t[from], "red"), number(t[from + 1], "green"), number(t[from + 2], "blue"));
            if (c.r() < 0 || c.g() < 0 || c.b() < 0) throw bad("colour values must not be negative");
            return c;
        }

        private int index(String s, int count, String what) {
            int i = integer(s, what + " index");
            if (i < 0 || i >= count) throw bad(what + " index " + i + " is out of range: " + count + " vertices defined so far");
            return i;
        }
    }

}
