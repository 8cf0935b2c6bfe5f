package viscomp.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import viscomp.grading.AutograderBundle;

@Command(name = "autograder", description = "Write Gradescope's autograder: DIR/autograder.zip (setup.sh and run_autograder at its"
        + " root, the pristine project with the hidden tests, the manifest of the files students change) and the same files"
        + " unpacked in DIR/autograder/ (docs/instructor/autograder.md).")
final class AutograderCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "the folder for autograder.zip and autograder/")
    Path out;

    @Option(names = "--project", defaultValue = ".", paramLabel = "DIR", description = "the full project (default: the current folder)")
    Path project;

    @Override
    public Integer call() {
        AutograderBundle.Report report = AutograderBundle.make(project, out);
        spec.commandLine().getOut().println("wrote " + report.zip() + " (" + report.files() + " files) and " + report.unpacked()
                + "; students change " + report.manifest().size() + " files (" + AutograderBundle.MANIFEST + "); upload the zip on"
                + " Gradescope's Configure Autograder page");
        return Main.OK;
    }
}
