package viscomp.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Font;
import java.awt.font.FontRenderContext;
import java.awt.image.BufferedImage;
import java.time.Duration;
import java.util.List;
import java.util.Optional;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;

import viscomp.testing.Images;
import viscomp.texture.Labs;
import viscomp.texture.ShadowMapLab;

/**
 * The caption over a snapshot ({@code snapshot --caption}), by pixels: it is there, only where the model says,
 * large enough to read from the back of a lecture hall, and it says the parameters the frame was drawn with.
 */
@Tag("instructor") // the lecture hall's tools: an instructor's, not in the student's skeleton
@ExtendWith(GlExtension.class)
class CaptionTest {
    static final Duration TIMEOUT = Duration.ofMinutes(2);
    static final int W = 1280, H = 720;

    @Test
    void theCaptionCoversItsBoxAndNothingElseAndItsTextIsOverThreePercentOfTheHeight(GlThread gl) {
        ShadowMapLab plain = new ShadowMapLab(), captioned = new ShadowMapLab();
        plain.selectMode(ShadowMapLab.Mode.NO_BIAS);
        captioned.selectMode(ShadowMapLab.Mode.NO_BIAS);
        BufferedImage without = Snapshots.renderSelectedMode(gl, plain, W, H, 1, TIMEOUT);
        BufferedImage with = Snapshots.renderCaptioned(gl, captioned, W, H, 1, TIMEOUT, Caption.Detail.FULL);

        TextBlock block = Caption.block(Caption.lines(Caption.Facts.of(captioned, false, Optional.empty()), null, Caption.Side.ALONE,
                false, Caption.Detail.FULL), H, Caption.maxWidth(new Rect(0, 0, W, H), H), false);
        Rect box = Caption.place(new Rect(0, 0, W, H), block, H);
        int inside = 0, outside = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                boolean differs = with.getRGB(x, y) != without.getRGB(x, y);
                if (box.contains(x, y)) inside += differs ? 1 : 0;
                else outside += differs ? 1 : 0;
            }
        }
        if (outside > 0 || inside < box.width() * box.height() / 2) {
            Images.writeFailure("caption-box", without, with, null);
        }
        assertEquals(0, outside, "pixels outside the caption's box " + box + " are the uncaptioned snapshot's");
        assertTrue(inside > box.width() * box.height() / 2, "the box " + box + " darkens most of what it covers: " + inside);

        // The first line of text, by pixels: rows of the box with near-white text in them, from the top.
        int first = -1, last = -1;
        for (int y = box.y(); y < box.bottom(); y++) {
            boolean text = false;
            for (int x = box.x(); x < box.right() && !text; x++)
                text = Images.r(with.getRGB(x, y)) > 200 && Images.b(with.getRGB(x, y)) > 200;
            if (text && first < 0) first = y;
            if (text) last = y;
            else if (first >= 0) break;
        }
        assertTrue(first >= 0, "the caption has white text");
        int rows = last - first + 1;
        assertTrue(rows >= 0.03 * H, "the heading's letters span " + rows + " rows, at least 3% of " + H);
        // And the capitals alone (no ascenders or descenders), from the font the caption uses.
        Font font = new Font(Font.SANS_SERIF, Font.BOLD, block.fontPixels());
        double capital = font.createGlyphVector(new FontRenderContext(null, true, true), "H").getVisualBounds().getHeight();
        assertTrue(capital >= 0.03 * H, "a capital is " + capital + " px, at least 3% of " + H);
    }

    @Test
    void theCaptionSaysTheParametersTheFrameWasDrawnWith(GlThread gl) {
        ShadowMapLab lab = new ShadowMapLab();
        lab.selectMode(ShadowMapLab.Mode.NO_BIAS);
        Snapshots.renderSelectedMode(gl, lab, 64, 48, 1, TIMEOUT); // the mode's own settings take effect in a frame
        String before = String.join("\n", Caption.Facts.of(lab, false, Optional.empty()).parameters());
        assertTrue(before.contains("shadow map 1024 x 1024") && before.contains("bias 0") && before.contains("PCF off"), before);

        lab.setResolution(4096);
        lab.setBias(0.04f);
        lab.setPcf(true);
        Caption.Facts facts = Caption.Facts.of(lab, true, Optional.empty());
        String text = new TextBlock(Caption.lines(facts, null, Caption.Side.ALONE, false, Caption.Detail.BRIEF), 20, 2000, null).text();
        assertTrue(text.startsWith("shadow-map \u00b7 4/7 no-bias"), text);
        assertTrue(text.contains("shadow map 4096 x 4096 \u00b7 bias 0.04 \u00b7 PCF on (changed by keys)"), text);
        assertFalse(text.contains("shadow acne"), "the brief caption leaves the description out: " + text);
        String title = Caption.title(facts);
        assertTrue(title.contains("no-bias (4/7): shadow map 4096 x 4096, bias 0.04, PCF on (changed by keys)"), title);
    }

    @Test
    void everyLabsCaptionNamesItsModeAndHasLiveParametersWhereItHasKeys(GlThread gl) {
        for (GlLab<?> lab : Labs.all()) {
            lab.stepMode(1);
            Snapshots.renderSelectedMode(gl, lab, 64, 48, 1, TIMEOUT);
            Caption.Facts f = Caption.Facts.of(lab, false, Optional.empty());
            String text = new TextBlock(Caption.lines(f, null, Caption.Side.ALONE, false, Caption.Detail.FULL), 20, 4000, null).text();
            assertTrue(text.startsWith(lab.name() + " \u00b7 2/" + lab.modes().size() + " " + lab.modes().get(1).id()), text);
            assertTrue(text.contains(lab.modes().get(1).description()), text);
            if (!lab.keys().isEmpty()) assertFalse(f.parameters().isEmpty(), lab.name() + " has keys, so live parameters to show");
        }
    }

    @Test
    void offSaysNothingAndTheBriefCaptionKeepsWarnings() {
        Caption.Facts f = new Caption.Facts("lab", 1, 2, "one", "what one shows", List.of("k = 2"), false, Optional.of("Lab 9 step 1"));
        assertTrue(Caption.lines(f, null, Caption.Side.ALONE, false, Caption.Detail.OFF).isEmpty());
        Caption.Live slow = new Caption.Live(0.2, 4800, 100, "llvmpipe (LLVM 15.0.6, 256 bits)", true, new Caption.Size(100, 75),
                new Caption.Size(800, 600), 2500);
        String text = new TextBlock(Caption.lines(f, slow, Caption.Side.ALONE, false, Caption.Detail.BRIEF), 20, 4000, null).text();
        assertTrue(text.contains("0.2 fps \u00b7 4.8 s a frame"), text);
        assertTrue(text.contains("NOT DONE YET: Lab 9 step 1"), text);
        assertTrue(text.contains("drawing the next frame: 2.5 s so far (llvmpipe (software))"), text);
        assertTrue(text.contains("drawn at 100 x 75, not 800 x 600: llvmpipe (software) took over 100 ms a frame"), text);
    }
}
