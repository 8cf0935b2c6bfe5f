package viscomp.bench;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

import viscomp.raytrace.accel.AcceleratorKind;
import viscomp.raytrace.geometry.TriangleMesh;
import viscomp.raytrace.light.Attenuation;
import viscomp.raytrace.light.Light;
import viscomp.raytrace.light.PointLight;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.render.RenderOptions;
import viscomp.raytrace.render.RenderStats;
import viscomp.raytrace.render.Renderer;

/**
 * The kit's side of {@code bench accel}'s side-by-side runs, in a child JVM of its own: the scene
 * {@link SunflowDriver} builds (the mesh read from the same OBJ, a constant shader or a diffuse one and a point light,
 * one ray a pixel), rendered {@code RENDERS} times through {@link Renderer} with an accelerator.
 *
 * <p>Arguments: {@code MESH.obj primary|shadow THREADS RENDERS SIZE EYE TARGET LIGHT bvh|kdtree}. Prints one line
 * per render: the whole call's milliseconds (build included), the render alone's (the structure built), the shadow
 * rays, the primitive tests, the CPU milliseconds of this thread in the call (on one thread the render runs on it),
 * and the CPU milliseconds of the whole process in the render alone (all threads, the build's excluded; a figure that
 * other work on a shared machine disturbs far less than wall time, as {@link SunflowDriver}'s).
 */
public final class KitDriver {
    private KitDriver() {}

    public static void main(String[] args) {
        TriangleMesh mesh = BenchMeshes.read(Path.of(args[0]));
        boolean shadow = args[1].equals("shadow");
        int threads = Integer.parseInt(args[2]), renders = Integer.parseInt(args[3]), size = Integer.parseInt(args[4]);
        Vec3 eye = point(args[5]), target = point(args[6]), light = point(args[7]);
        AcceleratorKind kind = viscomp.raytrace.accel.Accelerators.parse(args[8]);
        Material material = shadow
                ? Material.builder("diffuse").diffuse(Color.gray(0.8)).build()
                : Material.builder("constant").ambient(Color.gray(0.8)).build();
        List<Light> lights = shadow ? List.of(new PointLight(light, Color.WHITE, Attenuation.NONE)) : List.of();
        var scene = AccelBenchmark.bunnyScene(mesh, eye, target, size, material, lights);
        var cpu = java.lang.management.ManagementFactory.getThreadMXBean();
        var process = (com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        long[] renderStart = new long[1];
        for (int i = 0; i < renders; i++) {
            long start = System.nanoTime(), cpuStart = cpu.getCurrentThreadCpuTime();
            // The process's CPU from the first finished row (the structure built by then) to the end of the render.
            RenderStats st = Renderer.render(scene, new RenderOptions(threads, kind), rows -> {
                if (rows == 1) renderStart[0] = process.getProcessCpuTime();
            }).stats();
            // Scaled by rows / (rows - 1) for the first row, which ran before the start was taken.
            double renderCpu = (process.getProcessCpuTime() - renderStart[0]) / 1e6 * size / (size - 1);
            double whole = (System.nanoTime() - start) / 1e6, cpuMillis = (cpu.getCurrentThreadCpuTime() - cpuStart) / 1e6;
            System.out.printf(Locale.ROOT, "%.3f %.3f %d %d %.3f %.3f%n", whole, st.renderMillis(), st.counts().rays.shadow,
                    st.counts().tests.primitive, cpuMillis, renderCpu);
        }
    }

    private static Vec3 point(String xyz) {
        String[] p = xyz.split(",");
        return new Vec3(Double.parseDouble(p[0]), Double.parseDouble(p[1]), Double.parseDouble(p[2]));
    }
}
