package viscomp.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.OffsetDateTime;
import java.time.temporal.ChronoUnit;
import java.util.List;

/** The machine a benchmark ran on, for the Markdown report: timings mean nothing without it. */
public record Machine(String cpu, int cores, String jvm, String os, String date) {
    public static Machine current() {
        return new Machine(cpuModel(), Runtime.getRuntime().availableProcessors(),
                System.getProperty("java.vm.name") + " " + System.getProperty("java.runtime.version", System.getProperty("java.version")),
                System.getProperty("os.name") + " " + System.getProperty("os.version") + " (" + System.getProperty("os.arch") + ")",
                OffsetDateTime.now().truncatedTo(ChronoUnit.SECONDS).toString());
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
