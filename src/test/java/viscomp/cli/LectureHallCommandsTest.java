package viscomp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

import viscomp.gl.GlExtension;
import viscomp.testing.Cli;

/** {@code snapshot --caption} and {@code --compare} from the command line, and their bad input. */
@Tag("instructor") // the lecture hall's tools: an instructor's, not in the student's skeleton
@ExtendWith(GlExtension.class)
class LectureHallCommandsTest {
    @TempDir
    Path dir;

    @Test
    void captionDrawsOnlyInTheTopLeftCornerAndBriefIsSmallerThanFull() throws Exception {
        BufferedImage plain = snapshot("plain", "shadow-map", "--mode", "no-bias");
        BufferedImage full = snapshot("full", "shadow-map", "--mode", "no-bias", "--caption");
        BufferedImage brief = snapshot("brief", "shadow-map", "--mode", "no-bias", "--caption=brief");
        int[] fullBox = changedBox(plain, full), briefBox = changedBox(plain, brief);
        assertTrue(fullBox[0] < 40 && fullBox[1] < 40, "the caption starts at the top left: " + Arrays.toString(fullBox));
        assertTrue(fullBox[3] < plain.getHeight() / 2, "and leaves most of the picture alone: " + Arrays.toString(fullBox));
        assertTrue(briefBox[3] < fullBox[3], "brief leaves the description out, so its box is lower");
    }

    @Test
    void compareWritesTwoHalvesAndRefusesBadModes() throws Exception {
        BufferedImage both = snapshot("both", "wrap-modes", "--compare", "repeat,clamp-to-edge", "--size", "400x200");
        assertEquals(400, both.getWidth());
        assertEquals(200, both.getHeight());

        Path out = dir.resolve("bad.png");
        Cli.Result withMode = Cli.run("snapshot", "wrap-modes", "--compare", "repeat,clamp-to-edge", "--mode", "repeat", "--out",
                out.toString());
        assertEquals(2, withMode.code(), withMode.err());
        assertTrue(withMode.err().contains("without --mode"), withMode.err());
        Cli.Result one = Cli.run("snapshot", "wrap-modes", "--compare", "repeat", "--out", out.toString());
        assertEquals(2, one.code(), one.err());
        assertTrue(one.err().contains("two modes as A,B"), one.err());
        Cli.Result unknown = Cli.run("snapshot", "wrap-modes", "--compare", "repeat,rapeat", "--out", out.toString());
        assertEquals(2, unknown.code(), unknown.err());
        assertTrue(unknown.err().contains("unknown mode 'rapeat'"), unknown.err());
        Cli.Result caption = Cli.run("snapshot", "wrap-modes", "--caption=loud", "--out", out.toString());
        assertEquals(2, caption.code(), caption.err());
        assertTrue(caption.err().contains("--caption takes full or brief"), caption.err());
        assertFalse(Files.exists(out), "no picture from bad input");
    }

    /** {@code snapshot LAB ARGS --out NAME.png}, 640x360 unless the arguments give a size. */
    private BufferedImage snapshot(String name, String lab, String... args) throws Exception {
        Path png = dir.resolve(name + ".png");
        List<String> all = new ArrayList<>(List.of("snapshot", lab));
        all.addAll(List.of(args));
        if (!all.contains("--size")) all.addAll(List.of("--size", "640x360"));
        all.addAll(List.of("--out", png.toString()));
        Cli.Result r = Cli.run(all.toArray(String[]::new));
        assertEquals(0, r.code(), r.err());
        return ImageIO.read(png.toFile());
    }

    /** The bounding box {x0, y0, x1, y1} of the pixels that differ. */
    private static int[] changedBox(BufferedImage a, BufferedImage b) {
        int x0 = Integer.MAX_VALUE, y0 = Integer.MAX_VALUE, x1 = -1, y1 = -1;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                if (a.getRGB(x, y) == b.getRGB(x, y)) continue;
                x0 = Math.min(x0, x);
                y0 = Math.min(y0, y);
                x1 = Math.max(x1, x);
                y1 = Math.max(y1, y);
            }
        }
        assertTrue(x1 >= 0, "the caption changed some pixels");
        return new int[] {x0, y0, x1, y1};
    }
}
