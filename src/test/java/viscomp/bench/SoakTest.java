package viscomp.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

import viscomp.gl.GlExtension;

/**
 * The short version of {@code bench soak} (1,000 renders and 10,000 snapshot cycles there): 30 renders and 10 snapshot
 * cycles in a JVM of its own, the live heap flat (within 1 MiB) and the GL objects alive after each cycle the same.
 * Instructor-only: the lab and the renderer it repeats are the students' steps in the skeleton.
 */
@Tag("instructor")
@ExtendWith(GlExtension.class)
class SoakTest {
    @TempDir
    Path dir;

    @Test
    void repeatedRendersAndSnapshotCyclesLeakNeitherHeapNorGlObjects() throws Exception {
        // In a JVM of its own: the test run's heap holds other tests' garbage and reports, which would drown a leak's curve.
        List<String> command = List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-Xmx512m", "-cp",
                System.getProperty("java.class.path"), "viscomp.cli.Main", "bench", "soak", "--out", dir.toString(), "--quick", "--set",
                "renders=30", "--set", "snapshots=10");
        Path log = dir.resolve("soak.log");
        Process p = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        if (!p.waitFor(5, TimeUnit.MINUTES)) {
            p.destroyForcibly();
            throw new AssertionError("bench soak did not finish in 5 minutes: " + Files.readString(log));
        }
        assertEquals(0, p.exitValue(), Files.readString(log));
        Map<String, Map<String, Double>> rows = AccuracyBenchmarksTest.csv(dir.resolve("soak.csv"));
        double afterWarmUp = rows.get("render 3").get("heap_mib"), last = rows.get("render 30").get("heap_mib");
        assertTrue(Math.abs(last - afterWarmUp) < 1, "live heap after render 3: " + afterWarmUp + " MiB, after 30: " + last + " MiB");
        double objects = rows.get("snapshot 1").get("gl_objects");
        for (int i : new int[] {2, 5, 10}) {
            assertEquals(objects, rows.get("snapshot " + i).get("gl_objects"), "GL objects alive after cycle " + i);
        }
        double heap1 = rows.get("snapshot 2").get("heap_mib"), heap20 = rows.get("snapshot 10").get("heap_mib");
        assertTrue(Math.abs(heap20 - heap1) < 1, "live heap after cycle 2: " + heap1 + " MiB, after 10: " + heap20 + " MiB");
    }
}
