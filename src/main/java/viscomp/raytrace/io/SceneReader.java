package viscomp.raytrace.io;

import java.io.IOException;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;

import viscomp.BadInputException;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.geometry.Plane;
import viscomp.raytrace.geometry.Polygon;
import viscomp.raytrace.geometry.Quad;
import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.geometry.Sphere;
import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.geometry.TransformedShape;
import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.io.YamlNode.YamlList;
import viscomp.raytrace.io.YamlNode.YamlMap;
import viscomp.raytrace.light.AreaLight;
import viscomp.raytrace.light.Attenuation;
import viscomp.raytrace.light.DirectionalLight;
import viscomp.raytrace.light.Light;
import viscomp.raytrace.light.PointLight;
import viscomp.raytrace.material.BumpMap;
import viscomp.raytrace.material.CheckerTexture;
import viscomp.raytrace.material.HeightField;
import viscomp.raytrace.material.Fresnel;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.material.RefractiveIndex;
import viscomp.raytrace.material.Texture;
import viscomp.raytrace.material.WaveHeights;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Transform;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.CameraSpec;
import viscomp.raytrace.scene.Fog;
import viscomp.raytrace.scene.RenderKey;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;
import viscomp.raytrace.scene.SceneObject;

/**
 * Reads a scene file in YAML (the schema is in the README, with a commented example). Every complaint names
 * the file and line: an unknown key, a missing mesh, a negative radius, a zero up vector, a look direction
 * parallel to up, a reference to a material that is not defined.
 */
public final class SceneReader {
    private SceneReader() {}

    /** Reads a scene file: YAML ({@code .yaml}, {@code .yml}) or CSE167 ({@code .test}). */
    public static Scene read(Path file) {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new BadInputException(file, "scene file not found");
        } catch (IOException e) {
            throw new BadInputException(file, "cannot read the scene: " + e.getMessage(), e);
        }
        Path dir = file.toAbsolutePath().getParent();
        if (name.endsWith(".test")) return Cse167Reader.read(file.toString(), new java.io.StringReader(text), SphereIntersector.GEOMETRIC);
        if (name.endsWith(".yaml") || name.endsWith(".yml")) return readYaml(file.toString(), new java.io.StringReader(text), dir);
        throw new BadInputException(file, "unknown scene format; expected a .yaml (or .yml) scene or a CSE167 .test file");
    }

    /** Reads YAML from {@code text}; relative file names (meshes, images) are resolved against {@code baseDir}. */
    public static Scene readYaml(String name, Reader text, Path baseDir) {
        return new Builder(name, baseDir).scene(YamlReader.read(name, text).asMap("the scene"));
    }

    private static final Set<String> TOP = Set.of("camera", "render", "fog", "materials", "lights", "shapes");

    private static final class Builder {
        private final String file;
        private final Path baseDir;
        private final Map<String, Material> materials = new LinkedHashMap<>();
        private final List<SceneObject> objects = new ArrayList<>();
        /** The {@code render:} block's: how spheres and triangles are intersected, how image textures are decoded. */
        private RenderSettings settings = RenderSettings.defaults();
        private long dropped;

        Builder(String file, Path baseDir) {
            this.file = file;
            this.baseDir = baseDir;
        }

        Scene scene(YamlMap root) {
            if (root.has("render")) settings = settings(root.get("render").asMap("render"));
            CameraSpec camera = camera(root.get("camera").asMap("camera"), settings);
            Fog fog = null;
            if (root.has("fog")) {
                YamlMap f = root.get("fog").asMap("fog");
                try {
                    fog = new Fog(f.getColor("color", Color.gray(0.5)), f.get("density").asDouble("density"));
                } catch (IllegalArgumentException e) {
                    throw f.error(e.getMessage());
                }
                f.finish("fog", Set.of("color", "density"));
            }
            if (root.has("materials")) {
                YamlMap m = root.get("materials").asMap("materials");
                for (String key : m.keys()) materials.put(key, material(key, m.get(key).asMap("material '" + key + "'")));
            }
            List<Light> lights = new ArrayList<>();
            if (root.has("lights")) for (YamlNode n : root.get("lights").asList("lights").items()) lights.add(light(n));
            if (root.has("shapes")) {
                for (YamlNode n : root.get("shapes").asList("shapes").items()) shape(n, Transform.IDENTITY, Material.DEFAULT);
            }
            root.finish("the scene", TOP);
            return new Scene(file, camera, settings, objects, lights, fog, dropped);
        }

        // ---- camera and settings

        private CameraSpec camera(YamlMap c, RenderSettings s) {
            FovAxis axis = c.getEnum("fovAxis", FovAxis.class, FovAxis.HORIZONTAL);
            CameraSpec spec = new CameraSpec(c.get("eye").asVec3("eye"), c.get("lookAt").asVec3("lookAt"),
                    c.has("up") ? c.get("up").asVec3("up") : Vec3.Y, c.getDouble("fov", 45), axis);
            c.finish("camera", Set.of("eye", "lookAt", "up", "fov", "fovAxis"));
            try {
                spec.validate(s.width(), s.height());
            } catch (IllegalArgumentException e) {
                throw c.error("camera: " + e.getMessage());
            }
            return spec;
        }

        /** The {@code render:} block: every key of {@link RenderKey#ALL}, each optional. */
        private static RenderSettings settings(YamlMap r) {
            RenderSettings.Builder b = RenderSettings.builder();
            try {
                for (RenderKey<?> key : RenderKey.ALL) read(r, key, b);
                RenderSettings s = b.build();
                r.finish("render", RenderKey.names());
                return s;
            } catch (IllegalArgumentException e) {
                throw r.error("render: " + e.getMessage());
            }
        }

        /** Sets {@code key} from the block if it is there (a seed is read as an int, as it always was). */
        private static <T> void read(YamlMap r, RenderKey<T> key, RenderSettings.Builder b) {
            YamlNode n = r.opt(key.name());
            if (n == null) return;
            Class<T> type = key.type();
            Object value;
            if (type == Integer.class) value = n.asInt(key.name());
            else if (type == Long.class) value = (long) n.asInt(key.name());
            else if (type == Double.class) value = n.asDouble(key.name());
            else if (type == Boolean.class) value = n.asBoolean(key.name());
            else if (type == Color.class) value = n.asColor(key.name());
            else value = r.getEnum(key.name(), type.asSubclass(Enum.class), null);
            b.set(key, type.cast(value));
        }

        // ---- materials

        private static final Set<String> MATERIAL_KEYS = Set.of("ambient", "diffuse", "specular", "shininess", "emission", "reflective",
                "transparent", "ior", "fresnel", "absorption", "texture", "bump");

        private Material material(String name, YamlMap m) {
            Material.Builder b = Material.builder(name);
            try {
                b.ambient(m.getColor("ambient", Color.BLACK)).diffuse(m.getColor("diffuse", Color.BLACK))
                        .specular(m.getColor("specular", Color.BLACK)).shininess(m.getDouble("shininess", 1))
                        .emission(m.getColor("emission", Color.BLACK)).reflective(m.getColor("reflective", Color.BLACK))
                        .transparent(m.getColor("transparent", Color.BLACK)).fresnel(fresnel(m.opt("fresnel")));
                YamlNode ior = m.opt("ior");
                if (ior != null) b.ior(refractiveIndex(ior));
                YamlNode absorption = m.opt("absorption");
                if (absorption != null) absorption(absorption.asMap("absorption"), b);
                YamlNode tex = m.opt("texture");
                if (tex != null) b.texture(texture(tex.asMap("texture")));
                YamlNode bump = m.opt("bump");
                if (bump != null) b.bump(bump(bump.asMap("bump")));
            } catch (IllegalArgumentException e) {
                throw m.error("material '" + name + "': " + e.getMessage());
            }
            m.finish("material '" + name + "'", MATERIAL_KEYS);
            return b.build();
        }

        /** {@code fresnel: schlick | exact | none}; true (Schlick's) and false (none) as before the exact form existed. */
        private static Fresnel.Form fresnel(YamlNode n) {
            if (n == null) return Fresnel.Form.NONE;
            String text = n.asString("fresnel");
            if (text.equals("true")) return Fresnel.Form.SCHLICK;
            if (text.equals("false")) return Fresnel.Form.NONE;
            for (Fresnel.Form f : Fresnel.Form.values()) if (f.id().equals(text)) return f;
            throw n.error("fresnel: expected schlick, exact or none (true is schlick, false none), found '" + text + "'");
        }

        /** {@code absorption: {color: [r, g, b], distance: d}}: Beer-Lambert, what is left of white light after d inside. */
        private static void absorption(YamlMap a, Material.Builder b) {
            Color left = a.get("color").asColor("absorption color");
            double distance = a.get("distance").asDouble("absorption distance");
            try {
                b.absorption(left, distance);
            } catch (IllegalArgumentException e) {
                throw a.error(e.getMessage());
            }
            a.finish("absorption", Set.of("color", "distance"));
        }

        private RefractiveIndex refractiveIndex(YamlNode n) {
            try {
                if (n instanceof YamlMap m) {
                    YamlList c = m.get("cauchy").asList("cauchy [A, B]");
                    if (c.size() != 2) throw c.error("cauchy: expected [A, B] (n = A + B / lambda^2, lambda in micrometres)");
                    RefractiveIndex r = new RefractiveIndex(c.get(0).asDouble("cauchy A"), c.get(1).asDouble("cauchy B"));
                    m.finish("ior", Set.of("cauchy"));
                    return r;
                }
                return RefractiveIndex.constant(n.asDouble("ior"));
            } catch (IllegalArgumentException e) {
                throw n.error("ior: " + e.getMessage());
            }
        }

        private Texture texture(YamlMap t) {
            if (t.has("checker")) {
                YamlMap c = t.get("checker").asMap("checker");
                Texture tex;
                try {
                    tex = new CheckerTexture(c.getColor("even", Color.WHITE), c.getColor("odd", Color.BLACK), c.getDouble("size", 1));
                } catch (IllegalArgumentException e) {
                    throw c.error("checker: " + e.getMessage());
                }
                c.finish("checker", Set.of("even", "odd", "size"));
                t.finish("texture", Set.of("checker"));
                return tex;
            }
            if (t.has("image")) {
                Texture tex = ImageTextures.texture(t.get("image").asMap("image"), baseDir, settings.encoding());
                t.finish("texture", Set.of("image"));
                return tex;
            }
            throw t.error("texture: expected 'checker' or 'image'");
        }

        private BumpMap bump(YamlMap b) {
            double scale = b.getDouble("scale", 1);
            HeightField heights;
            if (b.has("waves")) {
                YamlMap w = b.get("waves").asMap("waves");
                try {
                    heights = new WaveHeights(w.getDouble("frequency", 8));
                } catch (IllegalArgumentException e) {
                    throw w.error("waves: " + e.getMessage());
                }
                w.finish("waves", Set.of("frequency"));
            } else if (b.has("image")) {
                heights = ImageTextures.heights(b.get("image").asMap("image"), baseDir);
            } else {
                throw b.error("bump: expected 'waves' or 'image' (a height map)");
            }
            b.finish("bump", Set.of("waves", "image", "scale"));
            return new BumpMap(heights, scale);
        }

        // ---- lights

        private Light light(YamlNode node) {
            YamlMap entry = node.asMap("a light");
            if (entry.keys().size() != 1) {
                throw entry.error("a light is one of point, directional or area (one key), found " + entry.keys());
            }
            String kind = entry.keys().iterator().next();
            YamlMap l = entry.get(kind).asMap(kind + " light");
            try {
                Light light = switch (kind) {
                    case "point" -> {
                        PointLight p = new PointLight(l.get("position").asVec3("position"), l.getColor("color", Color.WHITE),
                                attenuation(l));
                        l.finish("point light", Set.of("position", "color", "attenuation"));
                        yield p;
                    }
                    case "directional" -> {
                        DirectionalLight d = new DirectionalLight(l.get("direction").asVec3("direction"), l.getColor("color", Color.WHITE));
                        l.finish("directional light", Set.of("direction", "color"));
                        yield d;
                    }
                    case "area" -> {
                        AreaLight a = new AreaLight(l.get("corner").asVec3("corner"), l.get("edgeU").asVec3("edgeU"),
                                l.get("edgeV").asVec3("edgeV"), l.getColor("color", Color.WHITE), attenuation(l), l.getInt("samples", 4));
                        l.finish("area light", Set.of("corner", "edgeU", "edgeV", "color", "attenuation", "samples"));
                        yield a;
                    }
                    default -> throw entry.error("unknown light '" + kind + "'; expected point, directional or area");
                };
                return light;
            } catch (IllegalArgumentException e) {
                throw l.error(kind + " light: " + e.getMessage());
            }
        }

        private Attenuation attenuation(YamlMap l) {
            YamlNode a = l.opt("attenuation");
            if (a == null) return Attenuation.NONE;
            YamlList list = a.asList("attenuation [constant, linear, quadratic]");
            if (list.size() != 3) throw a.error("attenuation: expected [constant, linear, quadratic]");
            try {
                return new Attenuation(list.get(0).asDouble("constant"), list.get(1).asDouble("linear"), list.get(2).asDouble("quadratic"));
            } catch (IllegalArgumentException e) {
                throw a.error(e.getMessage());
            }
        }

        // ---- shapes

        private static final Set<String> SHAPES = Set.of("sphere", "plane", "triangle", "quad", "polygon", "mesh", "group");

        private void shape(YamlNode node, Transform parent, Material inherited) {
            YamlMap entry = node.asMap("a shape");
            if (entry.keys().size() != 1) throw entry.error("a shape is one of " + SHAPES + " (one key), found " + entry.keys());
            String kind = entry.keys().iterator().next();
            YamlMap s = entry.get(kind).asMap(kind);
            Transform toWorld = parent.times(transform(s));
            Material material = inherited;
            YamlNode mat = s.opt("material");
            if (mat != null) {
                String name = mat.asString("material");
                material = materials.get(name);
                if (material == null) throw mat.error("material '" + name + "' is not defined; defined: " + materials.keySet());
            }
            String name = s.has("name") ? s.get("name").asString("name") : kind;
            try {
                switch (kind) {
                    case "sphere" -> {
                        Vec3 c = s.has("center") ? s.get("center").asVec3("center") : Vec3.ZERO;
                        double r = s.getDouble("radius", 1);
                        if (!(r > 0)) throw s.error("sphere: radius must be positive, not " + r);
                        Shape sphere = toWorld.isTranslationAndUniformScale()
                                ? new Sphere(toWorld.point(c), r * toWorld.get(0, 0), settings.sphereIntersector())
                                : new TransformedShape(new Sphere(c, r, settings.sphereIntersector()), toWorld);
                        add(name, sphere, material);
                        s.finish("sphere", Set.of("center", "radius", "material", "transform", "name"));
                    }
                    case "plane" -> {
                        // P.N + D = 0, given as normal and offset D, or as normal and a point on it.
                        Vec3 n = s.get("normal").asVec3("normal");
                        Vec3 p = s.has("point") ? s.get("point").asVec3("point") : null;
                        double d = s.getDouble("offset", 0);
                        if (!(n.length() > 0)) throw s.error("plane: the normal has zero length");
                        Vec3 point = p != null ? p : n.times(-d / n.lengthSquared());
                        add(name, Plane.through(toWorld.point(point), toWorld.normal(n)), material);
                        s.finish("plane", Set.of("normal", "offset", "point", "material", "transform", "name"));
                    }
                    case "triangle" -> {
                        List<Vec3> v = points(s, "vertices", 3, toWorld);
                        double[] pos = new double[9];
                        for (int i = 0; i < 3; i++) {
                            pos[3 * i] = v.get(i).x();
                            pos[3 * i + 1] = v.get(i).y();
                            pos[3 * i + 2] = v.get(i).z();
                        }
                        double[] uv = null;
                        if (s.has("uvs")) {
                            YamlList l = s.get("uvs").asList("uvs");
                            if (l.size() != 3) throw l.error("uvs: expected 3 pairs [s, t]");
                            uv = new double[6];
                            for (int i = 0; i < 3; i++) {
                                YamlList st = l.get(i).asList("uv");
                                if (st.size() != 2) throw st.error("expected [s, t]");
                                uv[2 * i] = st.get(0).asDouble("s");
                                uv[2 * i + 1] = st.get(1).asDouble("t");
                            }
                        }
                        TriangleMesh mesh = new TriangleMesh(pos, new int[] {0, 1, 2}, null, uv, Transform.IDENTITY)
                                .withIntersector(settings.triangleIntersector());
                        if (mesh.triangleCount() == 0) dropped++;
                        else add(name, mesh, material);
                        s.finish("triangle", Set.of("vertices", "uvs", "material", "transform", "name"));
                    }
                    case "quad" -> {
                        add(name, new Quad(points(s, "corners", 4, toWorld)), material);
                        s.finish("quad", Set.of("corners", "material", "transform", "name"));
                    }
                    case "polygon" -> {
                        add(name, new Polygon(points(s, "vertices", -1, toWorld)), material);
                        s.finish("polygon", Set.of("vertices", "material", "transform", "name"));
                    }
                    case "mesh" -> {
                        mesh(s, name, toWorld, material);
                        s.finish("mesh", Set.of("file", "materials", "smooth", "material", "transform", "name"));
                    }
                    case "group" -> {
                        for (YamlNode child : s.get("shapes").asList("shapes").items()) shape(child, toWorld, material);
                        s.finish("group", Set.of("shapes", "material", "transform", "name"));
                    }
                    default -> throw entry.error("unknown shape '" + kind + "'; expected one of " + SHAPES);
                }
            } catch (IllegalArgumentException e) {
                throw s.error(kind + ": " + e.getMessage());
            }
        }

        private void add(String name, Shape shape, Material material) { objects.add(new SceneObject(name, shape, material)); }

        private void mesh(YamlMap s, String name, Transform toWorld, Material material) {
            YamlNode fileNode = s.get("file");
            Path path = baseDir.resolve(fileNode.asString("file"));
            if (!Files.isRegularFile(path)) throw fileNode.error("mesh file not found: " + path);
            MeshData data = MeshReaders.read(path);
            // smooth: the file's vertex normals, or normals averaged from the faces when it has none; false: flat.
            boolean smooth = s.getBoolean("smooth", true);
            if (smooth) data = data.withComputedNormals();
            Map<String, Material> byPart = new LinkedHashMap<>();
            YamlNode partMaterials = s.opt("materials");
            if (partMaterials != null) {
                YamlMap pm = partMaterials.asMap("materials (the file's material names to this scene's)");
                for (String key : pm.keys()) {
                    String sceneName = pm.get(key).asString(key);
                    Material m = materials.get(sceneName);
                    if (m == null) throw pm.get(key).error("material '" + sceneName + "' is not defined; defined: " + materials.keySet());
                    byPart.put(key, m);
                }
                pm.finish("materials", byPart.keySet());
            }
            for (MeshData.Part part : data.parts()) {
                double[] normals = smooth ? data.normals() : null;
                TriangleMesh mesh = new TriangleMesh(data.positions(), part.triangles(), normals, data.uvs(), toWorld)
                        .withIntersector(settings.triangleIntersector());
                dropped += mesh.droppedTriangles();
                if (mesh.triangleCount() == 0) continue;
                String partName = part.materialName();
                Material m = partName != null && byPart.containsKey(partName) ? byPart.get(partName) : material;
                add(part.materialName() == null ? name : name + "/" + part.materialName(), mesh, m);
            }
        }

        private List<Vec3> points(YamlMap s, String key, int count, Transform toWorld) {
            YamlList l = s.get(key).asList(key);
            if (count > 0 && l.size() != count) throw l.error(key + ": expected " + count + " points, found " + l.size());
            List<Vec3> points = new ArrayList<>();
            for (YamlNode n : l.items()) points.add(toWorld.point(n.asVec3("a point of " + key)));
            return points;
        }

        /**
         * The shape's {@code transform}: a list of steps applied to the shape in the order written
         * (so [scale, rotate, translate] scales first), each one of translate [x, y, z],
         * rotate {axis: [x, y, z], degrees: a}, scale [x, y, z] (or one number).
         */
        private Transform transform(YamlMap s) {
            YamlNode t = s.opt("transform");
            if (t == null) return Transform.IDENTITY;
            Transform m = Transform.IDENTITY;
            for (YamlNode stepNode : t.asList("transform (a list of translate, rotate, scale)").items()) {
                YamlMap step = stepNode.asMap("a transform step");
                if (step.keys().size() != 1) {
                    throw step.error("a transform step is one of translate, rotate, scale (one key), found " + step.keys());
                }
                String kind = step.keys().iterator().next();
                YamlNode v = step.get(kind);
                Transform next;
                try {
                    next = switch (kind) {
                        case "translate" -> {
                            Vec3 d = v.asVec3("translate");
                            yield Transform.translate(d.x(), d.y(), d.z());
                        }
                        case "scale" -> {
                            if (v instanceof YamlList) {
                                Vec3 f = v.asVec3("scale");
                                yield Transform.scale(f.x(), f.y(), f.z());
                            }
                            double f = v.asDouble("scale");
                            yield Transform.scale(f, f, f);
                        }
                        case "rotate" -> {
                            YamlMap r = v.asMap("rotate {axis: [x, y, z], degrees: a}");
                            Transform rot = Transform.rotate(r.get("axis").asVec3("axis"), r.get("degrees").asDouble("degrees"));
                            r.finish("rotate", Set.of("axis", "degrees"));
                            yield rot;
                        }
                        default -> throw step.error("unknown transform step '" + kind + "'; expected translate, rotate or scale");
                    };
                } catch (IllegalArgumentException e) {
                    throw v.error(kind + ": " + e.getMessage());
                }
                m = next.times(m);
            }
            return m;
        }
    }
}
