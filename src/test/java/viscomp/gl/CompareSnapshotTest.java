package viscomp.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.time.Duration;
import java.util.List;
import java.util.Optional;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;

import viscomp.testing.Images;
import viscomp.texture.Labs;
import viscomp.texture.MipmapFiltersLab;
import viscomp.texture.ShadowMapLab;

/**
 * {@code snapshot LAB --compare A,B}: each half is, pixel for pixel, the snapshot its mode makes alone at the
 * half's size (same camera, same time), and the labels cover only their boxes.
 */
@Tag("instructor") // the lecture hall's tools: an instructor's, not in the student's skeleton
@ExtendWith(GlExtension.class)
class CompareSnapshotTest {
    static final Duration TIMEOUT = Duration.ofMinutes(2);

    @Test
    void eachHalfIsExactlyTheSnapshotOfItsModeAlone(GlThread gl) {
        // An odd width: the left half is 150 wide, the right one 151.
        check(gl, "mipmap-filters", "nearest", "linear-mipmap-linear", 301, 160);
        // Two instances of a lab with a cached pass and its own framebuffers on one context must not disturb each other.
        check(gl, "shadow-map", "no-bias", "pcf", 256, 128);
        check(gl, "supersampling", "one-sample", "msaa-4x", 256, 128);
    }

    private void check(GlThread gl, String name, String a, String b, int w, int h) {
        GlLab<?> left = Labs.byName(name), right = Labs.byName(name), aloneA = Labs.byName(name), aloneB = Labs.byName(name);
        left.selectMode(a);
        right.selectMode(b);
        aloneA.selectMode(a);
        aloneB.selectMode(b);
        BufferedImage both = Snapshots.renderSideBySide(gl, left, right, w, h, 2, TIMEOUT, Caption.Detail.OFF);
        List<Rect> halves = Snapshots.sideBySide(w, h);
        assertEquals(new Rect(0, 0, w / 2, h), halves.get(0));
        assertEquals(new Rect(w / 2, 0, w - w / 2, h), halves.get(1));
        BufferedImage expectedLeft = Snapshots.renderSelectedMode(gl, aloneA, w / 2, h, 2, TIMEOUT);
        BufferedImage expectedRight = Snapshots.renderSelectedMode(gl, aloneB, w - w / 2, h, 2, TIMEOUT);
        Images.assertSimilar(expectedLeft, both.getSubimage(0, 0, w / 2, h), 0, 0, "compare-" + name + "-left");
        Images.assertSimilar(expectedRight, both.getSubimage(w / 2, 0, w - w / 2, h), 0, 0, "compare-" + name + "-right");
        assertTrue(differ(expectedLeft, expectedRight) > 0, name + ": the two modes differ, so the halves are not trivially equal");
    }

    @Test
    void eachHalfIsLabelledWithItsModeAndTheLabelsCoverOnlyTheirBoxes(GlThread gl) {
        int w = 800, h = 300;
        MipmapFiltersLab left = new MipmapFiltersLab(), right = new MipmapFiltersLab();
        left.selectMode(MipmapFiltersLab.Mode.NEAREST);
        right.selectMode(MipmapFiltersLab.Mode.ANISOTROPIC_2X);
        BufferedImage labelled = Snapshots.renderSideBySide(gl, left, right, w, h, 1, TIMEOUT, Caption.Detail.BRIEF);
        MipmapFiltersLab l2 = new MipmapFiltersLab(), r2 = new MipmapFiltersLab();
        l2.selectMode(MipmapFiltersLab.Mode.NEAREST);
        r2.selectMode(MipmapFiltersLab.Mode.ANISOTROPIC_2X);
        BufferedImage bare = Snapshots.renderSideBySide(gl, l2, r2, w, h, 1, TIMEOUT, Caption.Detail.OFF);

        List<Rect> halves = Snapshots.sideBySide(w, h);
        Caption.Side[] sides = {Caption.Side.LEFT, Caption.Side.RIGHT};
        GlLab<?>[] labs = {left, right};
        Rect[] boxes = new Rect[2];
        for (int i = 0; i < 2; i++) {
            List<TextBlock.Line> lines = Caption.lines(Caption.Facts.of(labs[i], false, Optional.empty()), null, sides[i], false,
                    Caption.Detail.BRIEF);
            TextBlock block = Caption.block(lines, h, Caption.maxWidth(halves.get(i), h), false);
            boxes[i] = Caption.place(halves.get(i), block, h);
            assertTrue(halves.get(i).contains(boxes[i].x(), boxes[i].y()) && boxes[i].right() <= halves.get(i).right(),
                    "label " + i + " " + boxes[i] + " lies in its half " + halves.get(i));
            String mode = labs[i].mode().id();
            assertTrue(block.text().contains(labs[i].modes().indexOf(labs[i].mode()) + 1 + "/14 " + mode), block.text());
        }
        assertTrue(Caption.lines(Caption.Facts.of(left, false, Optional.empty()), null, Caption.Side.LEFT, false, Caption.Detail.BRIEF)
                .get(0).text().startsWith("mipmap-filters"), "the left label names the lab");
        int[] inside = new int[2];
        int outside = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                boolean d = labelled.getRGB(x, y) != bare.getRGB(x, y);
                if (boxes[0].contains(x, y)) inside[0] += d ? 1 : 0;
                else if (boxes[1].contains(x, y)) inside[1] += d ? 1 : 0;
                else outside += d ? 1 : 0;
            }
        }
        assertEquals(0, outside, "outside the labels the picture is the unlabelled comparison's");
        for (int i = 0; i < 2; i++) {
            assertTrue(inside[i] > boxes[i].width() * boxes[i].height() / 2, "label " + i + " is drawn in " + boxes[i] + ": " + inside[i]);
        }
    }

    @Test
    void aComparisonOfTheSameModeTwiceHasEqualHalves(GlThread gl) {
        ShadowMapLab left = new ShadowMapLab(), right = new ShadowMapLab();
        BufferedImage both = Snapshots.renderSideBySide(gl, left, right, 200, 100, 1, TIMEOUT, Caption.Detail.OFF);
        assertEquals(0, differ(both.getSubimage(0, 0, 100, 100), both.getSubimage(100, 0, 100, 100)), "same camera, same time");
    }

    static int differ(BufferedImage a, BufferedImage b) {
        int n = 0;
        for (int y = 0; y < a.getHeight(); y++) for (int x = 0; x < a.getWidth(); x++) n += a.getRGB(x, y) != b.getRGB(x, y) ? 1 : 0;
        return n;
    }
}
