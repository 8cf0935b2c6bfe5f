package viscomp.texture;

import com.jogamp.math.Matrix4f;
import com.jogamp.math.Vec3f;

import java.util.ArrayList;
import java.util.List;

import viscomp.raytrace.math.Vec3;

/**
 * Everything the shadow-map lab draws, as data, so another renderer (the ray tracer, a test computing the
 * exact shadow) can make the same picture: a square floor, axis-aligned boxes and spheres, one point light
 * whose shadow map looks from {@link PointLight#position} at {@link PointLight#target} through a square
 * perspective frustum, and a pinhole camera. World units; y is up; the floor's normal is +y. Points and
 * vectors are the ray tracer's {@link Vec3}, so the ray tracer reads the scene as it is.
 *
 * <p>Matrices are JOGL's column-major {@link Matrix4f}: {@link #cameraView()}, {@link #cameraProjection(float)},
 * {@link #lightView()}, {@link #lightProjection()}. A pixel (column x, row y from the top) of a W x H image
 * is the ray from {@link Camera#eye} through the pixel's centre: {@link #cameraRay(int, int, int, int)}.
 */
public record ShadowMapScene(Floor floor, List<Box> boxes, List<Ball> spheres, PointLight light, Camera camera) {

    /** The square {@code -halfSize <= x, z <= halfSize} in the plane at height {@code y}, facing up. */
    public record Floor(double y, double halfSize) {}

    /** The kinds of object the scene holds. */
    public enum Kind { FLOOR, BOX, SPHERE }

    /** An axis-aligned box. */
    public record Box(Vec3 min, Vec3 max) {}

    /** A sphere. */
    public record Ball(Vec3 centre, double radius) {}

    /**
     * A point light; its shadow map is a square perspective view from {@code position} towards {@code target}
     * (up +y) with the vertical field of view {@code fovYDegrees}, between {@code near} and {@code far}.
     * Beyond the frustum nothing is shadowed.
     */
    public record PointLight(Vec3 position, Vec3 target, double fovYDegrees, double near, double far) {}

    /** A pinhole camera: {@code fovYDegrees} is the vertical field of view; the aspect ratio is the image's. */
    public record Camera(Vec3 eye, Vec3 target, Vec3 up, double fovYDegrees, double near, double far) {}

    /**
     * The lab's scene: a box and a thin wall standing on the floor, and a sphere floating in front. The wall
     * (0.1 thick) shows peter panning: with a bias larger than its thickness its shadow comes loose from its foot.
     */
    public static ShadowMapScene standard() {
        return new ShadowMapScene(
                new Floor(0, 6),
                List.of(new Box(new Vec3(-2.0, 0, -1.4), new Vec3(-0.9, 1.5, -0.3)),
                        new Box(new Vec3(0.5, 0, -3.0), new Vec3(0.6, 1.2, -1.8))),
                List.of(new Ball(new Vec3(0.4, 0.8, 2.0), 0.6)),
                new PointLight(new Vec3(-4.5, 5.5, 0.8), new Vec3(0.3, 0, -0.3), 75, 1, 20),
                new Camera(new Vec3(0.6, 3.6, 6.4), new Vec3(0.6, 0.4, -0.5), new Vec3(0, 1, 0), 50, 0.5, 40));
    }

    public ShadowMapScene withLight(PointLight l) {
        return new ShadowMapScene(floor, boxes, spheres, l, camera);
    }

    public ShadowMapScene withSphere(int index, Ball ball) {
        List<Ball> s = new ArrayList<>(spheres);
        s.set(index, ball);
        return new ShadowMapScene(floor, boxes, List.copyOf(s), light, camera);
    }

    /** The light turned {@code degrees} about the vertical axis through its target. */
    public ShadowMapScene withLightTurned(double degrees) {
        Vec3 p = light.position().minus(light.target());
        double c = Math.cos(Math.toRadians(degrees)), s = Math.sin(Math.toRadians(degrees));
        Vec3 turned = new Vec3(c * p.x() + s * p.z(), p.y(), -s * p.x() + c * p.z());
        return withLight(new PointLight(light.target().plus(turned), light.target(), light.fovYDegrees(), light.near(), light.far()));
    }

    public Matrix4f cameraView() {
        return new Matrix4f().setToLookAt(vec3f(camera.eye()), vec3f(camera.target()), vec3f(camera.up()), new Matrix4f());
    }

    public Matrix4f cameraProjection(float aspect) {
        return new Matrix4f().setToPerspective((float) Math.toRadians(camera.fovYDegrees()), aspect, (float) camera.near(),
                (float) camera.far());
    }

    public Matrix4f lightView() {
        return new Matrix4f().setToLookAt(vec3f(light.position()), vec3f(light.target()), new Vec3f(0, 1, 0), new Matrix4f());
    }

    public Matrix4f lightProjection() {
        return new Matrix4f().setToPerspective((float) Math.toRadians(light.fovYDegrees()), 1, (float) light.near(), (float) light.far());
    }

    /** World to the light's clip space: what the shadow pass draws with (LearnOpenGL's {@code lightSpaceMatrix}). */
    public Matrix4f lightSpaceMatrix() {
        return lightProjection().mul(lightView());
    }

    /**
     * The unit direction of the camera ray through the centre of pixel (x, y) of a width x height image,
     * y counted from the top row; the ray starts at {@link Camera#eye}.
     */
    public Vec3 cameraRay(int x, int y, int width, int height) {
        Vec3 forward = unit(camera.target().minus(camera.eye()));
        Vec3 right = unit(forward.cross(camera.up()));
        Vec3 up = right.cross(forward);
        double tanHalf = Math.tan(Math.toRadians(camera.fovYDegrees()) / 2);
        double ndcX = 2 * (x + 0.5) / width - 1;
        double ndcY = 1 - 2 * (y + 0.5) / height;
        return unit(forward.plus(right.times(ndcX * tanHalf * width / height)).plus(up.times(ndcY * tanHalf)));
    }

    /**
     * v times 1 / |v|: the rays the exact shadow references were made with, to the last bit
     * ({@link Vec3#normalized} divides each component, which can differ in the last bit).
     */
    private static Vec3 unit(Vec3 v) {
        return v.times(1 / v.length());
    }

    private static Vec3f vec3f(Vec3 p) {
        return new Vec3f((float) p.x(), (float) p.y(), (float) p.z());
    }
}
