package viscomp.bench;

import java.lang.reflect.Constructor;
import java.lang.reflect.Method;
import java.lang.reflect.Proxy;

/**
 * Sunflow's side of {@code bench accel}'s side-by-side runs, run in a child JVM whose class path is this one class,
 * {@code sunflow.jar} and janino (Sunflow is in neither the Maven build nor the kit's jar, so this class reaches
 * {@code org.sunflow.SunflowAPI} by reflection and uses no other class of the kit). It builds the scene
 * {@link KitDriver} builds: the mesh read by Sunflow's own {@code file_mesh} (its OBJ reader), Sunflow's kd-tree,
 * a pinhole camera, a {@code constant} shader (primary rays) or a {@code diffuse} one and a {@code point} light
 * (shadow rays), one sample a pixel ({@code aa.min = aa.max = 0}, box filter), and renders it.
 *
 * <p>Arguments: {@code MESH.obj primary|shadow THREADS RENDERS SIZE EYE TARGET LIGHT [OUT.png]}, each point as
 * {@code x,y,z}. Prints one line per render: its wall time in milliseconds (the first includes reading the mesh and
 * building the trees, which Sunflow does in its first render) and the CPU milliseconds of the whole process in it (all
 * threads: a figure that other work on a shared machine disturbs far less than wall time). With OUT the last render
 * is written there.
 */
public final class SunflowDriver {
    private SunflowDriver() {}

    public static void main(String[] args) throws Exception {
        String mesh = args[0];
        boolean shadow = args[1].equals("shadow");
        int threads = Integer.parseInt(args[2]), renders = Integer.parseInt(args[3]), size = Integer.parseInt(args[4]);
        float[] eye = point(args[5]), target = point(args[6]), light = point(args[7]);
        String out = args.length > 8 ? args[8] : null;

        Class<?> apiClass = Class.forName("org.sunflow.SunflowAPI");
        Class<?> userInterface = Class.forName("org.sunflow.system.UserInterface");
        if (!Boolean.getBoolean("sunflow.verbose")) { // -Dsunflow.verbose=true: Sunflow's own messages on the console
            Class.forName("org.sunflow.system.UI").getMethod("set", userInterface)
                    .invoke(null, Class.forName("org.sunflow.system.ui.SilentInterface").getConstructor().newInstance());
        }
        Api api = new Api(apiClass, apiClass.getConstructor().newInstance());

        api.call("parameter", "filename", mesh);
        api.call("parameter", "accel", "kdtree");
        api.call("geometry", "mesh", "file_mesh");
        if (shadow) {
            api.color("diffuse", 0.8f);
            api.call("shader", "surface", "diffuse");
            api.point("center", light);
            api.color("power", 60f); // Sunflow's point light falls off as 1 / (4 pi r^2): bright enough to see
            api.call("light", "light", "point");
        } else {
            api.color("color", 0.8f);
            api.call("shader", "surface", "constant");
        }
        api.call("parameter", "shaders", new String[] {"surface"});
        api.call("instance", "mesh.instance", "mesh");

        api.lookAt("transform", eye, target, new float[] {0, 1, 0});
        api.call("parameter", "fov", 30f);
        api.call("parameter", "aspect", 1f);
        api.call("camera", "camera", "pinhole");

        api.call("parameter", "camera", "camera");
        api.call("parameter", "resolutionX", size);
        api.call("parameter", "resolutionY", size);
        api.call("parameter", "aa.min", 0);
        api.call("parameter", "aa.max", 0);
        api.call("parameter", "filter", "box");
        api.call("parameter", "threads", threads);
        api.call("parameter", "threads.lowPriority", false);
        api.call("parameter", "accel", "kdtree");
        String options = (String) apiClass.getField("DEFAULT_OPTIONS").get(null);
        api.call("options", options);

        Class<?> displayClass = Class.forName("org.sunflow.core.Display");
        Object discard = Proxy.newProxyInstance(displayClass.getClassLoader(), new Class<?>[] {displayClass}, (proxy, method, a) -> null);
        Method render = apiClass.getMethod("render", String.class, displayClass);
        var cpu = (com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        for (int i = 0; i < renders; i++) {
            boolean last = i == renders - 1;
            Object display = last && out != null
                    ? Class.forName("org.sunflow.core.display.FileDisplay").getConstructor(String.class).newInstance(out)
                    : discard;
            long start = System.nanoTime(), cpuStart = cpu.getProcessCpuTime();
            render.invoke(api.target, options, display);
            System.out.println((System.nanoTime() - start) / 1e6 + " " + (cpu.getProcessCpuTime() - cpuStart) / 1e6);
        }
    }

    private static float[] point(String xyz) {
        String[] p = xyz.split(",");
        return new float[] {Float.parseFloat(p[0]), Float.parseFloat(p[1]), Float.parseFloat(p[2])};
    }

    /** SunflowAPI's methods by reflection: {@code parameter} and the rest picked by the arguments' types. */
    private record Api(Class<?> type, Object target) {
        static final Class<?> POINT = load("org.sunflow.math.Point3");

        static Class<?> load(String name) {
            try {
                return Class.forName(name);
            } catch (ClassNotFoundException e) {
                throw new IllegalStateException("Sunflow is not on the class path: " + name, e);
            }
        }

        void call(String name, Object... args) throws ReflectiveOperationException {
            Class<?>[] types = new Class<?>[args.length];
            for (int i = 0; i < args.length; i++) types[i] = primitive(args[i].getClass());
            type.getMethod(name, types).invoke(target, args);
        }

        void color(String name, float grey) throws ReflectiveOperationException {
            type.getMethod("parameter", String.class, String.class, float[].class).invoke(target, name, "sRGB linear",
                    new float[] {grey, grey, grey});
        }

        void point(String name, float[] p) throws ReflectiveOperationException {
            type.getMethod("parameter", String.class, POINT).invoke(target, name, make(POINT, p));
        }

        /** The camera's transform: Matrix4.lookAt(eye, target, up). */
        void lookAt(String name, float[] eye, float[] at, float[] up) throws ReflectiveOperationException {
            Class<?> vector = Class.forName("org.sunflow.math.Vector3"), matrix = Class.forName("org.sunflow.math.Matrix4");
            Object m = matrix.getMethod("lookAt", POINT, POINT, vector).invoke(null, make(POINT, eye), make(POINT, at), make(vector, up));
            type.getMethod("parameter", String.class, matrix).invoke(target, name, m);
        }

        private static Object make(Class<?> c, float[] p) throws ReflectiveOperationException {
            Constructor<?> make = c.getConstructor(float.class, float.class, float.class);
            return make.newInstance(p[0], p[1], p[2]);
        }

        private static Class<?> primitive(Class<?> c) {
            if (c == Integer.class) return int.class;
            if (c == Float.class) return float.class;
            if (c == Boolean.class) return boolean.class;
            return c;
        }
    }
}
