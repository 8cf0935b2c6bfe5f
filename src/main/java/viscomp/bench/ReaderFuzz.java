package viscomp.bench;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.StringReader;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Random;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.regex.Pattern;

import javax.imageio.ImageIO;

import viscomp.BadInputException;
import viscomp.raytrace.geometry.SphereIntersector;
import viscomp.raytrace.io.Cse167Reader;
import viscomp.raytrace.io.MeshReaders;
import viscomp.raytrace.io.SceneReader;

/**
 * Fuzzing of every reader: valid files (YAML scenes, CSE167 {@code .test}, OBJ, PLY ASCII and binary, OFF, PNG and JPEG
 * textures read through a scene) mutated many ways (bytes flipped, inserted, deleted; truncation; numbers replaced by
 * NaN, infinities, huge and negative counts; lines deleted, repeated and swapped; deep nesting), each read in a worker
 * with a time limit. The rule: every input ends in success or a {@link BadInputException} that names the file and a
 * position (file:line, or a byte of a binary file), within {@link #LIMIT_MILLIS}; never another exception, a hang or an
 * out-of-memory. Anything else is a finding, kept with its input.
 */
public final class ReaderFuzz {
    /**
     * The time one input may take: CPU time of the reading thread, so that a busy machine does not make a reader look
     * slow. An input still running after {@link #HANG_MILLIS} of wall time is a hang.
     */
    public static final long LIMIT_MILLIS = 1000;
    public static final long HANG_MILLIS = 10_000;
    private static final java.lang.management.ThreadMXBean THREADS = java.lang.management.ManagementFactory.getThreadMXBean();

    /** What one reader's inputs came to. */
    public static final class Outcome {
        public final String reader;
        public long inputs, accepted, refused, findings;
        public double slowestMillis;
        public String slowestInput = "";
        public final List<String> findingDescriptions = new ArrayList<>();
        public final List<Double> millis = new ArrayList<>();

        Outcome(String reader) { this.reader = reader; }
    }

    /** A reader under test: its seeds and how to read one input written to {@code file}. */
    private record Target(String name, String extension, List<byte[]> seeds, boolean text, Reading reading) {}

    @FunctionalInterface
    private interface Reading {
        void read(Path file, byte[] content) throws Exception;
    }

    private static final String[] NASTY_NUMBERS = {"NaN", "nan", "inf", "-inf", "Infinity", "-1", "0", "1e308", "-1e308", "1e-320",
            "2147483647", "2147483648", "-2147483649", "99999999999999999999", "0x10", "1,5", "", "abc", "1e99999", "-0"};
    private static final Pattern NUMBER = Pattern.compile("-?\\d+(\\.\\d*)?([eE][-+]?\\d+)?");

    private final Path dir;
    private final List<Target> targets;

    /** @param dir a scratch folder (inputs are written there, one file per reader, overwritten) */
    public ReaderFuzz(Path dir, Path project) {
        this.dir = dir;
        this.targets = targets(dir, project);
    }

    public List<String> readers() { return targets.stream().map(Target::name).toList(); }

    /** Runs {@code perReader} mutated inputs through every reader, from {@code seed}. */
    public Map<String, Outcome> run(int perReader, long seed) {
        return run(perReader, seed, readers());
    }

    /** As {@link #run(int, long)} for the readers named (the same inputs as in a run of all). */
    public Map<String, Outcome> run(int perReader, long seed, List<String> only) {
        Map<String, Outcome> outcomes = new LinkedHashMap<>();
        ExecutorService worker = newWorker();
        try {
            for (Target target : targets) {
                if (!only.contains(target.name())) continue;
                for (byte[] valid : target.seeds()) { // warm-up: the first read of each loads classes and is not the reader's own time
                    try {
                        Files.write(dir.resolve("input." + target.extension()), valid);
                        target.reading().read(dir.resolve("input." + target.extension()), valid);
                    } catch (Exception e) {
                        throw new IllegalStateException("a seed of " + target.name() + " is not valid: " + e.getMessage(), e);
                    }
                }
                Outcome o = new Outcome(target.name());
                outcomes.put(target.name(), o);
                Random random = new Random(seed ^ target.name().hashCode());
                for (int i = 0; i < perReader; i++) {
                    byte[] seedFile = target.seeds().get(random.nextInt(target.seeds().size()));
                    String how = target.text() ? "text" : "bytes";
                    byte[] input;
                    if (i == 0) input = seedFile; // the valid file itself must be accepted
                    else {
                        StringBuilder what = new StringBuilder();
                        input = mutate(seedFile, target.text(), random, what);
                        how = what.toString();
                    }
                    worker = runOne(target, input, how, o, worker);
                }
            }
        } finally {
            worker.shutdownNow();
        }
        return outcomes;
    }

    private static ExecutorService newWorker() {
        return Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, "reader-fuzz");
            t.setDaemon(true);
            return t;
        });
    }

    private ExecutorService runOne(Target target, byte[] input, String how, Outcome o, ExecutorService worker) {
        Path file = dir.resolve("input." + target.extension());
        try {
            Files.write(file, input);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        o.inputs++;
        long[] cpu = {-1};
        Future<?> result = worker.submit(() -> {
            long start = THREADS.getCurrentThreadCpuTime();
            try {
                target.reading().read(file, input);
            } finally {
                cpu[0] = THREADS.getCurrentThreadCpuTime() - start;
            }
            return null;
        });
        String finding = null;
        try {
            result.get(HANG_MILLIS, TimeUnit.MILLISECONDS);
            o.accepted++;
        } catch (TimeoutException e) {
            result.cancel(true);
            finding = "still running after " + HANG_MILLIS + " ms";
            worker.shutdownNow();
            worker = newWorker(); // the stuck thread is a daemon; the next input gets a fresh one
        } catch (java.util.concurrent.ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof BadInputException bad) {
                if (namesFileAndPosition(bad.getMessage(), file)) o.refused++;
                else finding = "bad input without the file and a position: " + bad.getMessage();
            } else {
                finding = cause.getClass().getName() + ": " + cause.getMessage();
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
        double millis = cpu[0] < 0 ? HANG_MILLIS : cpu[0] / 1e6;
        if (finding == null && millis > LIMIT_MILLIS) finding = String.format(Locale.ROOT, "took %.0f ms of CPU time", millis);
        o.millis.add(millis);
        if (millis > o.slowestMillis) {
            o.slowestMillis = millis;
            o.slowestInput = how;
        }
        if (finding != null) {
            o.findings++;
            if (o.findingDescriptions.size() < 5) {
                o.findingDescriptions.add(finding.replace('\n', ' ') + " [" + how + "; input " + preview(input, target.text()) + "]");
            }
        }
        return worker;
    }

    /**
     * Names the file and a position: "file:LINE: ..." (a texture: the scene's line that names the image), or a byte of a
     * binary file.
     */
    static boolean namesFileAndPosition(String message, Path file) {
        if (!message.contains(file.getFileName().toString())) return false;
        return POSITION.matcher(message).find() || message.contains("at byte ");
    }

    private static final Pattern POSITION = Pattern.compile("^\\S+:\\d+: ");

    private static String preview(byte[] input, boolean text) {
        if (!text) return input.length + " bytes";
        String s = new String(input, 0, Math.min(input.length, 160), StandardCharsets.ISO_8859_1).replace("\n", "\\n");
        return "'" + s + (input.length > 160 ? "...'" : "'");
    }

    // ---- mutations

    static byte[] mutate(byte[] seed, boolean text, Random r, StringBuilder what) {
        int kind = r.nextInt(text ? 10 : 5);
        byte[] b = seed.clone();
        switch (kind) {
            case 0 -> { // flip bytes
                int n = 1 + r.nextInt(8);
                for (int i = 0; i < n && b.length > 0; i++) b[r.nextInt(b.length)] ^= (byte) (1 + r.nextInt(255));
                what.append("flipped ").append(n).append(" bytes");
            }
            case 1 -> { // truncate
                int at = b.length == 0 ? 0 : r.nextInt(b.length);
                b = java.util.Arrays.copyOf(b, at);
                what.append("truncated at ").append(at);
            }
            case 2 -> { // delete a range
                int from = r.nextInt(Math.max(1, b.length)), len = Math.min(b.length - from, 1 + r.nextInt(64));
                byte[] c = new byte[b.length - len];
                System.arraycopy(b, 0, c, 0, from);
                System.arraycopy(b, from + len, c, from, b.length - from - len);
                b = c;
                what.append("deleted ").append(len).append(" bytes at ").append(from);
            }
            case 3 -> { // insert random bytes
                int at = r.nextInt(b.length + 1), len = 1 + r.nextInt(32);
                byte[] ins = new byte[len];
                r.nextBytes(ins);
                b = splice(b, at, ins);
                what.append("inserted ").append(len).append(" random bytes at ").append(at);
            }
            case 4 -> { // repeat a range
                int from = r.nextInt(Math.max(1, b.length)), len = Math.min(b.length - from, 1 + r.nextInt(200));
                byte[] ins = java.util.Arrays.copyOfRange(b, from, from + len);
                b = splice(b, from, ins);
                what.append("repeated ").append(len).append(" bytes at ").append(from);
            }
            default -> b = mutateText(new String(b, StandardCharsets.ISO_8859_1), kind, r, what).getBytes(StandardCharsets.ISO_8859_1);
        }
        return b;
    }

    private static byte[] splice(byte[] b, int at, byte[] ins) {
        byte[] c = new byte[b.length + ins.length];
        System.arraycopy(b, 0, c, 0, at);
        System.arraycopy(ins, 0, c, at, ins.length);
        System.arraycopy(b, at, c, at + ins.length, b.length - at);
        return c;
    }

    private static String mutateText(String s, int kind, Random r, StringBuilder what) {
        List<String> lines = new ArrayList<>(List.of(s.split("\n", -1)));
        switch (kind) {
            case 5, 6 -> { // a number token replaced by a nasty one (kind 6: in the first lines, where counts live)
                List<int[]> spans = new ArrayList<>();
                var m = NUMBER.matcher(s);
                int limit = kind == 6 ? Math.min(s.length(), 400) : s.length();
                while (m.find() && m.start() < limit) spans.add(new int[] {m.start(), m.end()});
                if (spans.isEmpty()) return s + "\n" + NASTY_NUMBERS[r.nextInt(NASTY_NUMBERS.length)];
                int[] span = spans.get(r.nextInt(spans.size()));
                String nasty = NASTY_NUMBERS[r.nextInt(NASTY_NUMBERS.length)];
                what.append("number '").append(s, span[0], span[1]).append("' -> '").append(nasty).append("'");
                return s.substring(0, span[0]) + nasty + s.substring(span[1]);
            }
            case 7 -> { // delete a line
                int i = r.nextInt(lines.size());
                what.append("deleted line ").append(i + 1);
                lines.remove(i);
            }
            case 8 -> { // repeat or swap lines
                int i = r.nextInt(lines.size()), j = r.nextInt(lines.size());
                if (r.nextBoolean()) {
                    int times = 1 + r.nextInt(r.nextInt(10) == 0 ? 2000 : 3);
                    for (int k = 0; k < times; k++) lines.add(i, lines.get(i));
                    what.append("repeated line ").append(i + 1).append(' ').append(times).append(" times");
                } else {
                    String t = lines.get(i);
                    lines.set(i, lines.get(j));
                    lines.set(j, t);
                    what.append("swapped lines ").append(i + 1).append(" and ").append(j + 1);
                }
            }
            default -> { // deep nesting: a flow value or a block nested thousands deep
                int depth = 100 + r.nextInt(20_000);
                int i = r.nextInt(lines.size());
                String nest = switch (r.nextInt(3)) {
                    case 0 -> "[".repeat(depth) + "]".repeat(depth);
                    case 1 -> "{a: ".repeat(depth) + "1" + "}".repeat(depth);
                    default -> "- ".repeat(depth) + "x";
                };
                what.append("nesting ").append(depth).append(" deep at line ").append(i + 1);
                lines.add(i, "k" + i + ": " + nest);
            }
        }
        return String.join("\n", lines);
    }

    // ---- the readers and their seeds

    private static List<Target> targets(Path dir, Path project) {
        List<Target> list = new ArrayList<>();
        List<byte[]> yaml = new ArrayList<>();
        for (String s : new String[] {"scenes/whitted.yaml", "scenes/shapes.yaml", "scenes/fog.yaml", "scenes/prism.yaml",
                "scenes/nested-spheres.yaml", "scenes/starter/06-glass.yaml"}) {
            Path p = project.resolve(s);
            if (Files.exists(p)) yaml.add(bytes(p));
        }
        list.add(new Target("yaml", "yaml", yaml, true, (file, content) -> SceneReader.readYaml(file.toString(),
                new StringReader(new String(content, StandardCharsets.UTF_8)), dir)));
        list.add(new Target("cse167", "test", List.of(CSE167.getBytes(StandardCharsets.US_ASCII)), true,
                (file, content) -> Cse167Reader.read(file.toString(), new StringReader(new String(content, StandardCharsets.US_ASCII)),
                        SphereIntersector.GEOMETRIC)));
        list.add(new Target("obj", "obj", List.of(OBJ.getBytes(StandardCharsets.US_ASCII)), true,
                (file, content) -> MeshReaders.read(file)));
        list.add(new Target("ply-ascii", "ply", List.of(PLY_ASCII.getBytes(StandardCharsets.US_ASCII)), true,
                (file, content) -> MeshReaders.read(file)));
        list.add(new Target("ply-binary", "ply", List.of(plyBinary(ByteOrder.LITTLE_ENDIAN), plyBinary(ByteOrder.BIG_ENDIAN)), false,
                (file, content) -> MeshReaders.read(file)));
        list.add(new Target("off", "off", List.of(OFF.getBytes(StandardCharsets.US_ASCII)), true,
                (file, content) -> MeshReaders.read(file)));
        // Textures as a scene reads them (the header is checked against the heap before decoding).
        for (String format : new String[] {"png", "jpg"}) {
            list.add(new Target(format, format, List.of(image(format)), false, (file, content) -> SceneReader.readYaml("texture.yaml",
                    new StringReader(
                            "camera: {eye: [0, 0, 3], lookAt: [0, 0, 0]}\nmaterials:\n  m: {texture: {image: {file: " + file.getFileName()
                                    + "}}}\n"),
                    dir)));
        }
        return list;
    }

    private static byte[] bytes(Path p) {
        try {
            return Files.readAllBytes(p);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static final String CSE167 = """
            size 64 48
            maxdepth 3
            output ignored.png
            camera 0 -2 2 0 0 0 0 1 1 45
            ambient .1 .1 .1
            point 1 1 3 .8 .8 .8
            directional 0 0 1 .2 .2 .2
            attenuation 1 0 0
            diffuse 1 0 0
            specular .2 .2 .2
            shininess 20
            maxverts 4
            vertex -1 -1 0
            vertex 1 -1 0
            vertex 1 1 0
            vertex -1 1 0
            tri 0 1 2
            tri 0 2 3
            pushTransform
            translate 0 0 .5
            rotate 0 0 1 30
            scale .5 .5 .5
            sphere 0 0 0 1
            popTransform
            """;

    private static final String OBJ = """
            # a unit square and a triangle, with uvs and normals
            v 0 0 0
            v 1 0 0
            v 1 1 0
            v 0 1 0
            v 0.5 0.5 1
            vt 0 0
            vt 1 0
            vt 1 1
            vt 0 1
            vn 0 0 1
            usemtl a
            f 1/1/1 2/2/1 3/3/1 4/4/1
            usemtl b
            f 1/1/1 2/2/1 5/3/1
            f -1/1/1 -2/2/1 -3/3/1
            """;

    private static final String PLY_ASCII = """
            ply
            format ascii 1.0
            comment a tetrahedron
            element vertex 4
            property float x
            property float y
            property float z
            element face 4
            property list uchar int vertex_indices
            end_header
            0 0 0
            1 0 0
            0 1 0
            0 0 1
            3 0 2 1
            3 0 1 3
            3 0 3 2
            4 1 2 3 0
            """;

    private static final String OFF = """
            OFF
            # a tetrahedron
            4 4 6
            0 0 0
            1 0 0
            0 1 0
            0 0 1
            3 0 2 1
            3 0 1 3
            3 0 3 2
            3 1 2 3
            """;

    private static byte[] plyBinary(ByteOrder order) {
        String header = "ply\nformat " + (order == ByteOrder.LITTLE_ENDIAN ? "binary_little_endian" : "binary_big_endian")
                + " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\n"
                + "property list uchar int vertex_indices\nend_header\n";
        ByteBuffer b = ByteBuffer.allocate(header.length() + 4 * 12 + 4 * (1 + 12)).order(order);
        b.put(header.getBytes(StandardCharsets.US_ASCII));
        float[][] v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (float[] p : v) for (float c : p) b.putFloat(c);
        int[][] f = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
        for (int[] face : f) {
            b.put((byte) 3);
            for (int i : face) b.putInt(i);
        }
        return b.array();
    }

    private static byte[] image(String format) {
        BufferedImage img = new BufferedImage(16, 12, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 12; y++) for (int x = 0; x < 16; x++) img.setRGB(x, y, (x * 16) << 16 | (y * 20) << 8 | 0x40);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            ImageIO.write(img, format.equals("jpg") ? "jpeg" : format, out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.toByteArray();
    }

    /** A one-line summary of one reader's outcome. */
    public static String summary(Outcome o) {
        return String.format(Locale.ROOT,
                "%-10s %7d inputs: %7d accepted, %7d refused (bad input, file and position), %d findings; slowest %.1f ms (%s)",
                o.reader, o.inputs, o.accepted, o.refused, o.findings, o.slowestMillis, o.slowestInput);
    }
}
