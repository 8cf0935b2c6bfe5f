package viscomp.grading;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileVisitResult;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.SimpleFileVisitor;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import viscomp.BadInputException;

/**
 * Writes the student version of the project: every file of the project (what git tracks, plus new files
 * git does not ignore; without git, everything but {@code target/}, {@code out/} and {@code .git/}) with
 * each solution region replaced by its stub, the hidden and the instructor-only tests and docs left out,
 * the student README in place of the project's, and everything else byte for byte the same, the lab
 * sheets included.
 *
 * <p>Hidden tests check the student's code where the student does not see it: a file under {@code src/test/}
 * that says {@code @Tag("hidden")} (put it on the class: the whole file goes), and everything under
 * {@code src/test/resources/hidden/}. The autograder's skeleton keeps them ({@code withHiddenTests}).
 *
 * <p>Instructor-only files are about the course kit, not the student's code, and are in no skeleton, the
 * autograder's neither: a test source that says {@code @Tag("instructor")} (the skeleton maker's, the honesty
 * check's, the points tables' tests) and everything under {@code docs/instructor/}.
 *
 * <p>The README: when the project has {@code docs/student/README.md}, that file is the skeleton's
 * {@code README.md} (its links are read from the skeleton's root) and the project's own README stays out.
 *
 * <p>Nothing is written unless everything can be: the markers of every file are checked first (all
 * problems are reported, each with its file and line), and the skeleton is built in a temporary folder
 * beside {@code out} that is moved into place at the end.
 */
public final class SkeletonMaker {
    private SkeletonMaker() {}

    /** File types whose solution regions are marked ({@code //} comments: Java and GLSL). */
    private static final Set<String> MARKED = Set.of("java", "vert", "frag", "geom", "tesc", "tese", "comp", "glsl");

    /** The JUnit tag of hidden test classes ({@code @Tag("hidden")} on the class): the autograder's skeleton keeps them. */
    public static final String HIDDEN_TAG = "hidden";

    /** The JUnit tag of instructor-only test classes ({@code @Tag("instructor")} on the class): in no skeleton. */
    public static final String INSTRUCTOR_TAG = "instructor";

    /** Instructor-only docs: in no skeleton. */
    public static final String INSTRUCTOR_DOCS = "docs/instructor/";

    /** The student README: the skeleton's README.md. */
    public static final String STUDENT_README = "docs/student/README.md";

    private static final Pattern HIDDEN_TAG_IN_SOURCE = tagInSource(HIDDEN_TAG);
    private static final Pattern INSTRUCTOR_TAG_IN_SOURCE = tagInSource(INSTRUCTOR_TAG);
    private static final Set<String> NEVER_COPIED = Set.of("target", "out", ".git");

    private static Pattern tagInSource(String tag) {
        return Pattern.compile("@(?:org\\.junit\\.jupiter\\.api\\.|net\\.jqwik\\.api\\.)?Tag\\(\\s*\"" + tag + "\"\\s*\\)");
    }

    /**
     * @param withHiddenTests keep the instructor-only tests: the submission as the autograder sees it (CI's honesty check)
     * @param only            if not empty, stub only the regions these name ("path" for every region of a
     *                        file, "path:line" for the region whose BEGIN is on that line); the other regions
     *                        keep their solution. For checking that a region's graded tests fail without it.
     */
    public record Options(Path project, Path out, boolean withHiddenTests, List<String> only) {}

    /**
     * What was written: {@code hiddenLeftOut} the hidden test files left out (none with {@code withHiddenTests}),
     * {@code instructorLeftOut} the instructor-only files, {@code studentReadme} whether README.md is the student's.
     */
    public record Report(int files, int regions, int filesWithRegions, List<String> hiddenLeftOut, List<String> instructorLeftOut,
            boolean studentReadme) {}

    public static Report make(Options options) {
        Path project = options.project().toAbsolutePath().normalize();
        Path out = options.out().toAbsolutePath().normalize();
        if (!Files.isRegularFile(project.resolve("pom.xml"))) {
            throw new BadInputException(project, "not the project's folder (no pom.xml in it)");
        }
        if (out.equals(project) || project.startsWith(out)) {
            throw new BadInputException(out, "--out must be a new folder, not the project or a folder above it");
        }
        if (Files.exists(out) && !isEmptyDirectory(out)) {
            throw new BadInputException(out, "--out exists and is not empty: give a new folder");
        }
        List<String> files = projectFiles(project, out);
        List<Selection> only = options.only().stream().map(Selection::parse).toList();
        for (Selection s : only) {
            if (!files.contains(s.path())) throw new BadInputException(s.path(), 0, "--only: not a file of the project");
        }

        // First everything that can go wrong: markers, hidden tests used by the others. Nothing written yet.
        List<String> problems = new ArrayList<>();
        List<String> hidden = new ArrayList<>();
        List<String> instructor = new ArrayList<>();
        List<String> copied = new ArrayList<>();
        boolean studentReadme = files.contains(STUDENT_README);
        for (String file : files) {
            if (isInstructorOnly(project, file)) instructor.add(file);
            else if (!options.withHiddenTests() && isHiddenTest(project, file)) hidden.add(file);
            else if (studentReadme && file.equals(STUDENT_README)) continue; // it becomes README.md
            else copied.add(file);
        }
        int regions = 0, filesWithRegions = 0;
        List<String[]> texts = new ArrayList<>(); // {file, skeleton text} of the files that change
        for (String file : copied) {
            if (!isMarked(file)) continue;
            String text = read(project.resolve(file));
            if (!SolutionRegions.mentionsMarkers(text)) continue;
            SolutionRegions.Parse parse = SolutionRegions.parse(file, text);
            problems.addAll(parse.problems());
            if (!parse.ok() || parse.regions().isEmpty()) continue;
            List<Selection> forFile = only.stream().filter(s -> s.path().equals(file)).toList();
            if (!only.isEmpty() && forFile.isEmpty()) continue;
            for (Selection s : forFile) {
                if (s.line() > 0 && parse.regions().stream().noneMatch(r -> r.beginLine() == s.line())) {
                    problems.add(file + ":" + s.line() + ": --only: no BEGIN SOLUTION on this line");
                }
            }
            List<SolutionRegions.Region> chosen = parse.regions().stream()
                    .filter(r -> forFile.isEmpty() || forFile.stream().anyMatch(s -> s.line() == 0 || s.line() == r.beginLine()))
                    .toList();
            regions += chosen.size();
            filesWithRegions += chosen.isEmpty() ? 0 : 1;
            texts.add(new String[] {file, SolutionRegions.skeleton(file, text, chosen::contains)});
        }
        List<String> leftOut = new ArrayList<>(hidden);
        leftOut.addAll(instructor);
        problems.addAll(hiddenStillUsed(project, leftOut, copied));
        if (!problems.isEmpty()) {
            String first = problems.get(0);
            throw new BadInputException(problems.size() == 1
                    ? first
                    : first + "\n" + String.join("\n", problems.subList(1, problems.size())));
        }

        Path tmp = null;
        try {
            Files.createDirectories(out.getParent());
            tmp = Files.createTempDirectory(out.getParent(), "." + out.getFileName() + ".");
            for (String file : copied) {
                Path target = tmp.resolve(file);
                Files.createDirectories(target.getParent());
                Path source = studentReadme && file.equals("README.md") ? project.resolve(STUDENT_README) : project.resolve(file);
                Files.copy(source, target, StandardCopyOption.COPY_ATTRIBUTES);
            }
            if (studentReadme && !copied.contains("README.md")) {
                Files.copy(project.resolve(STUDENT_README), tmp.resolve("README.md"), StandardCopyOption.COPY_ATTRIBUTES);
            }
            for (String[] t : texts) Files.writeString(tmp.resolve(t[0]), t[1], StandardCharsets.UTF_8);
            if (Files.exists(out)) Files.delete(out); // empty, checked above
            try {
                Files.move(tmp, out, StandardCopyOption.ATOMIC_MOVE);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, out);
            }
            tmp = null;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the skeleton to " + out + ": " + e.getMessage(), e);
        } finally {
            if (tmp != null) deleteTree(tmp);
        }
        return new Report(copied.size() + (studentReadme && !copied.contains("README.md") ? 1 : 0), regions, filesWithRegions, hidden,
                instructor, studentReadme);
    }

    /** A region chosen with --only: a file, and the line of its BEGIN marker (0: every region of the file). */
    private record Selection(String path, int line) {
        static Selection parse(String spec) {
            int colon = spec.lastIndexOf(':');
            if (colon > 0 && spec.substring(colon + 1).matches("\\d+")) {
                return new Selection(normalise(spec.substring(0, colon)), Integer.parseInt(spec.substring(colon + 1)));
            }
            return new Selection(normalise(spec), 0);
        }

        private static String normalise(String path) {
            return Path.of(path).normalize().toString().replace('\\', '/');
        }
    }

    /** Whether the file's solution regions are marked with {@code //} markers (Java and GLSL). */
    public static boolean isMarked(String file) {
        int dot = file.lastIndexOf('.');
        return dot >= 0 && MARKED.contains(file.substring(dot + 1).toLowerCase(Locale.ROOT));
    }

    /** An instructor-only file: a test source with {@code @Tag("instructor")}, or anything in docs/instructor/. */
    public static boolean isInstructorOnly(Path project, String file) {
        if (file.startsWith(INSTRUCTOR_DOCS)) return true;
        if (!file.startsWith("src/test/") || !file.endsWith(".java")) return false;
        return INSTRUCTOR_TAG_IN_SOURCE.matcher(read(project.resolve(file))).find();
    }

    /** A hidden test: a test source with {@code @Tag("hidden")}, or anything in src/test/resources/hidden/. */
    public static boolean isHiddenTest(Path project, String file) {
        if (file.startsWith("src/test/resources/hidden/")) return true;
        if (!file.startsWith("src/test/") || !file.endsWith(".java")) return false;
        return HIDDEN_TAG_IN_SOURCE.matcher(read(project.resolve(file))).find();
    }

    /** Hidden test classes that a test left in the skeleton still names: the skeleton would not compile. */
    private static List<String> hiddenStillUsed(Path project, List<String> hidden, List<String> copied) {
        List<String> problems = new ArrayList<>();
        List<String> classes = hidden.stream().filter(f -> f.endsWith(".java"))
                .map(f -> f.substring(f.lastIndexOf('/') + 1, f.length() - ".java".length())).toList();
        if (classes.isEmpty()) return problems;
        for (String file : copied) {
            if (!file.startsWith("src/test/") || !file.endsWith(".java")) continue;
            String text = read(project.resolve(file));
            for (String c : classes) {
                if (Pattern.compile("\\b" + Pattern.quote(c) + "\\b").matcher(text).find()) {
                    problems.add(file + ": uses " + c + ", a hidden (@Tag(\"hidden\")) or instructor-only (@Tag(\"instructor\")) test class"
                            + " that the skeleton leaves out");
                }
            }
        }
        return problems;
    }

    /** The project's files, relative, with '/' separators, sorted; never target/, out/, .git/ or {@code exclude}. */
    static List<String> projectFiles(Path project, Path exclude) {
        List<String> files = gitFiles(project);
        if (files == null) files = walk(project);
        Set<String> kept = new TreeSet<>();
        for (String f : files) {
            Path p = project.resolve(f).normalize();
            String first = f.contains("/") ? f.substring(0, f.indexOf('/')) : f;
            if (NEVER_COPIED.contains(first) || p.startsWith(exclude) || !Files.isRegularFile(p)) continue;
            kept.add(f);
        }
        return new ArrayList<>(kept);
    }

    /** Tracked files plus untracked ones git does not ignore; null if this is not a git work tree. */
    private static List<String> gitFiles(Path project) {
        if (!Files.exists(project.resolve(".git"))) return null;
        try {
            Process git = new ProcessBuilder("git", "-C", project.toString(), "ls-files", "-z", "--cached", "--others",
                    "--exclude-standard")
                    .redirectError(ProcessBuilder.Redirect.DISCARD).start();
            byte[] bytes = git.getInputStream().readAllBytes();
            if (!git.waitFor(60, TimeUnit.SECONDS) || git.exitValue() != 0) return null;
            List<String> files = new ArrayList<>();
            for (String f : new String(bytes, StandardCharsets.UTF_8).split("\0")) if (!f.isEmpty()) files.add(f);
            return files;
        } catch (IOException e) {
            return null; // no git on this machine: walk the tree instead
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return null;
        }
    }

    private static List<String> walk(Path project) {
        List<String> files = new ArrayList<>();
        try {
            Files.walkFileTree(project, new SimpleFileVisitor<>() {
                @Override
                public FileVisitResult preVisitDirectory(Path dir, BasicFileAttributes attrs) {
                    return !dir.equals(project) && NEVER_COPIED.contains(dir.getFileName().toString())
                            ? FileVisitResult.SKIP_SUBTREE
                            : FileVisitResult.CONTINUE;
                }

                @Override
                public FileVisitResult visitFile(Path file, BasicFileAttributes attrs) {
                    files.add(project.relativize(file).toString().replace('\\', '/'));
                    return FileVisitResult.CONTINUE;
                }
            });
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return files;
    }

    private static boolean isEmptyDirectory(Path dir) {
        if (!Files.isDirectory(dir)) return false;
        try (Stream<Path> s = Files.list(dir)) {
            return s.findAny().isEmpty();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static String read(Path file) {
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new BadInputException(file, "cannot read: " + e.getMessage(), e);
        }
    }

    private static void deleteTree(Path dir) {
        try (Stream<Path> s = Files.walk(dir)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> {
                try {
                    Files.deleteIfExists(p);
                } catch (IOException ignored) {
                    // best effort: a half-written temporary folder beside --out
                }
            });
        } catch (IOException ignored) {
            // best effort
        }
    }
}
