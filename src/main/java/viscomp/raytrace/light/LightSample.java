package viscomp.raytrace.light;

import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Vec3;

/** One direction towards a light from a surface point: L, how far the light is, and the colour arriving. Reused. */
public final class LightSample {
    /** Unit vector from the surface point towards the light. */
    public Vec3 direction = Vec3.Z;
    /** Distance to the light; infinity for a directional light. A shadow ray looks for occluders closer than this. */
    public double distance;
    /** The light's colour as it arrives, after attenuation (and divided among an area light's samples). */
    public Color color = Color.BLACK;
}
