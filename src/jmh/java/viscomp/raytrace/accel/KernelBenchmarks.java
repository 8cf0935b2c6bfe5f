package viscomp.raytrace.accel;

import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

import viscomp.raytrace.camera.Camera;
import viscomp.raytrace.camera.FovAxis;
import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.io.MeshData;
import viscomp.raytrace.io.MeshReaders;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Transform;
import viscomp.raytrace.math.Vec3;

/**
 * The accelerators' kernels on the bunny (DESIGN.md's view), in nanoseconds per operation: the ray-box slab
 * test, the ray-triangle test (the mesh's own, Moller-Trumbore), and whole traversals, closest hit for primary
 * rays and any hit for shadow rays, per accelerator. Run from the project folder (it reads scenes/meshes):
 * {@code mvn -q -B -Pjmh -DskipTests package && java -cp target/viscomp-labs.jar org.openjdk.jmh.Main viscomp.raytrace.accel}
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 5, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class KernelBenchmarks {
    /** Rays per invocation: a batch, so the loop and not the call dominates. */
    static final int BATCH = 4096;
    /** Shadow rays per invocation (from the first hits of the primary rays). */
    static final int SHADOW_BATCH = 1024;

    static TriangleMesh bunny() {
        MeshData data = MeshReaders.read(Path.of(System.getProperty("viscomp.project.dir", ".")).resolve("scenes/meshes/bunny.off"));
        return new TriangleMesh(data.positions(), data.parts().get(0).triangles(), null, null, Transform.IDENTITY);
    }

    /** Boxes of the bunny's BVH and rays that hit about half of them. */
    @State(Scope.Thread)
    public static class Boxes {
        float[] boxes;
        double[] rays; // ox oy oz 1/dx 1/dy 1/dz per ray

        @Setup(Level.Trial)
        public void setUp() {
            SplittableRandom r = new SplittableRandom(1);
            boxes = new float[8 * BATCH];
            rays = new double[6 * BATCH];
            for (int i = 0; i < BATCH; i++) {
                double cx = r.nextDouble(-1, 1), cy = r.nextDouble(-1, 1), cz = r.nextDouble(-1, 1), h = r.nextDouble(0.01, 0.3);
                boxes[8 * i] = (float) (cx - h);
                boxes[8 * i + 1] = (float) (cy - h);
                boxes[8 * i + 2] = (float) (cz - h);
                boxes[8 * i + 3] = (float) (cx + h);
                boxes[8 * i + 4] = (float) (cy + h);
                boxes[8 * i + 5] = (float) (cz + h);
                // From a point 3 away towards a point near the box: about half hit.
                Vec3 from = new Vec3(r.nextGaussian(), r.nextGaussian(), r.nextGaussian()).normalized().times(3);
                Vec3 to = new Vec3(cx + r.nextDouble(-2 * h, 2 * h), cy + r.nextDouble(-2 * h, 2 * h), cz + r.nextDouble(-2 * h, 2 * h));
                Vec3 d = to.minus(from).normalized();
                rays[6 * i] = from.x();
                rays[6 * i + 1] = from.y();
                rays[6 * i + 2] = from.z();
                rays[6 * i + 3] = 1 / d.x();
                rays[6 * i + 4] = 1 / d.y();
                rays[6 * i + 5] = 1 / d.z();
            }
        }
    }

    @Benchmark
    @OperationsPerInvocation(BATCH)
    public int rayBox(Boxes b) {
        int hits = 0;
        double[] r = b.rays;
        for (int i = 0; i < BATCH; i++) {
            int o = 6 * i;
            if (Bvh.slabEntry(b.boxes, 8 * i, r[o], r[o + 1], r[o + 2], r[o + 3], r[o + 4], r[o + 5], 0,
                    Double.POSITIVE_INFINITY) < Double.POSITIVE_INFINITY)
                hits++;
        }
        return hits;
    }

    /** Bunny triangles and rays aimed near each (about half hit). */
    @State(Scope.Thread)
    public static class Triangles {
        TriangleMesh mesh;
        int[] triangle = new int[BATCH];
        Ray[] rays = new Ray[BATCH];
        Hit hit = new Hit();

        @Setup(Level.Trial)
        public void setUp() {
            mesh = bunny();
            double[] c = mesh.corners();
            SplittableRandom r = new SplittableRandom(2);
            for (int i = 0; i < BATCH; i++) {
                int k = r.nextInt(mesh.triangleCount());
                triangle[i] = k;
                double b1 = r.nextDouble(-0.3, 1), b2 = r.nextDouble(-0.3, 1) * (1 - Math.max(b1, 0)), b0 = 1 - b1 - b2;
                Vec3 target = new Vec3(b0 * c[9 * k] + b1 * c[9 * k + 3] + b2 * c[9 * k + 6],
                        b0 * c[9 * k + 1] + b1 * c[9 * k + 4] + b2 * c[9 * k + 7],
                        b0 * c[9 * k + 2] + b1 * c[9 * k + 5] + b2 * c[9 * k + 8]);
                Vec3 from = new Vec3(0, 0, 2.435);
                rays[i] = new Ray(from, target.minus(from).normalized());
            }
        }
    }

    @Benchmark
    @OperationsPerInvocation(BATCH)
    public int rayTriangle(Triangles t) {
        int hits = 0;
        Hit hit = t.hit;
        for (int i = 0; i < BATCH; i++) {
            hit.t = Double.POSITIVE_INFINITY;
            if (t.mesh.intersect(t.triangle[i], t.rays[i], 0, hit)) hits++;
        }
        return hits;
    }

    /** The bunny in each accelerator; DESIGN.md's camera's rays on a 64 x 64 grid, and shadow rays from their hits to the light. */
    @State(Scope.Thread)
    public static class Traversal {
        @Param({"bvh", "kdtree"})
        String accelerator;
        Accelerator accel;
        Ray[] primary = new Ray[BATCH];
        Ray[] shadow;
        double[] shadowLength;
        Hit hit = new Hit();
        RayCounters counters = new RayCounters();
        TraversalScratch traversal = new TraversalScratch();

        @Setup(Level.Trial)
        public void setUp() {
            TriangleMesh mesh = bunny();
            List<Shape> shapes = List.of(mesh);
            accel = Accelerators.build(AcceleratorKind.byId(accelerator), shapes);
            Camera camera = new Camera(new Vec3(0, 0, 2.435), mesh.bounds().centre(), Vec3.Y, 30, FovAxis.HORIZONTAL, 64, 64);
            for (int i = 0; i < BATCH; i++) primary[i] = camera.ray(i % 64 + 0.5, i / 64 + 0.5);
            Vec3 light = new Vec3(1.5, 2.5, 3);
            java.util.ArrayList<Ray> s = new java.util.ArrayList<>();
            java.util.ArrayList<Double> len = new java.util.ArrayList<>();
            for (Ray ray : primary) {
                Hit h = new Hit();
                if (accel.closestHit(ray, 0, h, counters)) {
                    // As the renderer casts them: from the lit side only, offset 1e-6 along the normal facing the eye.
                    SurfacePoint sp = new SurfacePoint();
                    mesh.surface(ray, h, sp);
                    Vec3 n = sp.normal.dot(ray.direction()) < 0 ? sp.normal : sp.normal.negated();
                    Vec3 p = sp.point.plus(n.times(1e-6));
                    Vec3 toLight = light.minus(p);
                    if (toLight.dot(n) <= 0) continue;
                    s.add(new Ray(p, toLight.normalized()));
                    len.add(toLight.length());
                }
            }
            if (s.size() < SHADOW_BATCH) throw new IllegalStateException("too few hits for the shadow batch: " + s.size());
            // Spread over the whole image (every k-th lit point), not only its top rows.
            shadow = new Ray[SHADOW_BATCH];
            shadowLength = new double[SHADOW_BATCH];
            for (int i = 0; i < SHADOW_BATCH; i++) {
                int k = (int) ((long) i * s.size() / SHADOW_BATCH);
                shadow[i] = s.get(k);
                shadowLength[i] = len.get(k);
            }
        }
    }

    @Benchmark
    @OperationsPerInvocation(BATCH)
    public int closestHitPrimaryRays(Traversal t) {
        int hits = 0;
        for (Ray ray : t.primary) {
            t.hit.reset(Double.POSITIVE_INFINITY);
            if (t.accel.closestHit(ray, 0, t.hit, t.counters, t.traversal)) hits++;
        }
        return hits;
    }

    /** Shadow rays from 1024 lit points spread over the image towards a point light at (1.5, 2.5, 3), any hit: per ray. */
    @Benchmark
    @OperationsPerInvocation(SHADOW_BATCH)
    public int anyHitShadowRays(Traversal t) {
        int blocked = 0;
        for (int i = 0; i < SHADOW_BATCH; i++) {
            if (t.accel.anyHit(t.shadow[i], 0, t.shadowLength[i], t.hit, t.counters, t.traversal)) blocked++;
        }
        return blocked;
    }
}
