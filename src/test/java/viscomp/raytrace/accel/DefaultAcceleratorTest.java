package viscomp.raytrace.accel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import viscomp.grading.SolutionRegions;

/**
 * Which structure renders by default: the BVH in the project, the kd-tree in the student skeleton (which has the
 * BVH's steps to write). Instructor-only: a student who has written both steps keeps the kd-tree until they
 * change {@link Accelerators#DEFAULT}, and nothing should fail for that.
 */
@Tag("hidden")
@Tag("raytrace-bvh")
class DefaultAcceleratorTest {
    @Test
    void theProjectRendersWithTheBvhAndTheSkeletonWithTheKdTree() throws IOException {
        assertEquals(AcceleratorKind.BVH, Accelerators.best(), "the fastest structure is the project's default");
        Path project = Path.of(System.getProperty("viscomp.project.dir", ".")).toAbsolutePath();
        String file = "src/main/java/viscomp/raytrace/accel/Accelerators.java";
        String skeleton = SolutionRegions.skeleton(file, Files.readString(project.resolve(file), StandardCharsets.UTF_8), r -> true);
        assertTrue(skeleton.contains("static final AcceleratorKind DEFAULT = AcceleratorKind.KDTREE;"),
                "the skeleton's Accelerators should default to the kd-tree (its BVH steps are stubs):\n" + skeleton);
    }
}
