package viscomp.raytrace.render;

import java.awt.image.BufferedImage;

import viscomp.raytrace.scene.RenderSettings;

/** The rendered film, its bytes as the scene asks for them, and the statistics. */
public record RenderResult(Film film, RenderSettings settings, RenderStats stats) {
    public BufferedImage image() { return film.toImage(settings.encoding(), settings.quantization()); }
}
