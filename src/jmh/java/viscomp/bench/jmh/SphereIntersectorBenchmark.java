package viscomp.bench.jmh;

import java.util.Random;
import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;

/**
 * The cost of one ray-sphere test for each of the three forms ({@code bench rt-sphere-precision} measures
 * their error): 1024 rays from {@code distance} radii away, aimed at random points of the sphere's disk, tested
 * in a loop; the score is nanoseconds per test.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 5, time = 1)
@Measurement(iterations = 7, time = 1)
@Fork(2)
public class SphereIntersectorBenchmark {
    private static final int RAYS = 1024;
    private static final Vec3 CENTRE = new Vec3(1.7, -0.6, 2.3);

    @Param({"algebraic", "geometric", "precision-improved"})
    public String form;

    @Param({"10", "1e8"})
    public String distance;

    private SphereIntersector intersector;
    private Ray[] rays;

    @Setup
    public void makeRays() {
        intersector = SphereIntersector.byId(form);
        double d = Double.parseDouble(distance);
        Random random = new Random(7);
        rays = new Ray[RAYS];
        for (int i = 0; i < RAYS; i++) {
            Vec3 back = unit(random), side = unit(random);
            Vec3 across = side.minus(back.times(side.dot(back))).normalized();
            Vec3 origin = CENTRE.plus(back.times(d));
            Vec3 target = CENTRE.plus(across.times(0.95 * Math.sqrt(random.nextDouble())));
            rays[i] = new Ray(origin, target.minus(origin).normalized());
        }
    }

    private static Vec3 unit(Random random) {
        double z = 2 * random.nextDouble() - 1, phi = 2 * Math.PI * random.nextDouble(), s = Math.sqrt(1 - z * z);
        return new Vec3(s * Math.cos(phi), s * Math.sin(phi), z);
    }

    @Benchmark
    @OperationsPerInvocation(RAYS)
    public double nearestHit() {
        double sum = 0;
        for (Ray ray : rays) sum += intersector.nearestHit(ray, CENTRE, 1, 0, Double.POSITIVE_INFINITY);
        return sum;
    }
}
