package viscomp.raytrace.render;

import viscomp.raytrace.math.RandomStream;

/**
 * Where in a pixel the supersamples go: offsets (dx, dy) in [0, 1)^2 from the pixel's corner.
 * "Compute the picture at a higher resolution, average the supersamples to find the pixel colour."
 */
public final class SamplePattern {
    private SamplePattern() {}

    /** Regular k x k grid: sample (i, j) at the centre of cell (i, j), ((i + 1/2) / k, (j + 1/2) / k). */
    public static void regular(int k, double[] offsets) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Ray tracer (raytrace-antialias) step 1: a regular k x k grid of sample positions in the pixel");
        for (int j = 0; j < k; j++) {
            for (int i = 0; i < k; i++) {
                offsets[2 * (j * k + i)] = (i + 0.5) / k;
                offsets[2 * (j * k + i) + 1] = (j + 0.5) / k;
            }
        }
        // END SOLUTION
    }

    /** Jittered (stratified) k x k: one sample at a uniformly random place inside each cell, ((i + xi) / k, (j + xi') / k). */
    public static void jittered(int k, RandomStream random, double[] offsets) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Ray tracer (raytrace-antialias) step 2: one random sample inside each cell of the k x k grid");
        for (int j = 0; j < k; j++) {
            for (int i = 0; i < k; i++) {
                offsets[2 * (j * k + i)] = (i + random.nextDouble()) / k;
                offsets[2 * (j * k + i) + 1] = (j + random.nextDouble()) / k;
            }
        }
        // END SOLUTION
    }
}
