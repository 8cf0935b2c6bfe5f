package viscomp.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

import viscomp.gl.Counters;
import viscomp.gl.GlExtension;
import viscomp.gl.GlThread;
import viscomp.gl.Snapshots;
import viscomp.grading.junit.Graded;
import viscomp.testing.Images;
import viscomp.texture.MipmapFiltersLab.Mode;

/**
 * The filters on a texture whose every texel differs from its neighbours: a 256 x 256 checkerboard of
 * single black and white texels. Its level 0 is all black and white, every level above it is a flat
 * grey (each texel of level 1 averages two black and two white), so what a filter reads is plain to see.
 *
 * <p>The view is 256 x 256; the horizon lies at row 80 (10 degrees above the centre of a 50-degree view).
 */
@ExtendWith(GlExtension.class)
@Tag("mipmap-filters")
class MipmapFiltersLabTest {
    static final int SIZE = 256;
    static final int TEXELS = 256;
    /** Rows just below the horizon, where a pixel covers tens of texels. */
    static final int FAR_FIRST = 84, FAR_LAST = 110;

    @TempDir
    Path dir;
    File checker;

    @BeforeEach
    void writeChecker() {
        checker = Images.write(TextureGenerator.checkerboard(TEXELS, TEXELS, TEXELS, 0xffffff, 0x000000), dir.resolve("checker.png"),
                "png");
    }

    private MipmapFiltersLab lab() {
        MipmapFiltersLab lab = new MipmapFiltersLab();
        lab.setTextureFile(checker);
        return lab;
    }

    private BufferedImage snapshot(GlThread gl, Mode mode) {
        return Snapshots.render(gl, lab(), mode, SIZE, SIZE);
    }

    /** Standard deviation of the grey values in rows first..last: 0 for a flat grey, about 127 for point samples of the checkerboard. */
    private static double deviation(BufferedImage image, int first, int last) {
        double sum = 0, squares = 0;
        int n = 0;
        for (int y = first; y <= last; y++) {
            for (int x = 0; x < SIZE; x++) {
                int v = Images.g(image.getRGB(x, y));
                sum += v;
                squares += (double) v * v;
                n++;
            }
        }
        double mean = sum / n;
        return Math.sqrt(Math.max(0, squares / n - mean * mean));
    }

    /** Largest distance of a far-band pixel from the checkerboard's mean grey, 127.5. */
    private static double worstDistanceFromGrey(BufferedImage image) {
        double worst = 0;
        for (int y = FAR_FIRST; y <= FAR_LAST; y++) {
            for (int x = 0; x < SIZE; x++) worst = Math.max(worst, Math.abs(Images.g(image.getRGB(x, y)) - 127.5));
        }
        return worst;
    }

    @Test
    @Graded(lab = "mipmap-filters", points = 2, hint = "Steps 2 and 3: the min filter, and the MIP levels it reads")
    void trilinearFilteringTurnsTheFarCheckerboardGreyWhereNearestAliases(GlThread gl) {
        double nearest = deviation(snapshot(gl, Mode.NEAREST), FAR_FIRST, FAR_LAST);
        BufferedImage trilinear = snapshot(gl, Mode.LINEAR_MIPMAP_LINEAR);
        assertTrue(nearest > 100, "GL_NEAREST near the horizon should point-sample black and white texels (aliasing): "
                + "expected a standard deviation over 100/255 in rows " + FAR_FIRST + "-" + FAR_LAST + ", saw " + round(nearest));
        double worst = worstDistanceFromGrey(trilinear);
        assertTrue(worst <= 6, "GL_LINEAR_MIPMAP_LINEAR near the horizon should read the grey upper MIP levels: "
                + "expected every pixel of rows " + FAR_FIRST + "-" + FAR_LAST + " within 6/255 of 127.5, worst was " + worst + " away");
    }

    @Test
    void linearWithoutMipLevelsStillAliasesFarAway(GlThread gl) {
        // GL_LINEAR blends four neighbouring texels of level 0: not enough when a pixel covers a hundred.
        double linear = deviation(snapshot(gl, Mode.LINEAR), FAR_FIRST, FAR_LAST);
        double nearestMipmapNearest = deviation(snapshot(gl, Mode.NEAREST_MIPMAP_NEAREST), FAR_FIRST, FAR_LAST);
        assertTrue(linear > 30, "GL_LINEAR far away: expected a standard deviation over 30/255 (aliasing), saw " + round(linear));
        assertTrue(nearestMipmapNearest < 2, "GL_NEAREST_MIPMAP_NEAREST far away reads only the flat grey levels: standard deviation "
                + round(nearestMipmapNearest));
    }

    @Test
    @Graded(lab = "mipmap-filters", points = 1, hint = "Step 2: GL_TEXTURE_MAG_FILTER")
    void magNearestShowsWholeTexelsWhereMagLinearBlendsThem(GlThread gl) {
        // The close-up spans about 32 texels: each texel is about 8 x 8 pixels.
        BufferedImage nearest = snapshot(gl, Mode.MAG_NEAREST);
        BufferedImage linear = snapshot(gl, Mode.MAG_LINEAR);
        int nearestGrey = 0, linearGrey = 0;
        for (int y = 0; y < SIZE; y += 3) {
            for (int x = 0; x < SIZE; x += 3) {
                int a = Images.g(nearest.getRGB(x, y)), b = Images.g(linear.getRGB(x, y));
                if (a > 8 && a < 247) nearestGrey++;
                if (b > 8 && b < 247) linearGrey++;
            }
        }
        int samples = (SIZE / 3 + 1) * (SIZE / 3 + 1);
        assertEquals(0, nearestGrey, "GL_NEAREST magnified: every pixel a whole black or white texel; grey pixels seen");
        assertTrue(linearGrey > samples / 2, "GL_LINEAR magnified: expected most pixels blended between texels (grey), saw "
                + linearGrey + " of " + samples);
    }

    @Test
    @Graded(lab = "mipmap-filters", points = 1, hint = "Step 3: glGenerateMipmap, once, when a filter needs the levels")
    void mipLevelsAreGeneratedOnceAndOnlyWhenTheMinFilterReadsThem(GlThread gl) {
        MipmapFiltersLab lab = lab();
        try (var run = OffscreenLab.open(gl, lab, Mode.NEAREST, 64, 64)) {
            run.draw(3);
            run.selectMode(Mode.LINEAR);
            run.draw(3);
            assertEquals(0, lab.counters().get(Counters.MIP_GENERATIONS), "MIP generations with GL_NEAREST and GL_LINEAR");
            assertEquals(0, levelWidth(run, lab, 1), "width of MIP level 1 before a MIP filter was used (0 = no level)");

            run.selectMode(Mode.LINEAR_MIPMAP_LINEAR);
            run.draw(3);
            assertEquals(1, lab.counters().get(Counters.MIP_GENERATIONS), "MIP generations after the first MIP filter");
            assertEquals(TEXELS / 2, levelWidth(run, lab, 1), "width of MIP level 1 after glGenerateMipmap");

            for (Mode mode : Mode.values()) {
                run.selectMode(mode);
                run.draw(2);
            }
            assertEquals(1, lab.counters().get(Counters.MIP_GENERATIONS), "MIP generations after every mode was shown");
            assertEquals(2, lab.counters().get(Counters.TEXTURE_UPLOADS), "uploads: the image once, the false-colour pyramid once");
        }
    }

    private static int levelWidth(OffscreenLab<?> run, MipmapFiltersLab lab, int level) {
        return run.call(g -> {
            int[] width = new int[1];
            g.glBindTexture(GL.GL_TEXTURE_2D, lab.texture());
            g.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, level, GL3.GL_TEXTURE_WIDTH, width, 0);
            return width[0];
        });
    }

    /** The MIP level whose false colour the pixel shows, or -1 for a pixel that is none of them (the sky). */
    private static int level(BufferedImage image, int x, int y) {
        int rgb = image.getRGB(x, y) & 0xffffff;
        for (int i = 0; i < MipmapFiltersLab.LEVEL_COLOURS.length; i++) {
            if (Images.channelDistance(rgb, MipmapFiltersLab.LEVEL_COLOURS[i]) <= 2) return i;
        }
        return -1;
    }

    @Test
    void falseColourShowsFinerLevelsNearTheViewerAndCoarserTowardsTheHorizon(GlThread gl) {
        BufferedImage image = snapshot(gl, Mode.MIP_LEVELS);
        int previous = Integer.MAX_VALUE;
        for (int y = SIZE - 1; y >= FAR_FIRST; y--) {
            int level = level(image, SIZE / 2, y);
            assertTrue(level >= 0, "row " + y + " of the centre column should show a level's false colour, saw "
                    + Images.hex(image.getRGB(SIZE / 2, y)));
            assertTrue(previous == Integer.MAX_VALUE || level >= previous,
                    "going up the centre column the level never gets finer: row " + y + " shows level " + level
                            + " above level " + previous);
            previous = level;
        }
        assertTrue(level(image, SIZE / 2, SIZE - 1) <= 1, "the bottom row is close: level 0 or 1, saw " + level(image, SIZE / 2, SIZE - 1));
        assertTrue(level(image, SIZE / 2, FAR_FIRST) >= 5,
                "next to the horizon: level 5 or coarser, saw " + level(image, SIZE / 2, FAR_FIRST));
    }

    @Test
    void anisotropicFilteringReadsFinerLevelsAtGrazingAnglesWhereTheDriverHasIt(GlThread gl) {
        MipmapFiltersLab probe = lab();
        float max;
        try (var run = OffscreenLab.open(gl, probe, Mode.NEAREST, 16, 16)) {
            max = probe.maxAnisotropy();
        }
        BufferedImage isotropic = snapshot(gl, Mode.MIP_LEVELS);
        BufferedImage anisotropic = snapshot(gl, Mode.MIP_LEVELS_ANISOTROPIC_16X);
        int row = 150, x = SIZE / 2;
        if (max <= 1) {
            // Without GL_EXT_texture_filter_anisotropic the anisotropic modes fall back to isotropic filtering.
            Images.assertSimilar(isotropic, anisotropic, 0, 0, "mipmap-filters-no-anisotropy");
            return;
        }
        assertTrue(level(anisotropic, x, row) < level(isotropic, x, row), "at row " + row + " the 16x anisotropic filter (driver maximum "
                + max + ") should read a finer level than the isotropic one: saw level " + level(anisotropic, x, row)
                + " against " + level(isotropic, x, row));
        // On the image: stripes two texels wide that run along the view. Levels 2 and up of such stripes are
        // flat grey. Where 16x reads level 0 and the isotropic filter level 3 or coarser, 16x keeps the stripes
        // (the pixel's footprint is long along them, narrow across) and trilinear shows the flat grey.
        int sharp = -1;
        for (int y = SIZE - 1; y > FAR_FIRST && sharp < 0; y--) {
            if (level(anisotropic, x, y) == 0 && level(isotropic, x, y) >= 3) sharp = y;
        }
        assertTrue(sharp > 0, "a row of the centre column where 16x reads level 0 and the isotropic filter level 3 or coarser");
        BufferedImage stripes = new BufferedImage(TEXELS, TEXELS, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < TEXELS; y++) for (int i = 0; i < TEXELS; i++) stripes.setRGB(i, y, (i & 2) == 0 ? 0xffffff : 0);
        File striped = Images.write(stripes, dir.resolve("stripes.png"), "png");
        MipmapFiltersLab a = new MipmapFiltersLab(), b = new MipmapFiltersLab();
        a.setTextureFile(striped);
        b.setTextureFile(striped);
        double trilinear = deviation(Snapshots.render(gl, a, Mode.LINEAR_MIPMAP_LINEAR, SIZE, SIZE), sharp - 1, sharp);
        double sixteen = deviation(Snapshots.render(gl, b, Mode.ANISOTROPIC_16X, SIZE, SIZE), sharp - 1, sharp);
        assertTrue(trilinear < 3 && sixteen > 40, "rows " + (sharp - 1) + "-" + sharp + ": expected trilinear flat (deviation < 3) and 16x "
                + "anisotropic with contrast (> 40), saw " + round(trilinear) + " and " + round(sixteen));
    }

    private static String round(double v) {
        return String.format("%.1f", v);
    }
}
