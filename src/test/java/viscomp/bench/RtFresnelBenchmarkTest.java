package viscomp.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.cli.Main;

/** The quick run of {@code bench rt-fresnel}: its files, and what its errors must say (never its times). */
@Tag("instructor") // renders Whitted's scene: the students' steps in the skeleton
@Tag("raytrace-recursion")
class RtFresnelBenchmarkTest {
    @TempDir
    Path dir;

    @Test
    void schlicksErrorIsAFewHundredthsLargestNearGrazingAndTheExactFormIsTheReference() throws Exception {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int code = Main.run(new String[] {"bench", "rt-fresnel", "--out", dir.toString(), "--quick", "--runs", "5", "--warmups", "1"},
                new PrintWriter(out), new PrintWriter(err));
        assertEquals(0, code, err + out.toString());
        for (String f : new String[] {"rt-fresnel.csv", "rt-fresnel.md", "rt-fresnel.png", "rt-fresnel-cost.png",
                "rt-fresnel-schlick-vs-exact-diff.png"}) {
            assertTrue(Files.size(dir.resolve(f)) > 0, f);
        }
        Map<String, Map<String, Double>> rows = AccuracyBenchmarksTest.csv(dir.resolve("rt-fresnel.csv"));
        assertEquals(4, rows.size(), rows.keySet().toString());
        Map<String, Double> schlick = rows.get("schlick, per evaluation");
        assertEquals(0.0357, schlick.get("max_error"), 5e-4, "Schlick's worst: 0.036 (air at 85 degrees, glass near the critical angle)");
        assertEquals(schlick.get("max_error"), schlick.get("max_error_grazing"), 0, "and it is at a grazing angle");
        assertEquals(0.0, rows.get("exact, per evaluation").get("max_error"));
        assertTrue(rows.get("schlick, per pixel").get("max_error") >= 1,
                "the glass sphere's pixels differ: " + rows.get("schlick, per pixel"));
        assertTrue(rows.get("schlick, per pixel").get("rms_error") < 2, "by little on average: " + rows.get("schlick, per pixel"));
    }

    @Test
    void theErrorsOfSchlicksFormAreMeasuredAgainstTheExactOne() {
        RtFresnelBenchmark.Errors e = RtFresnelBenchmark.errors(RtFresnelBenchmark.angles(1, 1.5, 1000, 3));
        assertTrue(e.worstDegrees() > 75 && e.worstDegrees() < 90, "worst at a grazing angle: " + e.worstDegrees());
        assertTrue(e.rms() > 0 && e.rms() < e.max(), e.toString());
    }
}
