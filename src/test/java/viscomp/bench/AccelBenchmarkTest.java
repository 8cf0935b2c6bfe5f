package viscomp.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.cli.Main;
import viscomp.raytrace.geometry.TriangleMesh;

/** {@code bench accel --quick}: its files, and counts that must hold whatever the machine (never times). */
class AccelBenchmarkTest {
    @TempDir
    Path dir;

    /** The CSV as config -> column -> value. */
    static Map<String, Map<String, Double>> readCsv(Path csv) throws Exception {
        List<String> lines = Files.readAllLines(csv);
        String[] header = lines.get(0).split(",");
        assertEquals("config", header[0]);
        assertEquals("millis", header[1]);
        Map<String, Map<String, Double>> rows = new LinkedHashMap<>();
        for (String line : lines.subList(1, lines.size())) {
            boolean quoted = line.startsWith("\"");
            String config = quoted ? line.substring(1, line.indexOf('"', 1)) : line.substring(0, line.indexOf(','));
            String rest = quoted ? line.substring(line.indexOf('"', 1) + 2) : line.substring(line.indexOf(',') + 1);
            String[] values = rest.split(",");
            Map<String, Double> row = new HashMap<>();
            for (int i = 0; i < values.length; i++) row.put(header[i + 1], Double.parseDouble(values[i].replace("inf", "Infinity")));
            rows.put(config, row);
        }
        return rows;
    }

    @Test
    void quickAccelWritesItsFilesAndTheStructuresTestFarFewerPrimitivesThanBruteForce() throws Exception {
        Path out = dir.resolve("bench");
        StringWriter o = new StringWriter(), e = new StringWriter();
        int code = Main.run(new String[] {"bench", "accel", "--out", out.toString(), "--quick", "--runs", "5", "--warmups", "1"},
                new PrintWriter(o), new PrintWriter(e));
        assertEquals(0, code, e + "" + o);
        for (String f : new String[] {"accel.csv", "accel.md", "accel.png", "accel-scaling.png", "accel-build.png", "accel-bunny.png"}) {
            assertTrue(Files.size(out.resolve(f)) > 0, f);
        }
        Map<String, Map<String, Double>> rows = readCsv(out.resolve("accel.csv"));
        double none = rows.get("none primary, 1 thread (12x12)").get("primitive_tests_per_ray");
        for (String kind : new String[] {"bvh", "kdtree"}) {
            double perRay = rows.get(kind + " primary, 1 thread").get("primitive_tests_per_ray");
            assertTrue(perRay * 100 < none,
                    kind + ": " + perRay + " primitive tests per primary ray against brute force's " + none + " on the teapot");
            assertTrue(rows.containsKey(kind + " build, 1 thread") && rows.containsKey(kind + " shadow, 1 thread"),
                    kind + ": build and shadow rows " + rows.keySet());
            assertTrue(rows.containsKey(kind + " trace, 1 thread, sphere 1k") && rows.containsKey(kind + " trace, 1 thread, sphere 4k"),
                    kind + ": scaling rows");
        }
        assertTrue(rows.get("bvh build, 1 thread").get("bytes_per_triangle") <= 64, "the BVH's bytes per triangle");
        String md = Files.readString(out.resolve("accel.md"));
        assertTrue(md.contains("The issue's targets") && md.contains("The kit's structures")
                && md.contains("Side by side with Sunflow**: not run in this run"), md);
    }

    @Test
    void theTessellatedSphereHasAboutTheTrianglesAskedForAndEveryVertexOnTheUnitSphere() {
        for (int n : new int[] {1000, 4000, 64_000}) {
            TriangleMesh sphere = TessellatedSphere.of(n);
            assertEquals(0, sphere.droppedTriangles(), "no degenerate triangle");
            assertTrue(Math.abs(sphere.triangleCount() - n) < 0.1 * n, n + " asked, " + sphere.triangleCount() + " made");
            double[] c = sphere.corners();
            for (int i = 0; i < c.length; i += 3) {
                double r = Math.sqrt(c[i] * c[i] + c[i + 1] * c[i + 1] + c[i + 2] * c[i + 2]);
                assertEquals(1, r, 1e-12, "corner " + i / 3 + " lies on the unit sphere");
            }
        }
    }
}
