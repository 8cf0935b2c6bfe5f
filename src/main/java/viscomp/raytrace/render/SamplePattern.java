package viscomp.raytrace.render;

import viscomp.raytrace.math.RandomStream;

/**
 * Where in a pixel the supersamples go. "Compute the picture at a higher resolution, average the supersamples
 * to find the pixel colour."
 *
 * <p>The layout of {@code offsets}, the same for both patterns: k x k samples, row by row, two numbers each, so
 * the array holds 2 k^2 doubles. Sample n = j k + i, in column i and row j of the grid (i, j from 0 to k - 1), is
 * at {@code (offsets[2 n], offsets[2 n + 1])} = (dx, dy), measured in pixels from the pixel's top-left corner:
 * dx to the right, dy down the image (raster y), each in [0, 1). The renderer casts the ray through raster point
 * (x + dx, y + dy). For k = 3: offsets[0], offsets[1] is cell (0, 0) at the top left; offsets[4], offsets[5] is
 * cell (2, 0) at the top right; offsets[6], offsets[7] is cell (0, 1), the first of the second row.
 */
public final class SamplePattern {
    private SamplePattern() {}

    /** Regular k x k grid: sample (i, j) at the centre of cell (i, j), ((i + 1/2) / k, (j + 1/2) / k), laid out as above. */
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

    /** Jittered (stratified) k x k: one sample at a random place in each cell, ((i + xi) / k, (j + xi') / k), laid out as above. */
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
