package viscomp.versus;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.IntStream;

import viscomp.gl.GeneratedMesh;
import viscomp.raytrace.accel.Accelerator;
import viscomp.raytrace.accel.Accelerators;
import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.geometry.TriangleIntersector;
import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Transform;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.render.SecondaryRays;
import viscomp.raytrace.scene.OriginOffset;
import viscomp.texture.ShadowMapLab;
import viscomp.texture.ShadowMapScene;

/**
 * The ray tracer's exact hard shadow of the shadow-map lab's scene, pixel by pixel: for the lab's camera ray through
 * each pixel ({@link ShadowMapScene#cameraRay}) the first surface, through the same triangles the lab draws (floor,
 * boxes, the sphere's {@link ShadowMapLab#SPHERE_SLICES} x {@link ShadowMapLab#SPHERE_STACKS} tessellation), then one
 * shadow ray from it to the light (watertight triangle test, error-bound offset). What a shadow map approximates.
 */
public final class ExactShadowRays {
    private ExactShadowRays() {}

    /** What the ray tracer sees in a pixel. Outside the light's frustum the lab shadows nothing by design. */
    public enum Truth {
        NO_SURFACE, OUTSIDE_FRUSTUM, LIT, SHADOWED
    }

    /**
     * Per pixel (index y * width + x, y from the top): the truth, the kind of object (null: none), and for a surface its point and unit
     * normal (the floor's and the boxes' faces as drawn; a sphere's exact normal, as the lab's interpolated normals
     * approximate it).
     */
    public record Picture(int width, int height, Truth[] truth, ShadowMapScene.Kind[] kind, Vec3[] point, Vec3[] normal) {
        public Truth truth(int x, int y) {
            return truth[y * width + x];
        }
    }

    /** The exact shadows of {@code scene} at width x height. */
    public static Picture trace(ShadowMapScene scene, int width, int height) {
        List<Shape> shapes = new ArrayList<>();
        List<ShadowMapScene.Kind> kinds = new ArrayList<>();
        List<ShadowMapScene.Ball> balls = new ArrayList<>();
        triangles(scene, shapes, kinds, balls);
        Accelerator accelerator = Accelerators.build(Accelerators.best(), shapes);
        SecondaryRays secondary = new SecondaryRays(OriginOffset.ERROR_BOUND, SecondaryRays.EPSILON);
        ShadowMapScene.PointLight light = scene.light();
        Vec3 lightAt = light.position();
        // The light's frustum: a square perspective view from the light towards its target, up +y.
        Vec3 forward = light.target().minus(lightAt).normalized();
        Vec3 right = forward.cross(Vec3.Y).normalized();
        Vec3 up = right.cross(forward);
        double tanHalf = Math.tan(Math.toRadians(light.fovYDegrees()) / 2);
        Vec3 eye = scene.camera().eye();
        Truth[] truth = new Truth[width * height];
        Vec3[] points = new Vec3[width * height], normals = new Vec3[width * height];
        ShadowMapScene.Kind[] kind = new ShadowMapScene.Kind[width * height];
        IntStream.range(0, height).parallel().forEach(y -> {
            RayCounters counters = new RayCounters();
            Hit hit = new Hit(), scratch = new Hit();
            SurfacePoint s = new SurfacePoint();
            for (int x = 0; x < width; x++) {
                int i = y * width + x;
                Ray ray = new Ray(eye, scene.cameraRay(x, y, width, height));
                if (!accelerator.closestHit(ray, 0, hit.reset(Double.POSITIVE_INFINITY), counters)) {
                    truth[i] = Truth.NO_SURFACE;
                    continue;
                }
                shapes.get(hit.shape).surface(ray, hit, s);
                Vec3 p = s.point;
                kind[i] = kinds.get(hit.shape);
                points[i] = p;
                ShadowMapScene.Ball ball = balls.get(hit.shape);
                normals[i] = ball != null ? p.minus(ball.centre()).normalized() : s.normal;
                Vec3 fromLight = p.minus(lightAt);
                double depth = fromLight.dot(forward);
                boolean inside = depth > 0 && Math.abs(fromLight.dot(right)) <= depth * tanHalf
                        && Math.abs(fromLight.dot(up)) <= depth * tanHalf;
                if (!inside) {
                    truth[i] = Truth.OUTSIDE_FRUSTUM;
                    continue;
                }
                Vec3 toLight = lightAt.minus(p);
                double distance = toLight.length();
                Ray shadow = secondary.spawn(p, SecondaryRays.pointError(ray, hit.t, s), s.normal, toLight.times(1 / distance));
                boolean blocked = accelerator.anyHit(shadow, 0, secondary.shadowRayLength(distance), scratch, counters);
                truth[i] = blocked ? Truth.SHADOWED : Truth.LIT;
            }
        });
        return new Picture(width, height, truth, kind, points, normals);
    }

    /**
     * The floor, the boxes and the spheres as the lab draws them: its unit meshes, sized and placed (the sphere in bands, for the box
     * tests).
     */
    public static List<Shape> triangles(ShadowMapScene scene) {
        List<Shape> shapes = new ArrayList<>();
        triangles(scene, shapes, new ArrayList<>(), new ArrayList<>());
        return shapes;
    }

    /** The shapes, and for each its kind and (for a sphere's band) its ball, else null. */
    private static void triangles(ShadowMapScene scene, List<Shape> shapes, List<ShadowMapScene.Kind> kinds,
            List<ShadowMapScene.Ball> balls) {
        ShadowMapScene.Floor floor = scene.floor();
        shapes.add(placed(GeneratedMesh.grid(1, 1, 2, 2), 0, 1, floor.halfSize(), 1, floor.halfSize(), 0, floor.y(), 0));
        kinds.add(ShadowMapScene.Kind.FLOOR);
        balls.add(null);
        for (ShadowMapScene.Box box : scene.boxes()) {
            Vec3 lo = box.min(), size = box.max().minus(box.min());
            shapes.add(placed(GeneratedMesh.box(0, 0, 0, 1, 1, 1), 0, 1, size.x(), size.y(), size.z(), lo.x(), lo.y(), lo.z()));
            kinds.add(ShadowMapScene.Kind.BOX);
            balls.add(null);
        }
        GeneratedMesh sphere = GeneratedMesh.sphere(ShadowMapLab.SPHERE_SLICES, ShadowMapLab.SPHERE_STACKS, 1, GeneratedMesh.UvLayout.WRAP);
        int bands = 16;
        for (ShadowMapScene.Ball ball : scene.spheres()) {
            Vec3 c = ball.centre();
            double r = ball.radius();
            for (int band = 0; band < bands; band++) {
                shapes.add(placed(sphere, (double) band / bands, (double) (band + 1) / bands, r, r, r, c.x(), c.y(), c.z()));
                kinds.add(ShadowMapScene.Kind.SPHERE);
                balls.add(ball);
            }
        }
    }

    /** The triangles from share {@code from} to {@code to} of the mesh's list, scaled then translated. */
    private static TriangleMesh placed(GeneratedMesh mesh, double from, double to, double sx, double sy, double sz, double tx, double ty,
            double tz) {
        float[] p = mesh.positions();
        double[] positions = new double[p.length];
        for (int i = 0; i < p.length / 3; i++) {
            positions[3 * i] = p[3 * i] * sx + tx;
            positions[3 * i + 1] = p[3 * i + 1] * sy + ty;
            positions[3 * i + 2] = p[3 * i + 2] * sz + tz;
        }
        int n = mesh.triangleCount(), first = (int) Math.round(from * n), last = (int) Math.round(to * n);
        int[] indices = Arrays.copyOfRange(mesh.indices(), 3 * first, 3 * last);
        return new TriangleMesh(positions, indices, null, null, Transform.IDENTITY).withIntersector(TriangleIntersector.WATERTIGHT);
    }
}
