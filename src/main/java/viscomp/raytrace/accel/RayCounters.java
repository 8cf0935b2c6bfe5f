package viscomp.raytrace.accel;

/**
 * Exact counts of the work done, one instance per rendering thread (plain fields, no sharing, no atomics);
 * the renderer sums them when the threads are done, so {@code --stats} counts are exact. Being the one
 * per-thread object every accelerator is handed, it also carries their scratch memory (traversal stacks, the
 * kd-tree's mailbox), so a ray allocates nothing; that is not a count and {@link #add} leaves it alone.
 */
public final class RayCounters {
    public long primaryRays;
    public long shadowRays;
    public long reflectionRays;
    public long refractionRays;
    /** Ray-primitive tests (a sphere, a triangle, ...). */
    public long primitiveTests;
    /** Ray-box tests (bounding volumes). */
    public long boxTests;
    /** Texture lookups (procedural or image); untextured materials make none. */
    public long textureLookups;
    /** Shadow rays not cast because the light could add nothing: it is behind the surface (N.L <= 0), or the material takes no direct light. */
    public long shadowRaysSkipped;
    /** Reflection or refraction rays not cast because the path's weight fell below the threshold. */
    public long raysSkippedBelowWeight;
    /** Reflection or refraction rays not cast because the maximum depth was reached. */
    public long raysStoppedAtMaxDepth;
    /** Samples whose colour was not finite and was replaced by black (a defect if ever non-zero). */
    public long nonFiniteSamples;

    private TraversalScratch scratch;

    /** This thread's traversal memory, made on first use. */
    TraversalScratch scratch() {
        TraversalScratch s = scratch;
        return s != null ? s : (scratch = new TraversalScratch());
    }

    public void add(RayCounters o) {
        primaryRays += o.primaryRays;
        shadowRays += o.shadowRays;
        reflectionRays += o.reflectionRays;
        refractionRays += o.refractionRays;
        primitiveTests += o.primitiveTests;
        boxTests += o.boxTests;
        textureLookups += o.textureLookups;
        shadowRaysSkipped += o.shadowRaysSkipped;
        raysSkippedBelowWeight += o.raysSkippedBelowWeight;
        raysStoppedAtMaxDepth += o.raysStoppedAtMaxDepth;
        nonFiniteSamples += o.nonFiniteSamples;
    }
}
