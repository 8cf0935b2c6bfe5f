package viscomp.raytrace.material;

import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.math.Color;
import viscomp.sampling.Sampler;

/**
 * An image texture read through {@code viscomp.sampling}: the same wrap modes, filters and MIP pyramid as
 * the GL labs, t = 0 at the image's bottom row. The level of detail comes from the pixel's footprint on the
 * surface ({@link SurfacePoint#footprint}, a ray cone's width): one pixel step covers about
 * footprint / |dP/ds| in s and footprint / |dP/dt| in t, which {@link Sampler#sampleGrad} turns into
 * lambda as GL does. (Isotropic: the stretch of a footprint seen at a grazing angle is not modelled.)
 */
public final class ImageTexture implements Texture {
    private final Sampler sampler;
    private final String source;

    public ImageTexture(Sampler sampler, String source) {
        this.sampler = sampler;
        this.source = source;
    }

    public Sampler sampler() { return sampler; }

    @Override
    public Color colorAt(SurfacePoint surface) {
        float[] rgba = new float[4];
        double ds = 0, dt = 0;
        if (surface.footprint > 0) {
            double lu = surface.dpdu.length(), lv = surface.dpdv.length();
            ds = lu > 0 ? surface.footprint / lu : 0;
            dt = lv > 0 ? surface.footprint / lv : 0;
        }
        sampler.sampleGrad(surface.u, surface.v, ds, 0, 0, dt, rgba);
        return new Color(rgba[0], rgba[1], rgba[2]);
    }

    @Override
    public String toString() { return "ImageTexture[" + source + ", " + sampler + "]"; }
}
