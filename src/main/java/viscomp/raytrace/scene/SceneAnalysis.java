package viscomp.raytrace.scene;

import viscomp.raytrace.material.Material;

/**
 * "Skip what a scene does not need", decided once before rendering: with no reflective material no reflection
 * ray is ever cast, with no transparent one no refraction ray, with no light no shadow ray, with no texture
 * no lookup. With {@code skipUnneeded} off every ray is cast (and multiplied by zero where it contributes
 * nothing), which must give the same image: the tests compare the two.
 */
public record SceneAnalysis(boolean skipping, boolean anyReflective, boolean anyTransparent, boolean anyDispersive,
                            boolean anyLights, boolean anyTextured) {
    public static SceneAnalysis of(Scene scene) {
        boolean reflective = false, transparent = false, dispersive = false, textured = false;
        for (SceneObject o : scene.objects()) {
            Material m = o.material();
            reflective |= m.isReflective();
            transparent |= m.isTransparent();
            dispersive |= m.isDispersive();
            textured |= m.isTextured();
        }
        return new SceneAnalysis(scene.settings().skipUnneeded(), reflective, transparent, dispersive, !scene.lights().isEmpty(), textured);
    }

    /** Reflection rays at all (per material, {@link Material#isReflective} decides further). */
    public boolean castsReflectionRays() { return !skipping || anyReflective; }

    public boolean castsRefractionRays() { return !skipping || anyTransparent; }

    public boolean castsShadowRays() { return anyLights; }
}
