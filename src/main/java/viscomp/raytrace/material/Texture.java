package viscomp.raytrace.material;

import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.math.Color;

/** A colour that varies over a surface, looked up by the hit's texture coordinates (s, t). */
public interface Texture {
    Color colorAt(SurfacePoint surface);
}
