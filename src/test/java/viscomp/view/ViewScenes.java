package viscomp.view;

import java.awt.image.BufferedImage;
import java.io.StringReader;
import java.nio.file.Path;
import java.util.function.BiPredicate;

import viscomp.raytrace.accel.Accelerator;
import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.camera.Camera;
import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.io.SceneReader;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.Scene;

/** The small scene the view tests drive, and where its objects and shadows fall, found by casting rays (not by guessing pixels). */
final class ViewScenes {
    private ViewScenes() {}

    /** A mirror and a glass sphere on a floor under one point light: every kind of ray, and a shadow under each sphere. */
    static final String MIRROR_AND_GLASS = """
            camera: {eye: [0, 1.2, 4], lookAt: [0, 0.5, 0], fov: 50}
            render: {width: 64, height: 48, maxDepth: 3, background: [0.3, 0.5, 0.8]}
            materials:
              floor: {ambient: 0.1, diffuse: 0.8, texture: {checker: {even: [0.9, 0.9, 0.9], odd: [0.4, 0.4, 0.4], size: 0.5}}}
              mirror: {diffuse: 0.1, reflective: 0.8}
              glass: {transparent: 0.9, ior: 1.5}
            lights:
              - point: {position: [0, 6, 0.5], color: 1}
            shapes:
              - plane: {normal: [0, 1, 0], material: floor, name: floor}
              - sphere: {center: [-0.6, 0.5, 0], radius: 0.5, material: mirror, name: mirror}
              - sphere: {center: [0.6, 0.5, 0], radius: 0.5, material: glass, name: glass}
            """;

    static Scene mirrorAndGlass() {
        return SceneReader.readYaml("mirror-and-glass.yaml", new StringReader(MIRROR_AND_GLASS), Path.of("."));
    }

    /** What the ray through pixel (x, y)'s centre sees first: the object's name, or "" for the background. */
    static String[][] objects(Scene scene) {
        Geometry g = new Geometry(scene);
        String[][] names = new String[g.height][g.width];
        for (int y = 0; y < g.height; y++) {
            for (int x = 0; x < g.width; x++) {
                Hit hit = g.hit(x, y);
                names[y][x] = hit.found() ? scene.objects().get(hit.shape).name() : "";
            }
        }
        return names;
    }

    /** Per pixel: whether it shows the floor at a point the light cannot see (something is between them). */
    static boolean[][] shadowedFloor(Scene scene, Vec3 light) {
        Geometry g = new Geometry(scene);
        boolean[][] shadowed = new boolean[g.height][g.width];
        for (int y = 0; y < g.height; y++) {
            for (int x = 0; x < g.width; x++) {
                Hit hit = g.hit(x, y);
                if (!hit.found() || !scene.objects().get(hit.shape).name().equals("floor")) continue;
                SurfacePoint p = new SurfacePoint();
                scene.shapes().get(hit.shape).surface(g.ray(x, y), hit, p);
                Vec3 toLight = light.minus(p.point);
                double d = toLight.length();
                Ray shadowRay = new Ray(p.point.plus(new Vec3(0, 1e-6, 0)), toLight.times(1 / d));
                shadowed[y][x] = g.accelerator.anyHit(shadowRay, 0, d, new Hit(), new RayCounters());
            }
        }
        return shadowed;
    }

    /** How many pixels of {@code a} and {@code b} differ where {@code where} holds, and how many there are. */
    static int[] changed(BufferedImage a, BufferedImage b, BiPredicate<Integer, Integer> where) {
        int changed = 0, count = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                if (!where.test(x, y)) continue;
                count++;
                if (a.getRGB(x, y) != b.getRGB(x, y)) changed++;
            }
        }
        return new int[] {changed, count};
    }

    private static final class Geometry {
        final int width, height;
        final Camera camera;
        final Accelerator accelerator;

        Geometry(Scene scene) {
            width = scene.settings().width();
            height = scene.settings().height();
            camera = scene.camera().camera(width, height);
            accelerator = Accelerators.build(AcceleratorKind.NONE, scene.shapes());
        }

        Ray ray(int x, int y) { return camera.ray(x + 0.5, y + 0.5); }

        Hit hit(int x, int y) {
            Hit hit = new Hit();
            accelerator.closestHit(ray(x, y), 0, hit, new RayCounters());
            return hit;
        }
    }
}
