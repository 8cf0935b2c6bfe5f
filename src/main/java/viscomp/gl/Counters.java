package viscomp.gl;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Work a lab did, counted so tests can assert that work is skipped when it is not needed
 * (a texture uploaded once, not per frame; MIP levels generated only for a MIP filter).
 * Used on the GL thread only.
 */
public final class Counters {
    public static final String TEXTURE_UPLOADS = "textureUploads";
    public static final String MIP_GENERATIONS = "mipGenerations";
    public static final String PASSES_DRAWN = "passesDrawn";
    public static final String DRAW_CALLS = "drawCalls";

    private final Map<String, Long> counts = new LinkedHashMap<>();

    public void increment(String name) {
        add(name, 1);
    }

    public void add(String name, long amount) {
        counts.merge(name, amount, Long::sum);
    }

    public long get(String name) {
        return counts.getOrDefault(name, 0L);
    }

    public void reset() {
        counts.clear();
    }

    public Map<String, Long> asMap() {
        return Collections.unmodifiableMap(counts);
    }

    @Override
    public String toString() {
        return counts.toString();
    }
}
