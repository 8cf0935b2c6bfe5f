package viscomp.grading.junit;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;

import java.nio.file.Path;

import viscomp.AtomicFiles;

/**
 * The autograder's catalog of graded tests (lab, points, hint, class, method, hidden), as JSON: setup.sh runs it once on the
 * pristine project ({@code mvn exec:java -Dexec.classpathScope=test -Dexec.mainClass=viscomp.grading.junit.CatalogExport
 * -Dexec.args=FILE}), before any student code exists, and run_autograder scores from it (viscomp.grading.AutograderScore).
 */
public final class CatalogExport {
    private CatalogExport() {}

    public static void main(String[] args) {
        if (args.length != 1) throw new IllegalArgumentException("usage: CatalogExport FILE");
        var catalog = GradedCatalog.ofTheseTests();
        if (catalog.isEmpty()) throw new IllegalStateException("no graded tests in " + GradedCatalog.testClasses());
        ObjectMapper json = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        AtomicFiles.write(Path.of(args[0]), out -> json.writeValue(out, catalog));
        System.out.println("catalog: " + catalog.size() + " graded tests written to " + args[0]);
    }
}
