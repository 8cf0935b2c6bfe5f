package viscomp.raytrace.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.bench.ReaderFuzz;
import viscomp.testing.Diagnostics;

/**
 * The short version of the readers' fuzz run ({@code bench reader-fuzz} runs 100,000): 300 mutated inputs for
 * each reader, each ending within a second in success or bad input that names the file and a position.
 */
// Instructor-only: the kit's readers, which students do not write.
@Tag("instructor")
class ReaderFuzzTest {
    @TempDir
    Path dir;

    @Test
    void everyMutatedInputIsReadOrRefusedWithTheFileAndAPosition() {
        Map<String, ReaderFuzz.Outcome> outcomes = new ReaderFuzz(dir, Path.of("")).run(300, 20261216);
        List<String> findings = new ArrayList<>();
        for (ReaderFuzz.Outcome o : outcomes.values()) {
            Diagnostics.out().println(ReaderFuzz.summary(o));
            for (String f : o.findingDescriptions) findings.add(o.reader + ": " + f);
            assertEquals(300, o.inputs, o.reader);
            assertTrue(o.accepted > 0 && o.refused > 0, "the mutations both keep files valid and break them: " + ReaderFuzz.summary(o));
        }
        assertTrue(findings.isEmpty(), findings.size() + " findings:\n" + String.join("\n", findings));
        assertEquals(List.of("yaml", "cse167", "obj", "ply-ascii", "ply-binary", "off", "png", "jpg"), List.copyOf(outcomes.keySet()));
    }
}
