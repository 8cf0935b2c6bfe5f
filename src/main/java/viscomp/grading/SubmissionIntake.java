package viscomp.grading;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileVisitResult;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.SimpleFileVisitor;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import com.fasterxml.jackson.annotation.JsonProperty;

/**
 * The autograder's first step: from what a student uploaded, only the files a student may change (the bundle's manifest,
 * {@link AutograderBundle#studentFiles}), copied over the pristine project. A submission may be the project folder (at the
 * top or inside folders), its {@code src/}, or the files alone: a file is the manifest's entry whose path its own path ends
 * with; else a Java file's {@code package} line says; else the entry that shares the most of its path's last parts (its name
 * at least), if only one does. Everything else is
 * ignored with the reason, and the results page lists both. Symbolic links and files over {@value #MAX_BYTES} bytes are
 * never taken.
 */
public final class SubmissionIntake {
    private SubmissionIntake() {}

    public static final int MAX_BYTES = 1 << 20;

    /** Folders whose files are never the student's own work; counted, not listed one by one. */
    private static final Set<String> SKIPPED_FOLDERS = Set.of(".git", "target", "out", ".idea", ".vscode", ".gradle", "__MACOSX",
            ".settings", "bin", "node_modules");

    public record Taken(@JsonProperty("submitted") String submitted, @JsonProperty("file") String file) {}

    public record Ignored(@JsonProperty("submitted") String submitted, @JsonProperty("why") String why) {}

    public record Result(@JsonProperty("taken") List<Taken> taken, @JsonProperty("ignored") List<Ignored> ignored) {
        /** The lines for the results page: what was taken, as which file, and what was ignored, and why. */
        public String text(int manifestSize) {
            StringBuilder s = new StringBuilder();
            s.append("Files taken from the submission (").append(taken.size()).append(" of the ").append(manifestSize)
                    .append(" files students change; the others stay as in the skeleton):\n");
            if (taken.isEmpty()) s.append("  none\n");
            for (Taken t : taken) {
                s.append("  ").append(t.submitted()).append(t.submitted().equals(t.file()) ? "" : "  ->  " + t.file()).append('\n');
            }
            if (!ignored.isEmpty()) {
                s.append("Ignored (").append(ignored.size()).append(" files; only the files above count):\n");
                // Grouped by reason ("a test", "the build", ...), a few names each, so a whole project's upload stays readable.
                Map<String, List<Ignored>> byReason = new LinkedHashMap<>();
                for (Ignored i : ignored) byReason.computeIfAbsent(reason(i.why()), k -> new ArrayList<>()).add(i);
                for (Map.Entry<String, List<Ignored>> r : byReason.entrySet()) {
                    List<Ignored> files = r.getValue();
                    boolean sameWords = files.stream().allMatch(i -> i.why().equals(r.getKey()));
                    s.append("  ").append(r.getKey()).append(sameWords ? "" : " (" + files.size() + ")").append(":\n");
                    for (Ignored i : files.subList(0, Math.min(files.size(), 8))) {
                        s.append("    ").append(i.submitted()).append(sameWords ? "" : i.why().substring(r.getKey().length())).append('\n');
                    }
                    if (files.size() > 8) s.append("    ... and ").append(files.size() - 8).append(" more\n");
                }
            }
            return s.toString();
        }
    }

    /** How many of the two paths' last components are the same (1: the file name only). */
    static int sharedTail(String a, String b) {
        String[] x = a.split("/"), y = b.split("/");
        int n = 0;
        while (n < x.length && n < y.length && x[x.length - 1 - n].equals(y[y.length - 1 - n])) n++;
        return n;
    }

    /** The words of a reason before its colon: what the files it groups have in common. */
    private static String reason(String why) {
        int colon = why.indexOf(": ");
        return colon < 0 ? why : why.substring(0, colon);
    }

    private static final Pattern PACKAGE = Pattern.compile("(?m)^\\s*package\\s+([\\w.]+)\\s*;");

    /**
     * Reads the submission and copies the files it takes into {@code project} (null: only decides).
     *
     * @param manifest     the files students change, relative to the project
     * @param projectFiles every file of the pristine project, to say why a file of it is ignored
     */
    public static Result take(Path submission, List<String> manifest, Set<String> projectFiles, Path project) {
        List<String> submitted = new ArrayList<>();
        Map<String, Integer> skippedFolders = new TreeMap<>();
        List<Ignored> ignored = new ArrayList<>();
        if (Files.isDirectory(submission)) walk(submission, submitted, skippedFolders, ignored);

        Map<String, List<String[]>> byFile = new LinkedHashMap<>(); // manifest entry -> {submitted, how well it matched}
        for (String r : submitted) {
            Path source = submission.resolve(r);
            try {
                if (Files.size(source) > MAX_BYTES) {
                    ignored.add(new Ignored(r, "larger than " + MAX_BYTES / 1024 + " KiB"));
                    continue;
                }
            } catch (IOException e) {
                ignored.add(new Ignored(r, "cannot be read: " + e.getMessage()));
                continue;
            }
            List<String> exact = new ArrayList<>(), byName = new ArrayList<>();
            int best = 0;
            for (String m : manifest) {
                if (r.equals(m) || r.endsWith("/" + m)) exact.add(m);
                int shared = sharedTail(r, m);
                if (shared > best) byName.clear();
                if (shared >= Math.max(best, 1)) {
                    best = shared;
                    byName.add(m);
                }
            }
            String javaPath = r.endsWith(".java") ? javaPath(source, r) : null;
            if (exact.isEmpty() && javaPath != null && manifest.contains(javaPath)) exact.add(javaPath);
            List<String> candidates = exact.isEmpty() ? byName : exact;
            if (candidates.size() == 1) {
                byFile.computeIfAbsent(candidates.get(0), k -> new ArrayList<>()).add(new String[] {r, exact.isEmpty() ? "name" : "path"});
            } else if (candidates.size() > 1) {
                ignored.add(new Ignored(r, "its name matches several files students change (" + String.join(", ", candidates)
                        + "): upload it inside its folder"));
            } else {
                ignored.add(new Ignored(r, whyNot(r, javaPath, projectFiles)));
            }
        }
        List<Taken> taken = new ArrayList<>();
        for (String m : manifest) {
            List<String[]> copies = byFile.get(m);
            if (copies == null) continue;
            // A copy at the file's full path wins over one found by its name, and of those the one nearest the top.
            String[] chosen = copies.stream().min(java.util.Comparator.<String[], Boolean>comparing(c -> !c[1].equals("path"))
                    .thenComparing(c -> c[0].split("/").length).thenComparing(c -> c[0])).orElseThrow();
            taken.add(new Taken(chosen[0], m));
            for (String[] c : copies) if (c != chosen) ignored.add(new Ignored(c[0], "another copy of " + m + " was taken: " + chosen[0]));
            if (project != null) {
                try {
                    Files.copy(submission.resolve(chosen[0]), project.resolve(m), StandardCopyOption.REPLACE_EXISTING);
                } catch (IOException e) {
                    throw new UncheckedIOException("cannot copy " + chosen[0] + " to " + m + ": " + e.getMessage(), e);
                }
            }
        }
        for (Map.Entry<String, Integer> f : skippedFolders.entrySet()) {
            ignored.add(new Ignored(f.getKey() + "/", f.getValue() + " files: build output, settings or version control"));
        }
        ignored.sort((a, b) -> a.submitted().compareTo(b.submitted()));
        return new Result(taken, ignored);
    }

    private static String whyNot(String r, String javaPath, Set<String> projectFiles) {
        for (String p : projectFiles) {
            if (r.equals(p) || r.endsWith("/" + p) || p.equals(javaPath)) {
                if (p.startsWith("src/test/")) return "a test: the autograder runs its own copy of every test";
                if (p.equals("pom.xml") || p.startsWith(".mvn/") || p.startsWith("mvnw")) return "the build: the autograder uses its own";
                return "not a file students change: the autograder uses its own copy of " + p;
            }
        }
        return "not a file of the project (students change only the files with solution regions)";
    }

    /** src/main/java/PACKAGE/Name.java from a Java file's package line, or null. */
    private static String javaPath(Path source, String r) {
        try {
            String text = Files.readString(source, StandardCharsets.UTF_8);
            Matcher m = PACKAGE.matcher(text);
            String name = r.substring(r.lastIndexOf('/') + 1);
            return m.find() ? "src/main/java/" + m.group(1).replace('.', '/') + "/" + name : null;
        } catch (IOException | UncheckedIOException e) {
            return null;
        }
    }

    private static void walk(Path root, List<String> files, Map<String, Integer> skippedFolders, List<Ignored> ignored) {
        try {
            Files.walkFileTree(root, new SimpleFileVisitor<>() {
                @Override
                public FileVisitResult preVisitDirectory(Path dir, BasicFileAttributes attrs) throws IOException {
                    if (!dir.equals(root) && SKIPPED_FOLDERS.contains(dir.getFileName().toString())) {
                        try (var s = Files.walk(dir)) {
                            skippedFolders.merge(rel(root, dir), (int) s.filter(Files::isRegularFile).count(), Integer::sum);
                        }
                        return FileVisitResult.SKIP_SUBTREE;
                    }
                    return FileVisitResult.CONTINUE;
                }

                @Override
                public FileVisitResult visitFile(Path file, BasicFileAttributes attrs) {
                    if (attrs.isSymbolicLink()) ignored.add(new Ignored(rel(root, file), "a symbolic link: only regular files are taken"));
                    else if (attrs.isRegularFile()) files.add(rel(root, file));
                    return FileVisitResult.CONTINUE;
                }
            });
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the submission " + root + ": " + e.getMessage(), e);
        }
        files.sort(null);
    }

    private static String rel(Path root, Path p) {
        return root.relativize(p).toString().replace('\\', '/');
    }
}
