package viscomp.raytrace.light;

import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.RandomStream;
import viscomp.raytrace.math.Vec3;

/** A light at a point l_k, fading with distance by its attenuation. */
public record PointLight(Vec3 position, Color color, Attenuation attenuation) implements Light {
    public PointLight {
        if (!position.isFinite()) throw new IllegalArgumentException("a point light's position must be finite, not " + position);
        if (!color.isFinite()) throw new IllegalArgumentException("a light's colour must be finite, not " + color);
    }

    @Override
    public void sample(Vec3 point, int index, RandomStream random, LightSample out) {
        Vec3 toLight = position.minus(point);
        double d = toLight.length();
        out.distance = d;
        out.direction = d > 0 ? toLight.times(1 / d) : Vec3.Z;
        out.color = color.times(attenuation.factor(d));
    }
}
