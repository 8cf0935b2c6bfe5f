package viscomp.grading;

import static j2html.TagCreator.a;
import static j2html.TagCreator.attrs;
import static j2html.TagCreator.body;
import static j2html.TagCreator.caption;
import static j2html.TagCreator.code;
import static j2html.TagCreator.div;
import static j2html.TagCreator.each;
import static j2html.TagCreator.figcaption;
import static j2html.TagCreator.figure;
import static j2html.TagCreator.h1;
import static j2html.TagCreator.h2;
import static j2html.TagCreator.head;
import static j2html.TagCreator.html;
import static j2html.TagCreator.iff;
import static j2html.TagCreator.img;
import static j2html.TagCreator.meta;
import static j2html.TagCreator.p;
import static j2html.TagCreator.pre;
import static j2html.TagCreator.section;
import static j2html.TagCreator.span;
import static j2html.TagCreator.style;
import static j2html.TagCreator.table;
import static j2html.TagCreator.tbody;
import static j2html.TagCreator.td;
import static j2html.TagCreator.th;
import static j2html.TagCreator.thead;
import static j2html.TagCreator.title;
import static j2html.TagCreator.tr;

import j2html.tags.DomContent;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import viscomp.AtomicFiles;
import viscomp.grading.GradescopeResults.Lab;
import viscomp.grading.GradescopeResults.Run;
import viscomp.grading.PointsTable.Sheet;

/**
 * {@code target/grading/report.html}, written after every {@code mvn test} from its results.json: the points per
 * lab, then every graded test of the run with its outcome, message, where it went wrong and its hint, and for an
 * image test the expected, actual and diff pictures side by side (the PNGs the test wrote to
 * {@code target/image-failures/}, linked, not copied). One page, no scripts, readable without a server.
 */
public final class HtmlReport {
    private HtmlReport() {}

    /** The report's file name, beside results.json. */
    public static final String FILE = "report.html";

    private static final String CSS = """
            body { font: 15px/1.45 system-ui, sans-serif; margin: 1.5em auto; max-width: 1200px; padding: 0 1em; color: #222; }
            h1 { font-size: 1.5em; margin-bottom: .2em; } h2 { font-size: 1.2em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
            table.points { border-collapse: collapse; margin: .8em 0; }
            table.points th, table.points td { padding: .25em .8em; border-bottom: 1px solid #e3e3e3; text-align: left; }
            table.points td.num { text-align: right; font-variant-numeric: tabular-nums; }
            .test { border: 1px solid #ddd; border-left-width: 6px; border-radius: 4px; padding: .5em .9em; margin: .7em 0; }
            .test.passed { border-left-color: #2e7d32; } .test.failed { border-left-color: #c62828; }
            .test.not-done { border-left-color: #9e9e9e; } .test.needs-step { border-left-color: #ef6c00; }
            .outcome { font-weight: 600; margin-right: .6em; } .passed .outcome { color: #2e7d32; } .failed .outcome { color: #c62828; }
            .not-done .outcome { color: #616161; } .needs-step .outcome { color: #ef6c00; }
            .name { font-family: ui-monospace, monospace; } .points { color: #555; margin-left: .5em; }
            pre { background: #f6f6f6; padding: .5em .7em; white-space: pre-wrap; margin: .4em 0; }
            .hint { margin: .3em 0; } .where { color: #444; font-family: ui-monospace, monospace; font-size: .92em; }
            .images { display: flex; gap: 1em; flex-wrap: wrap; margin: .5em 0; }
            figure { margin: 0; } figure img { width: 300px; height: auto; image-rendering: pixelated; border: 1px solid #bbb; background: #fff; }
            figcaption { font-size: .9em; color: #444; text-align: center; }
            .partial { color: #ef6c00; } .muted { color: #666; }
            """;

    /** Writes the report for {@code results} to {@code file}; image paths in results.json are relative to {@code project}. */
    public static void write(GradescopeResults results, Path project, Path file) {
        String html = render(results, project, file.toAbsolutePath().getParent(), PointsTable.sheets(project));
        AtomicFiles.write(file, out -> out.write(html.getBytes(StandardCharsets.UTF_8)));
    }

    static String render(GradescopeResults results, Path project, Path reportDir, List<Sheet> sheets) {
        Run run = results.run();
        Map<String, Lab> labs = results.labs();
        List<String> order = new ArrayList<>(labs.keySet());
        order.sort(PointsTable.labOrder(sheets));
        List<GradescopeResults.Test> tests = results.tests() == null ? List.of() : results.tests();
        Map<String, List<GradescopeResults.Test>> byLab = new LinkedHashMap<>();
        for (String lab : order) byLab.put(lab, new ArrayList<>());
        for (GradescopeResults.Test t : tests) byLab.computeIfAbsent(lab(t), k -> new ArrayList<>()).add(t);
        double earned = 0, of = 0;
        for (Lab l : labs.values()) {
            earned += l.score();
            of += Math.max(l.labPoints(), l.maxScore());
        }
        boolean partial = labs.values().stream().anyMatch(Lab::partial);
        return "<!DOCTYPE html>\n" + html(
                head(meta().withCharset("utf-8"), title("viscomp-labs: " + PointsTable.points(earned) + " of " + PointsTable.points(of)
                        + " points"), style(CSS)),
                body(
                        h1("viscomp-labs: " + ScoreText.ofPoints(earned, of)),
                        p(span(run == null || run.selection() == null ? "the whole test suite" : run.selection()),
                                iff(partial, span(" — a partial run: some graded tests of these labs did not run").withClass("partial")),
                                iff(run != null && !run.finished(), span(" — the run did not finish: tests that did not run score 0")
                                        .withClass("partial")),
                                span(run == null
                                        ? ""
                                        : " (" + run.tests() + " tests in the run: " + run.passed() + " passed, "
                                                + run.failed() + " failed, " + run.skipped() + " skipped)")
                                        .withClass("muted")),
                        pointsTable(order, labs, earned, of),
                        each(byLab.entrySet(), e -> section(attrs("#" + e.getKey()), h2(e.getKey()),
                                each(e.getValue(), t -> test(t, project, reportDir)))),
                        iff(run != null && run.ungradedFailures() != null && !run.ungradedFailures().isEmpty(),
                                section(h2("Tests that are not graded and failed"),
                                        each(run == null || run.ungradedFailures() == null ? List.of() : run.ungradedFailures(),
                                                f -> div(span("FAILED").withClass("outcome"), span(f.name()).withClass("name"),
                                                        pre(f.message()),
                                                        iff(f.where() != null, div("where: " + f.where()).withClass("where")))
                                                        .withClass("test failed"))))))
                .render();
    }

    private static DomContent pointsTable(List<String> order, Map<String, Lab> labs, double earned, double of) {
        return table(caption("Points per lab"),
                thead(tr(th("lab"), th("points"), th("tests run"), th("passed"))),
                tbody(each(order, lab -> {
                    Lab l = labs.get(lab);
                    int inLab = Math.max(l.labTests(), l.tests());
                    return tr(td(a(lab).withHref("#" + lab)), td(ScoreText.ofPoints(l.score(), Math.max(l.labPoints(), l.maxScore())))
                            .withClass("num"),
                            td(l.tests() + " of " + inLab + (l.partial() ? " (partial)" : ""))
                                    .withClass(l.partial() ? "num partial" : "num"),
                            td(String.valueOf(l.testsPassed())).withClass("num"));
                }), tr(th("total"), th(ScoreText.ofPoints(earned, of)), th(""), th("")))).withClass("points");
    }

    private static DomContent test(GradescopeResults.Test t, Path project, Path reportDir) {
        GradescopeResults.Extra x = t.extraData();
        String outcome = x == null || x.outcome() == null ? t.status() : x.outcome();
        String css = switch (outcome) {
            case "passed" -> "passed";
            case "not-done" -> "not-done";
            case "needs-step" -> "needs-step";
            default -> "failed";
        };
        String label = t.output().lines().findFirst().orElse(outcome);
        label = label.contains(" (") ? label.substring(0, label.indexOf(" (")) : label;
        String name = t.name().substring(t.name().indexOf(": ") + 2);
        String message = x == null ? null : x.message();
        return div(
                div(span(label.toUpperCase(java.util.Locale.ROOT).startsWith("PASSED") ? "passed" : label).withClass("outcome"),
                        span(name).withClass("name"),
                        span(PointsTable.points(t.score()) + " of " + PointsTable.pointsWord(t.maxScore())).withClass("points")),
                iff(message != null && !css.equals("passed"), pre(message)),
                iff(x != null && x.where() != null && !css.equals("passed"),
                        div("where: " + (x == null ? "" : x.where())).withClass("where")),
                iff(x != null && x.hint() != null, p(span("hint: ").withStyle("font-weight:600"), code(x == null ? "" : x.hint()))
                        .withClass("hint")),
                iff(x != null && !x.images().isEmpty(), images(x == null ? List.of() : x.images(), project, reportDir)))
                .withClass("test " + css);
    }

    /** The images a test wrote, grouped by comparison: NAME-expected, NAME-actual, NAME-diff side by side. */
    private static DomContent images(List<String> files, Path project, Path reportDir) {
        Map<String, Map<String, String>> groups = new LinkedHashMap<>();
        for (String f : files) {
            String stem = f.replaceAll("\\.png$", "");
            String kind = "image";
            for (String k : List.of("expected", "actual", "diff")) {
                if (stem.endsWith("-" + k)) {
                    kind = k;
                    stem = stem.substring(0, stem.length() - k.length() - 1);
                }
            }
            groups.computeIfAbsent(stem, k -> new LinkedHashMap<>()).put(kind, f);
        }
        List<DomContent> rows = new ArrayList<>();
        for (Map.Entry<String, Map<String, String>> g : groups.entrySet()) {
            List<DomContent> cells = new ArrayList<>();
            for (String kind : List.of("expected", "actual", "diff", "image")) {
                String f = g.getValue().get(kind);
                if (f == null) continue;
                String src = reportDir.relativize(project.toAbsolutePath().normalize().resolve(f)).toString().replace('\\', '/');
                String what = Path.of(g.getKey()).getFileName() + (kind.equals("image") ? "" : ": " + kind);
                cells.add(figure(a(img().withSrc(src).withAlt(what)).withHref(src), figcaption(what)));
            }
            rows.add(div(cells.toArray(new DomContent[0])).withClass("images"));
        }
        return div(rows.toArray(new DomContent[0]));
    }

    private static String lab(GradescopeResults.Test t) {
        if (t.extraData() != null && t.extraData().lab() != null) return t.extraData().lab();
        return t.name().substring(0, Math.max(0, t.name().indexOf(": ")));
    }
}
