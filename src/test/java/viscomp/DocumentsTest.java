package viscomp;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.SkeletonMaker;
import viscomp.grading.junit.GradingListener;

/**
 * The documents: every relative link in README.md, docs/**.md and labs/*.md points at a file that exists, and a link
 * with a #fragment at a heading of that file (GitHub's anchors); the student README is a page for students. Checked twice: in this project, and in the student
 * skeleton as {@code skeleton} lays it out, where docs/student/README.md is the README, docs/instructor/ and
 * the instructor-only tests are left out, so a sheet or a doc that the skeleton keeps must not link to them.
 * Instructor-only: the skeleton's own tree is this test's second half.
 */
@Tag("hidden")
class DocumentsTest {
    static final Path PROJECT = Path.of(System.getProperty(GradingListener.PROJECT_PROPERTY, ".")).toAbsolutePath();
    static final String STUDENT_README = "docs/student/README.md";
    static final String INSTRUCTOR_DOCS = "docs/instructor/";

    static final Pattern MARKDOWN_LINK = Pattern.compile("!?\\[[^\\]]*\\]\\(\\s*<?([^)\\s>]+)>?(?:\\s+\"[^\"]*\")?\\s*\\)");
    static final Pattern HTML_LINK = Pattern.compile("<(?:img|a)\\b[^>]*?\\b(?:src|href)=\"([^\"]+)\"");
    static final Pattern HEADING = Pattern.compile("^#{1,6}\\s+(.*?)\\s*#*\\s*$");

    /** A document as it lies in one tree: its path there, and its text. */
    record Doc(String path, String text) {}

    @Test
    void everyRelativeLinkInTheProjectsDocsPointsAtAFileAndHeadingThatExist() {
        List<String> broken = new ArrayList<>();
        Map<String, String> tree = projectTree();
        // The student README's links start at the root, where the skeleton puts it.
        for (String path : documents()) {
            String as = path.equals(STUDENT_README) ? "README.md" : path;
            broken.addAll(brokenLinks(new Doc(as, read(path)), tree::get, "the project" + (as.equals(path) ? "" : " (from " + path + ")")));
        }
        if (!broken.isEmpty()) fail(broken.size() + " broken links:\n  " + String.join("\n  ", broken));
    }

    @Test
    void everyRelativeLinkStillPointsAtAFileAndHeadingInTheStudentSkeleton() {
        List<String> broken = new ArrayList<>();
        Map<String, String> tree = skeletonTree();
        for (String path : documents()) {
            if (path.startsWith(INSTRUCTOR_DOCS) || path.equals("README.md")) continue;
            String as = path.equals(STUDENT_README) ? "README.md" : path;
            broken.addAll(brokenLinks(new Doc(as, read(path)), tree::get, "the skeleton"));
        }
        if (!broken.isEmpty()) fail(broken.size() + " links that break in the student skeleton:\n  " + String.join("\n  ", broken));
    }

    @Test
    void theStudentReadmeIsAPageWithoutInstructorMaterial() {
        String text = read(STUDENT_README);
        long lines = text.lines().count();
        assertTrue(lines <= 150, STUDENT_README + " is the skeleton's README: at most 150 lines, not " + lines);
        String prose = text.replaceAll("(?s)<!--.*?-->", "");
        for (String instructorOnly : List.of("docs/instructor", "SOLUTION", "STUB:", "--with-hidden-tests", "honesty", "updatePoints",
                "skeleton --out", "@Tag", "@Graded", "instructor")) {
            assertTrue(!prose.contains(instructorOnly), STUDENT_README + " speaks of \"" + instructorOnly + "\", which is for instructors");
        }
        for (String needed : List.of("./mvnw test", "mvnw.cmd", "mvn", "-Dgroups=", "target/grading/report.html", "snapshot", "render",
                "labs/", "Windows", "macOS", "Linux", "xvfb-run")) {
            assertTrue(prose.contains(needed), STUDENT_README + " tells a student about " + needed);
        }
    }

    @Test
    void theCheckerFindsLinksAndAnchorsAndRejectsBrokenOnes() {
        // The checker must not be blind: a good link, a good anchor, a missing file, a missing heading, and links in
        // code (which are not links) left alone.
        String text = "# Title\n## The ray tracer: `render`\n"
                + "[ok](a.md) ![pic](docs/b.png) [anchor](a.md#the-ray-tracer-render) <img src=\"docs/b.png\" width=\"9\">"
                + " [web](https://example.org/x) [here](#title)\n"
                + "[gone](docs/missing.md) [bad anchor](a.md#nowhere) <img src=\"nope.png\">\n"
                + "`[code](not/a/link.md)`\n```\n[block](not/a/link.md)\n```\n";
        Map<String, String> tree = Map.of("a.md", text, "docs/b.png", "");
        List<String> broken = brokenLinks(new Doc("a.md", text), tree::get, "test");
        assertEquals(3, broken.size(), broken.toString());
        assertTrue(broken.get(0).contains("docs/missing.md") && broken.get(1).contains("#nowhere") && broken.get(2).contains("nope.png"),
                broken.toString());
    }

    /** README.md, docs/**.md and labs/*.md, as paths relative to the project. */
    private static List<String> documents() {
        List<String> docs = new ArrayList<>(List.of("README.md"));
        for (String dir : List.of("docs", "labs")) {
            try (Stream<Path> files = Files.walk(PROJECT.resolve(dir))) {
                files.filter(f -> f.toString().endsWith(".md")).map(f -> PROJECT.relativize(f).toString().replace('\\', '/')).sorted()
                        .forEach(docs::add);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return docs;
    }

    /** Every file of the project (path to its text, for Markdown files; "" for others), and every folder. */
    private static Map<String, String> projectTree() {
        Map<String, String> tree = new HashMap<>();
        try (Stream<Path> files = Files.walk(PROJECT)) {
            files.forEach(f -> {
                String rel = PROJECT.relativize(f).toString().replace('\\', '/');
                if (rel.startsWith("target") || rel.startsWith(".git/") || rel.equals(".git")) return;
                tree.put(rel, f.toString().endsWith(".md") && Files.isRegularFile(f) ? read(rel) : "");
            });
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return tree;
    }

    /** The project as the skeleton has it: the student README as README.md, no instructor docs, no hidden tests. */
    private static Map<String, String> skeletonTree() {
        Map<String, String> tree = new HashMap<>();
        for (Map.Entry<String, String> e : projectTree().entrySet()) {
            String path = e.getKey();
            if (path.startsWith(INSTRUCTOR_DOCS) || path.equals(INSTRUCTOR_DOCS.substring(0, INSTRUCTOR_DOCS.length() - 1))) continue;
            if (path.equals(STUDENT_README) || path.equals("README.md")) continue;
            if (path.startsWith("src/test/") && Files.isRegularFile(PROJECT.resolve(path)) && SkeletonMaker.isHiddenTest(PROJECT, path))
                continue;
            tree.put(path, e.getValue());
        }
        tree.put("README.md", read(STUDENT_README));
        return tree;
    }

    /** "file: link: why" for each relative link of {@code doc} that does not resolve in {@code tree} (path to text, or null). */
    static List<String> brokenLinks(Doc doc, java.util.function.Function<String, String> tree, String where) {
        List<String> broken = new ArrayList<>();
        for (String link : links(doc.text())) {
            if (link.matches("^[a-zA-Z][a-zA-Z0-9+.-]*:.*")) continue; // https:, mailto:: not a file
            int hash = link.indexOf('#');
            String file = hash < 0 ? link : link.substring(0, hash);
            String fragment = hash < 0 ? null : link.substring(hash + 1);
            String target = file.isEmpty() ? doc.path() : resolve(doc.path(), file);
            String text = target == null ? null : tree.apply(target);
            if (text == null) {
                broken.add(doc.path() + ": " + link + ": no such file in " + where + (target == null ? "" : " (" + target + ")"));
            } else if (fragment != null && !fragment.isEmpty() && target.endsWith(".md") && !anchors(text).contains(fragment)) {
                broken.add(doc.path() + ": " + link + ": " + target + " has no heading with the anchor #" + fragment);
            }
        }
        return broken;
    }

    /** The link targets in Markdown text, outside code blocks and code spans. */
    static List<String> links(String text) {
        List<String> links = new ArrayList<>();
        boolean fence = false;
        for (String line : text.split("\n", -1)) {
            if (line.strip().startsWith("```")) {
                fence = !fence;
                continue;
            }
            if (fence) continue;
            String prose = line.replaceAll("`[^`]*`", "code");
            for (Pattern p : List.of(MARKDOWN_LINK, HTML_LINK)) {
                Matcher m = p.matcher(prose);
                while (m.find()) links.add(m.group(1));
            }
        }
        return links;
    }

    /** GitHub's anchors of a Markdown file's headings: lower case, punctuation dropped, spaces as hyphens, repeats numbered. */
    static Set<String> anchors(String text) {
        Set<String> anchors = new LinkedHashSet<>();
        Map<String, Integer> seen = new HashMap<>();
        boolean fence = false;
        for (String line : text.split("\n", -1)) {
            if (line.strip().startsWith("```")) fence = !fence;
            if (fence) continue;
            Matcher m = HEADING.matcher(line);
            if (!m.matches()) continue;
            String slug = m.group(1).toLowerCase(java.util.Locale.ROOT).replaceAll("[^\\p{L}\\p{N} _-]", "").replace(' ', '-');
            int n = seen.merge(slug, 1, Integer::sum) - 1;
            anchors.add(n == 0 ? slug : slug + "-" + n);
        }
        return anchors;
    }

    /** {@code link} relative to the folder of {@code from}, normalised; null if it leaves the project. */
    private static String resolve(String from, String link) {
        Path base = Path.of(from).getParent();
        Path p = (base == null ? Path.of(link) : base.resolve(link)).normalize();
        String s = p.toString().replace('\\', '/');
        if (s.startsWith("..")) return null;
        return s.endsWith("/") ? s.substring(0, s.length() - 1) : s;
    }

    private static String read(String path) {
        try {
            return Files.readString(PROJECT.resolve(path), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
