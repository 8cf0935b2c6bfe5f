package viscomp.raytrace.render;

import java.util.LinkedHashMap;
import java.util.Map;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;

import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.scene.SceneAnalysis;

/** What a render did, exactly (the per-thread counters summed): the {@code --stats} JSON of DESIGN.md and a little more. */
public record RenderStats(String scene, int width, int height, int samplesPerPixel, String antialiasing, int maxDepth,
                          int threads, String accelerator, long primitives, long droppedTriangles, double buildMillis,
                          double renderMillis, RayCounters counts, long adaptiveRefinedPixels, SceneAnalysis analysis) {

    public long totalRays() {
        return counts.primaryRays + counts.shadowRays + counts.reflectionRays + counts.refractionRays;
    }

    /** The JSON object, in DESIGN.md's order, then the extra counts. */
    public Map<String, Object> toMap() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("scene", scene);
        m.put("width", width);
        m.put("height", height);
        m.put("samplesPerPixel", samplesPerPixel);
        m.put("threads", threads);
        m.put("accelerator", accelerator);
        m.put("primitives", primitives);
        m.put("buildMillis", buildMillis);
        m.put("renderMillis", renderMillis);
        Map<String, Object> rays = new LinkedHashMap<>();
        rays.put("primary", counts.primaryRays);
        rays.put("shadow", counts.shadowRays);
        rays.put("reflection", counts.reflectionRays);
        rays.put("refraction", counts.refractionRays);
        m.put("rays", rays);
        Map<String, Object> tests = new LinkedHashMap<>();
        tests.put("primitive", counts.primitiveTests);
        tests.put("box", counts.boxTests);
        m.put("tests", tests);
        m.put("antialiasing", antialiasing);
        m.put("maxDepth", maxDepth);
        m.put("droppedTriangles", droppedTriangles);
        m.put("textureLookups", counts.textureLookups);
        m.put("adaptiveRefinedPixels", adaptiveRefinedPixels);
        m.put("nonFiniteSamples", counts.nonFiniteSamples);
        Map<String, Object> skipped = new LinkedHashMap<>();
        skipped.put("shadowRaysNoContribution", counts.shadowRaysSkipped);
        skipped.put("raysBelowMinWeight", counts.raysSkippedBelowWeight);
        skipped.put("raysAtMaxDepth", counts.raysStoppedAtMaxDepth);
        m.put("skipped", skipped);
        Map<String, Object> a = new LinkedHashMap<>();
        a.put("enabled", analysis.skipping());
        a.put("reflective", analysis.anyReflective());
        a.put("transparent", analysis.anyTransparent());
        a.put("dispersive", analysis.anyDispersive());
        a.put("lights", analysis.anyLights());
        a.put("textured", analysis.anyTextured());
        m.put("analysis", a);
        return m;
    }

    public String toJson() {
        try {
            return new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValueAsString(toMap()) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }
}
