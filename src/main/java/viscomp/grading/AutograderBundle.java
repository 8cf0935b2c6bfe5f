package viscomp.grading;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;

import org.apache.commons.compress.archivers.zip.ZipArchiveEntry;
import org.apache.commons.compress.archivers.zip.ZipArchiveOutputStream;

import viscomp.BadInputException;

/**
 * Gradescope's autograder: {@code autograder.zip} with {@code setup.sh} and {@code run_autograder} at its root (Gradescope
 * unpacks it at {@code /autograder/source}), the pristine project the submissions are copied over (the student skeleton
 * with the hidden tests: stubs where students write, so a file a student does not upload scores nothing), the JVM wrapper
 * that runs the tests as the unprivileged user, and {@value #MANIFEST}: the files a student may change, one a line, made
 * here from the solution regions (every file that has one, GLSL included) and {@link #ADDED_FILES}, so it cannot go stale.
 * The same files are written unpacked beside the zip. docs/instructor/autograder.md says how it grades and why.
 */
public final class AutograderBundle {
    private AutograderBundle() {}

    /** The manifest of the files students change, at the bundle's root. */
    public static final String MANIFEST = "student-files.txt";
    /** The pristine project, in the bundle. */
    public static final String PROJECT = "project";
    /** The scripts at the bundle's root (src/main/resources/autograder/), executable. */
    public static final List<String> SCRIPTS = List.of("setup.sh", "run_autograder", "student-java");
    /**
     * Files a lab sheet tells students to add (they hold no solution region, since the project has none of them): none
     * today; labs/*.md ask only for code inside the files that have regions (checked by AutograderBundleTest).
     */
    public static final List<String> ADDED_FILES = List.of();

    public record Report(Path zip, Path unpacked, int files, List<String> manifest) {}

    /** The files a student may change: every project file with a solution region (not tests), and {@link #ADDED_FILES}. */
    public static List<String> studentFiles(Path project) {
        List<String> files = new ArrayList<>();
        for (String file : SkeletonMaker.projectFiles(project, null)) {
            if (!SkeletonMaker.isMarked(file) || file.startsWith("src/test/")) continue;
            String text = SkeletonMaker.read(project.resolve(file));
            if (!SolutionRegions.mentionsMarkers(text)) continue;
            SolutionRegions.Parse parse = SolutionRegions.parse(file, text);
            if (!parse.ok()) throw new BadInputException(String.join("\n", parse.problems()));
            if (!parse.regions().isEmpty()) files.add(file);
        }
        files.addAll(ADDED_FILES);
        return files.stream().distinct().sorted().toList();
    }

    /** Writes {@code out/autograder.zip} and {@code out/autograder/}; nothing is left in {@code out} if it fails. */
    public static Report make(Path project, Path out) {
        project = project.toAbsolutePath().normalize();
        out = out.toAbsolutePath().normalize();
        Path zip = out.resolve("autograder.zip"), unpacked = out.resolve("autograder");
        if (Files.exists(zip) || Files.exists(unpacked)) {
            throw new BadInputException(out, "already holds autograder.zip or autograder/: give a new folder");
        }
        if (out.startsWith(project) && !out.startsWith(project.resolve("target"))) {
            throw new BadInputException(out, "--out inside the project (other than target/) would end up in the bundle itself");
        }
        List<String> manifest = studentFiles(project);
        Path tmp = null;
        try {
            Files.createDirectories(out);
            tmp = Files.createTempDirectory(out, ".autograder.");
            Files.setPosixFilePermissions(tmp, PosixFilePermissions.fromString("rwxr-xr-x"));
            SkeletonMaker.make(new SkeletonMaker.Options(project, tmp.resolve(PROJECT), true, List.of()));
            Files.writeString(tmp.resolve(MANIFEST), String.join("\n", manifest) + "\n", StandardCharsets.UTF_8);
            for (String script : SCRIPTS) {
                try (InputStream in = AutograderBundle.class.getResourceAsStream("/autograder/" + script)) {
                    if (in == null) throw new IllegalStateException("the jar has no /autograder/" + script);
                    Files.copy(in, tmp.resolve(script));
                }
                Files.setPosixFilePermissions(tmp.resolve(script), PosixFilePermissions.fromString("rwxr-xr-x"));
            }
            Path tmpZip = out.resolve(".autograder.zip.tmp");
            int files = zip(tmp, tmpZip);
            move(tmpZip, zip);
            move(tmp, unpacked);
            tmp = null;
            return new Report(zip, unpacked, files, manifest);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the autograder to " + out + ": " + e.getMessage(), e);
        } finally {
            if (tmp != null) SkeletonMaker.deleteTree(tmp);
            try {
                Files.deleteIfExists(out.resolve(".autograder.zip.tmp"));
            } catch (IOException e) {
                // a stray temporary file; the zip itself is complete or absent
            }
        }
    }

    private static void move(Path from, Path to) throws IOException {
        try {
            Files.move(from, to, StandardCopyOption.ATOMIC_MOVE);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(from, to);
        }
    }

    /** Zips the folder's contents (paths relative to it, so setup.sh is at the root), scripts with mode 755. */
    private static int zip(Path dir, Path zip) throws IOException {
        int n = 0;
        try (OutputStream raw = Files.newOutputStream(zip);
                ZipArchiveOutputStream z = new ZipArchiveOutputStream(raw);
                Stream<Path> walk = Files.walk(dir)) {
            for (Path f : walk.filter(Files::isRegularFile).sorted(Comparator.comparing(Path::toString)).toList()) {
                String name = dir.relativize(f).toString().replace('\\', '/');
                ZipArchiveEntry entry = new ZipArchiveEntry(name);
                entry.setUnixMode(Files.isExecutable(f) ? 0100755 : 0100644);
                entry.setTime(Files.getLastModifiedTime(f).toMillis());
                z.putArchiveEntry(entry);
                Files.copy(f, z);
                z.closeArchiveEntry();
                n++;
            }
            z.finish();
        }
        return n;
    }
}
