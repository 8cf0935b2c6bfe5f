package viscomp.versus;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.time.Duration;
import java.util.List;
import java.util.Locale;

import viscomp.gl.GlThread;
import viscomp.gl.Snapshots;
import viscomp.raytrace.math.Vec3;
import viscomp.texture.ShadowMapLab;
import viscomp.texture.ShadowMapScene;
import viscomp.versus.ExactShadowRays.Truth;
import viscomp.view.ViewPainter;

/**
 * Rasterised against ray traced: the shadow-map lab's picture (its shadow buffer test, at the lab's resolution, bias
 * and filtering) beside the same scene with the ray tracer's exact shadow (one shadow ray a pixel,
 * {@link ExactShadowRays}), shaded alike, so that the two halves differ only where the shadow tests do. On the left
 * half those pixels are marked: {@link #FALSE_SHADOW} where the map shadows a point the light reaches (acne, the steps
 * of a coarse map), {@link #MISSED_SHADOW} where it lights a point in shadow (peter panning, a leak at a caster's foot).
 *
 * <p>Compared are the pixels where both see a surface that faces the light and that the light's frustum contains (outside
 * it the lab shadows nothing by design; a surface turned away is dark in both halves whatever the test says, so a wrong
 * test there changes no pixel, though {@code bench shadow-maps} counts it). With PCF a pixel counts as wrong when the map's share of lit tests is more than 1/2 from the
 * exact 0 or 1, as in {@code bench shadow-maps}.
 */
public final class ShadowMapVersusRayTraced {
    private ShadowMapVersusRayTraced() {}

    /** Red: the shadow map shadows a point that the ray tracer's shadow ray finds lit. */
    public static final int FALSE_SHADOW = 0xff2020;
    /** Yellow: the shadow map lights a point that the ray tracer's shadow ray finds in shadow. */
    public static final int MISSED_SHADOW = 0xffe000;

    // shade.frag's Phong terms, so that the ray-traced half is shaded as the lab shades.
    private static final double AMBIENT = 0.25, SPECULAR = 0.2, SHININESS = 24;

    /**
     * The two halves and what was found: {@code shadowMap} is the lab's shaded picture with the disagreeing pixels marked,
     * {@code rayTraced} the exact one, {@code image} both side by side under their labels; {@code marks[y * width + x]} is
     * 0, {@link #FALSE_SHADOW} or {@link #MISSED_SHADOW}.
     */
    public record Result(BufferedImage image, BufferedImage shadowMap, BufferedImage rayTraced, int[] marks, int compared, int falseShadows,
            int missedShadows, ShadowMapLab.Settings settings, ExactShadowRays.Picture exact) {
        public int width() {
            return shadowMap.getWidth();
        }

        public int height() {
            return shadowMap.getHeight();
        }

        public int mark(int x, int y) {
            return marks[y * width() + x];
        }
    }

    /** The comparison for the lab's scene and settings (the mode's, with what keys or code changed) at width x height a half. */
    public static Result render(GlThread gl, ShadowMapLab lab, int width, int height, Duration timeout) {
        return render(gl, lab.scene(), lab.settings(), width, height, timeout);
    }

    /** The comparison for a scene and shadow-map settings. */
    public static Result render(GlThread gl, ShadowMapScene scene, ShadowMapLab.Settings settings, int width, int height,
            Duration timeout) {
        BufferedImage shaded = Snapshots.render(gl, configured(scene, settings), ShadowMapLab.Mode.SHADOWED, width, height, 1, timeout);
        BufferedImage mask = Snapshots.render(gl, configured(scene, settings), ShadowMapLab.Mode.SHADOW_MASK, width, height, 1, timeout);
        ExactShadowRays.Picture exact = ExactShadowRays.trace(scene, width, height);

        BufferedImage rayTraced = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        BufferedImage marked = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        int[] marks = new int[width * height];
        int compared = 0, falseShadows = 0, missedShadows = 0;
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                int i = y * width + x;
                Truth truth = exact.truth()[i];
                // Where the ray tracer sees no surface it shows what the lab shows there: the sky.
                rayTraced.setRGB(x, y, truth == Truth.NO_SURFACE ? shaded.getRGB(x, y) : shade(scene, exact, i, truth != Truth.SHADOWED));
                boolean glSurface = (mask.getRGB(x, y) & 0xffffff) != ShadowMapLab.MASK_BACKGROUND;
                if (glSurface && (truth == Truth.LIT || truth == Truth.SHADOWED) && facesTheLight(scene, exact, i)) {
                    compared++;
                    double lit = (mask.getRGB(x, y) & 0xff) / 255.0;
                    if (truth == Truth.LIT && lit < 0.5) {
                        marks[i] = FALSE_SHADOW;
                        falseShadows++;
                    } else if (truth == Truth.SHADOWED && lit > 0.5) {
                        marks[i] = MISSED_SHADOW;
                        missedShadows++;
                    }
                }
                marked.setRGB(x, y, marks[i] != 0 ? marks[i] : shaded.getRGB(x, y));
            }
        }
        BufferedImage image = sideBySide(marked, rayTraced, settings, compared, falseShadows, missedShadows);
        return new Result(image, marked, rayTraced, marks, compared, falseShadows, missedShadows, settings, exact);
    }

    /** Whether the surface at pixel i faces the light: else both halves show its ambient term, whatever the shadow test says. */
    private static boolean facesTheLight(ShadowMapScene scene, ExactShadowRays.Picture exact, int i) {
        return exact.normal()[i].dot(scene.light().position().minus(exact.point()[i])) > 0;
    }

    private static ShadowMapLab configured(ShadowMapScene scene, ShadowMapLab.Settings settings) {
        ShadowMapLab lab = new ShadowMapLab();
        lab.setScene(scene);
        lab.setResolution(settings.resolution());
        lab.setBias(settings.bias());
        lab.setPcf(settings.pcf());
        return lab;
    }

    /** shade.frag's colour at pixel i, lit or not: albedo x ambient, plus the diffuse and specular terms when the light reaches it. */
    private static int shade(ShadowMapScene scene, ExactShadowRays.Picture exact, int i, boolean lit) {
        float[] albedo = ShadowMapLab.albedo(exact.kind()[i]);
        Vec3 p = exact.point()[i], n = exact.normal()[i];
        Vec3 toLight = scene.light().position().minus(p);
        Vec3 l = toLight.times(1 / toLight.length());
        Vec3 v = scene.camera().eye().minus(p).normalized();
        double diffuse = Math.max(n.dot(l), 0);
        Vec3 reflected = n.times(2 * n.dot(l)).minus(l); // GLSL's reflect(-l, N)
        double specular = diffuse > 0 ? Math.pow(Math.max(reflected.dot(v), 0), SHININESS) : 0;
        int rgb = 0;
        for (int c = 0; c < 3; c++) {
            double value = albedo[c] * AMBIENT + (lit ? albedo[c] * (1 - AMBIENT) * diffuse + SPECULAR * specular : 0);
            rgb = rgb << 8 | (int) Math.round(255 * Math.min(1, Math.max(0, value)));
        }
        return rgb;
    }

    /** The two halves side by side, each under its label, and what the marks mean across the bottom. */
    private static BufferedImage sideBySide(BufferedImage marked, BufferedImage rayTraced, ShadowMapLab.Settings s, int compared,
            int falseShadows, int missedShadows) {
        int w = marked.getWidth(), h = marked.getHeight();
        String map = String.format(Locale.ROOT, "shadow map %d x %d, bias %s%s", s.resolution(), s.resolution(), trim(s.bias()),
                s.pcf() ? ", PCF" : "");
        String wrong = String.format(Locale.ROOT, "red: shadowed, the light reaches it: %,d px" + ViewPainter.SEPARATOR
                + "yellow: lit, in shadow: %,d px", falseShadows, missedShadows);
        BufferedImage left = ViewPainter.compose(marked, List.of(map, wrong), List.of());
        BufferedImage right = ViewPainter.compose(rayTraced, List.of("ray traced: a shadow ray a pixel",
                String.format(Locale.ROOT, "%,d pixels compared, %.2f%% disagree", compared,
                        100.0 * (falseShadows + missedShadows) / Math.max(1, compared))),
                List.of());
        BufferedImage out = new BufferedImage(2 * w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = out.createGraphics();
        g.drawImage(left, 0, 0, null);
        g.drawImage(right, w, 0, null);
        g.setColor(java.awt.Color.WHITE);
        g.fillRect(w - 1, 0, 2, h); // the seam between the halves
        g.dispose();
        return out;
    }

    private static String trim(float bias) {
        return String.format(Locale.ROOT, "%.3f", bias).replaceFirst("0+$", "").replaceFirst("\\.$", "");
    }
}
