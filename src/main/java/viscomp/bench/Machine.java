package viscomp.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.OffsetDateTime;
import java.time.temporal.ChronoUnit;
import java.util.List;

/**
 * The machine a benchmark ran on, for the Markdown report: timings mean nothing without it. {@code load}
 * is the one-minute load average when the report is written (NaN where unknown): on a shared machine it
 * says how much the other work slowed the timed runs.
 */
public record Machine(String cpu, int cores, String jvm, String os, String date, double load) {
    public static Machine current() {
        return new Machine(cpuModel(), Runtime.getRuntime().availableProcessors(),
                System.getProperty("java.vm.name") + " " + System.getProperty("java.runtime.version", System.getProperty("java.version")),
                System.getProperty("os.name") + " " + System.getProperty("os.version") + " (" + System.getProperty("os.arch") + ")",
                OffsetDateTime.now().truncatedTo(ChronoUnit.SECONDS).toString(), loadAverage());
    }

    /** The first number of /proc/loadavg, or the JVM's view of it, or NaN. */
    static double loadAverage() {
        try {
            Path loadavg = Path.of("/proc/loadavg");
            if (Files.isReadable(loadavg)) return Double.parseDouble(Files.readString(loadavg).trim().split("\\s+")[0]);
        } catch (IOException | RuntimeException ignored) {
            // fall through
        }
        double jvm = java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        return jvm >= 0 ? jvm : Double.NaN;
    }

    /** The "model name" of /proc/cpuinfo on Linux; the architecture elsewhere. */
    static String cpuModel() {
        Path cpuinfo = Path.of("/proc/cpuinfo");
        if (Files.isReadable(cpuinfo)) {
            try {
                List<String> lines = Files.readAllLines(cpuinfo);
                for (String line : lines) {
                    if (line.startsWith("model name")) return line.substring(line.indexOf(':') + 1).trim();
                }
            } catch (IOException | RuntimeException ignored) {
                // fall through to the architecture
            }
        }
        return System.getProperty("os.arch") + " (model unknown)";
    }
}
