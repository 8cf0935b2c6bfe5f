package viscomp.bench;

import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import javax.management.ObjectName;

/**
 * The live heap, counted object by object: HotSpot's class histogram ({@code jcmd PID GC.class_histogram}, asked of
 * this JVM through its diagnostic-command bean), which collects first and then sums the objects still reachable.
 * Unlike used-after-{@code System.gc()} it does not move with the collector's region bookkeeping, and two
 * histograms say which classes grew. Where the bean is missing (not HotSpot) it falls back to used heap after a
 * collection and has no classes.
 */
final class LiveHeap {
    /** One histogram: bytes and instances by class name, and the total bytes. */
    record Histogram(long totalBytes, Map<String, long[]> byClass) {
        double mib() { return totalBytes / (double) (1 << 20); }

        /** The {@code n} classes that grew most in bytes from {@code earlier} to this one, as "name +bytes (+instances)". */
        List<String> grownSince(Histogram earlier, int n) {
            List<Map.Entry<String, long[]>> grown = new ArrayList<>();
            for (Map.Entry<String, long[]> e : byClass.entrySet()) {
                long[] before = earlier.byClass.getOrDefault(e.getKey(), new long[2]);
                long bytes = e.getValue()[1] - before[1], count = e.getValue()[0] - before[0];
                if (bytes > 0) grown.add(Map.entry(e.getKey(), new long[] {count, bytes}));
            }
            grown.sort((a, b) -> Long.compare(b.getValue()[1], a.getValue()[1]));
            List<String> out = new ArrayList<>();
            for (int i = 0; i < Math.min(n, grown.size()); i++) {
                long[] v = grown.get(i).getValue();
                out.add(String.format(Locale.ROOT, "%s +%,d bytes (%+,d instances)", grown.get(i).getKey(), v[1], v[0]));
            }
            return out;
        }
    }

    private static final Pattern ROW = Pattern.compile("^\\s*\\d+:\\s+(\\d+)\\s+(\\d+)\\s+(\\S+)");
    private static final Pattern TOTAL = Pattern.compile("^Total\\s+(\\d+)\\s+(\\d+)");

    private LiveHeap() {}

    static Histogram now() {
        String text;
        try {
            text = (String) ManagementFactory.getPlatformMBeanServer().invoke(new ObjectName("com.sun.management:type=DiagnosticCommand"),
                    "gcClassHistogram", new Object[] {new String[0]}, new String[] {String[].class.getName()});
        } catch (Exception | LinkageError e) {
            System.gc();
            Runtime r = Runtime.getRuntime();
            return new Histogram(r.totalMemory() - r.freeMemory(), Map.of());
        }
        Map<String, long[]> byClass = new HashMap<>();
        long total = 0;
        for (String line : text.split("\n")) {
            Matcher m = ROW.matcher(line);
            if (m.find()) {
                byClass.merge(m.group(3), new long[] {Long.parseLong(m.group(1)), Long.parseLong(m.group(2))},
                        (a, b) -> new long[] {a[0] + b[0], a[1] + b[1]});
                continue;
            }
            Matcher t = TOTAL.matcher(line);
            if (t.find()) total = Long.parseLong(t.group(2));
        }
        return new Histogram(total, byClass);
    }
}
