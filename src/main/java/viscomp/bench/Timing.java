package viscomp.bench;

import java.util.Arrays;

/** Wall times of the timed runs of one configuration, in milliseconds; {@link #medianMillis} goes in the CSV's {@code millis}. */
public record Timing(double medianMillis, double minMillis, double maxMillis, int runs) {
    /** The median of the samples (the mean of the middle two for an even count), with min and max. */
    public static Timing of(double[] millis) {
        if (millis.length == 0) throw new IllegalArgumentException("no runs to take the median of");
        double[] sorted = millis.clone();
        Arrays.sort(sorted);
        int n = sorted.length;
        double median = n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
        return new Timing(median, sorted[0], sorted[n - 1], n);
    }
}
