package viscomp.sampling;

/**
 * Makes one MIP level from the one before, separably: first along rows, then along columns. Each pass
 * computes, for every destination texel, the weights of the source texels once and applies them to
 * every row (or column).
 */
final class Downsampler {
    private Downsampler() {}

    static Image downsample(Image src, int width, int height, PyramidFilter filter, WrapMode edges) {
        Weights horizontal = weights(src.width(), width, filter, edges);
        Weights vertical = weights(src.height(), height, filter, edges);
        // Pass 1: rows, src.width() -> width texels; pass 2: columns, src.height() -> height texels.
        float[] rows = new float[width * src.height() * 4];
        for (int y = 0; y < src.height(); y++) {
            for (int x = 0; x < width; x++) {
                int out = (y * width + x) * 4;
                for (int k = horizontal.start[x]; k < horizontal.start[x + 1]; k++) {
                    int in = (y * src.width() + horizontal.texel[k]) * 4;
                    float w = horizontal.weight[k];
                    for (int c = 0; c < 4; c++) rows[out + c] += w * src.rgba[in + c];
                }
            }
        }
        Image dst = new Image(width, height);
        for (int y = 0; y < height; y++) {
            for (int k = vertical.start[y]; k < vertical.start[y + 1]; k++) {
                int row = vertical.texel[k];
                float w = vertical.weight[k];
                for (int x = 0; x < width; x++) {
                    int in = (row * width + x) * 4, out = (y * width + x) * 4;
                    for (int c = 0; c < 4; c++) dst.rgba[out + c] += w * rows[in + c];
                }
            }
        }
        if (filter == PyramidFilter.LANCZOS3) {
            // The kernel's negative lobes can ring below zero at hard edges; there is no negative light.
            for (int i = 0; i < dst.rgba.length; i++) if (dst.rgba[i] < 0) dst.rgba[i] = 0;
        }
        return dst;
    }

    /** For destination texel d, source texels texel[start[d] .. start[d+1]-1] with their weights (summing to 1). */
    record Weights(int[] start, int[] texel, float[] weight) {}

    static Weights weights(int srcSize, int dstSize, PyramidFilter filter, WrapMode edges) {
        double ratio = (double) srcSize / dstSize; // 2 for even sizes, a little over 2 for odd ones, 1 once an axis is 1
        int[] start = new int[dstSize + 1];
        java.util.List<int[]> texels = new java.util.ArrayList<>();
        java.util.List<double[]> weights = new java.util.ArrayList<>();
        int total = 0;
        for (int d = 0; d < dstSize; d++) {
            int[] ts;
            double[] ws;
            if (filter == PyramidFilter.BOX || ratio == 1) {
                // The destination texel covers source interval [d r, (d + 1) r): weight = overlap / r.
                double lo = d * ratio, hi = (d + 1) * ratio;
                int first = (int) Math.floor(lo), last = Math.min(srcSize - 1, (int) Math.ceil(hi) - 1);
                ts = new int[last - first + 1];
                ws = new double[ts.length];
                for (int k = first; k <= last; k++) {
                    ts[k - first] = k;
                    ws[k - first] = (Math.min(hi, k + 1) - Math.max(lo, k)) / ratio;
                }
            } else {
                // Lanczos-3 stretched by the ratio, centred on the destination texel's centre in source units.
                double centre = (d + 0.5) * ratio, radius = 3 * ratio;
                int first = (int) Math.floor(centre - radius - 0.5), last = (int) Math.ceil(centre + radius - 0.5);
                ts = new int[last - first + 1];
                ws = new double[ts.length];
                double sum = 0;
                for (int k = first; k <= last; k++) {
                    double w = lanczos3((k + 0.5 - centre) / ratio);
                    ts[k - first] = edges.wrap(k, srcSize);
                    ws[k - first] = w;
                    sum += w;
                }
                for (int k = 0; k < ws.length; k++) ws[k] /= sum;
            }
            texels.add(ts);
            weights.add(ws);
            total += ts.length;
            start[d + 1] = total;
        }
        int[] texel = new int[total];
        float[] weight = new float[total];
        for (int d = 0, k = 0; d < dstSize; d++) {
            for (int i = 0; i < texels.get(d).length; i++, k++) {
                texel[k] = texels.get(d)[i];
                weight[k] = (float) weights.get(d)[i];
            }
        }
        return new Weights(start, texel, weight);
    }

    /** sinc(x) sinc(x / 3) for |x| < 3, else 0; sinc(x) = sin(pi x) / (pi x). */
    static double lanczos3(double x) {
        if (x == 0) return 1;
        if (Math.abs(x) >= 3) return 0;
        double px = Math.PI * x;
        return 3 * Math.sin(px) * Math.sin(px / 3) / (px * px);
    }
}
