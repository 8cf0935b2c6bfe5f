package viscomp.raytrace.render;

import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.accel.TraversalScratch;
import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.light.LightSample;
import viscomp.raytrace.math.RandomStream;

/**
 * What one rendering thread owns: its counters, its random stream (reseeded per pixel), its traversal memory, and
 * the records reused on every ray (a hit record, a surface and a shading point per recursion level), so the hot path
 * allocates no hit records.
 */
public final class TraceContext {
    public final RayCounters counters = new RayCounters();
    public final RandomStream random = new RandomStream(0);
    public final TraversalScratch traversal = new TraversalScratch();
    final Hit[] hits;
    final SurfacePoint[] surfaces;
    final ShadingPoint[] points;
    final Hit shadowScratch = new Hit();
    final LightSample lightSample = new LightSample();
    /** Distance travelled from the eye to the hit at each recursion level (for the ray cones of texture filtering). */
    final double[] pathLength;
    /**
     * The media a ray at each recursion level is inside, innermost last ({@link Media}): the indices of transparent
     * scene objects it entered and has not left. Empty for a primary ray (the camera is in air).
     */
    final int[][] media;
    final int[] mediaCount;
    /** The media beyond the surface hit at each level: what a refracted ray from there is inside. */
    final int[][] mediaBeyond;
    final int[] mediaBeyondCount;
    /** For the search for coincident surfaces (its tests are not the render's and are not counted). */
    final Hit coincidentHit = new Hit();
    final SurfacePoint coincidentSurface = new SurfacePoint();
    final RayCounters uncounted = new RayCounters();
    /** The angle (radians) one pixel's sample spans: a ray cone's spread. 0 turns texture filtering by footprint off. */
    public double pixelSpread;

    public TraceContext(int maxDepth) {
        hits = new Hit[maxDepth + 1];
        surfaces = new SurfacePoint[maxDepth + 1];
        points = new ShadingPoint[maxDepth + 1];
        pathLength = new double[maxDepth + 1];
        media = new int[maxDepth + 1][Media.MAX_NESTING];
        mediaCount = new int[maxDepth + 1];
        mediaBeyond = new int[maxDepth + 1][Media.MAX_NESTING];
        mediaBeyondCount = new int[maxDepth + 1];
        for (int i = 0; i <= maxDepth; i++) {
            hits[i] = new Hit();
            surfaces[i] = new SurfacePoint();
            points[i] = new ShadingPoint();
        }
    }
}
