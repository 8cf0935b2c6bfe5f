package viscomp.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import viscomp.grading.SkeletonMaker;

@Command(name = "skeleton", description = "Write the student version of the project: solution regions replaced by their"
        + " stubs, hidden (@Tag(\"hidden\")) and instructor-only (@Tag(\"instructor\"), docs/instructor/) files left out,"
        + " docs/student/README.md as its README.md, everything else the same.")
final class SkeletonCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "a new (or empty) folder for the student project")
    Path out;

    @Option(names = "--project", defaultValue = ".", paramLabel = "DIR", description = "the project to strip (default: the current folder)")
    Path project;

    @Option(names = "--with-hidden-tests", description = "keep the hidden tests: the submission as the autograder runs it"
            + " (CI's honesty check); instructor-only files stay out")
    boolean withHiddenTests;

    @Option(names = "--only", paramLabel = "FILE[:LINE]", description = "stub only the regions of FILE (or the one whose BEGIN"
            + " SOLUTION is on LINE), keeping every other solution: to check that a region's graded tests fail without it")
    List<String> only = new ArrayList<>();

    @Override
    public Integer call() {
        SkeletonMaker.Report report = SkeletonMaker.make(new SkeletonMaker.Options(project, out, withHiddenTests, only));
        spec.commandLine().getOut().println("wrote " + out + ": " + report.files() + " files; " + report.regions()
                + " solution regions in " + report.filesWithRegions() + " files replaced by their stubs; "
                + (withHiddenTests ? "hidden tests kept" : report.hiddenLeftOut().size() + " hidden test files left out") + "; "
                + report.instructorLeftOut().size() + " instructor-only files left out"
                + (report.studentReadme() ? "; README.md is " + SkeletonMaker.STUDENT_README : ""));
        return Main.OK;
    }
}
