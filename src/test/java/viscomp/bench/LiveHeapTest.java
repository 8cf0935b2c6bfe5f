package viscomp.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.ref.Reference;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** bench soak's heap samples: what stays reachable is counted, the bench's own baseline histogram is not. */
@Tag("instructor")
class LiveHeapTest {
    @Test
    void twoMebibytesKeptBetweenSamplesAreSeenAndNamedAsTheClassThatGrew() {
        SoakBenchmark.Heaps heaps = new SoakBenchmark.Heaps();
        heaps.sample(0);
        double before = heaps.sample(1);
        double unchanged = heaps.sample(2);
        long[][] kept = new long[16][];
        for (int i = 0; i < kept.length; i++) kept[i] = new long[16 * 1024]; // 16 x 128 KiB
        double after = heaps.sample(3);
        Reference.reachabilityFence(kept);
        assertEquals(before, unchanged, 0.25, "nothing kept between samples 1 and 2 (the baseline histogram is not counted)");
        assertEquals(2, after - before, 0.25, "2 MiB of long[] kept between samples 1 and 3");
        String grown = SoakBenchmark.grown(heaps);
        // 16 arrays of 16,384 longs and their 16-byte headers, first; the bench's own histograms (maps of class names) not at all.
        assertTrue(grown.startsWith("; grew most: [J +2,097,408 bytes (+16 instances)"), grown);
        assertTrue(!grown.contains("HashMap"), grown);
    }
}
