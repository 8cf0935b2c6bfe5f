package viscomp.raytrace.render;

import java.util.List;

import viscomp.raytrace.accel.Accelerator;
import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.geometry.Hit;
import viscomp.raytrace.geometry.SurfacePoint;
import viscomp.raytrace.light.Light;
import viscomp.raytrace.light.LightSample;
import viscomp.raytrace.material.Fresnel;
import viscomp.raytrace.material.Material;
import viscomp.raytrace.material.Phong;
import viscomp.raytrace.material.Reflection;
import viscomp.raytrace.material.Refraction;
import viscomp.raytrace.math.Color;
import viscomp.raytrace.math.Ray;
import viscomp.raytrace.math.Vec3;
import viscomp.raytrace.scene.Fog;
import viscomp.raytrace.scene.RenderSettings;
import viscomp.raytrace.scene.Scene;
import viscomp.raytrace.scene.SceneAnalysis;
import viscomp.raytrace.scene.SceneObject;

/**
 * The slides' "Ray Tracing Summary": {@link #raytrace} is the function raytrace(v, d). Shared by all threads
 * (it holds only the read-only scene); each thread passes its own {@link TraceContext}.
 */
public final class RayTracer {
    private final Accelerator accelerator;
    private final SceneObject[] objects;
    private final Light[] lights;
    private final Fog fog;
    private final RenderSettings settings;
    private final SceneAnalysis analysis;
    private final WavelengthBands bands;
    private final SecondaryRays secondaryRays;

    public RayTracer(Scene scene, Accelerator accelerator) {
        this.accelerator = accelerator;
        this.objects = scene.objects().toArray(new SceneObject[0]);
        List<Light> l = scene.lights();
        this.lights = l.toArray(new Light[0]);
        this.fog = scene.fog();
        this.settings = scene.settings();
        this.analysis = SceneAnalysis.of(scene);
        this.bands = new WavelengthBands(settings.wavelengthBands());
        this.secondaryRays = SecondaryRays.of(settings);
    }

    public SceneAnalysis analysis() { return analysis; }

    /** A primary ray's colour: raytrace(v, d) at depth 0 with full weight, all wavelengths together. */
    public Color tracePrimary(Ray ray, TraceContext ctx) {
        ctx.counters.primaryRays++;
        Color c = raytrace(ray, 0, 1, -1, ctx);
        if (c.isFinite()) return c;
        ctx.counters.nonFiniteSamples++;     // never expected: every input is checked; but a pixel must never be NaN
        return Color.BLACK;
    }

    /**
     * raytrace(v, d): the colour seen along {@code ray}.
     *
     * @param depth bounces so far (0 for a primary ray)
     * @param weight the path's weight: how much this colour can still change the pixel (largest channel)
     * @param band the wavelength band this ray carries, or -1 for all wavelengths (see {@link WavelengthBands})
     */
    public Color raytrace(Ray ray, int depth, double weight, int band, TraceContext ctx) {
        RayCounters counters = ctx.counters;
        // "Initialise position t on ray l to infinity and the nearest object n to empty;
        //  for each object o: if its closest intersection p is closer than t, set t to p and n to o."
        Hit hit = ctx.hits[depth].reset(Double.POSITIVE_INFINITY);
        if (!accelerator.closestHit(ray, 0, hit, counters)) {
            // "If n is empty, return background colour."
            return fog == null ? settings.background() : fog.color();
        }
        SceneObject n = objects[hit.shape];
        Material m = n.material();
        SurfacePoint surface = ctx.surfaces[depth];
        n.shape().surface(ray, hit, surface);
        // A ray cone for texture filtering: the pixel's footprint widens with the distance travelled along the path.
        double travelled = (depth == 0 ? 0 : ctx.pathLength[depth - 1]) + hit.t;
        ctx.pathLength[depth] = travelled;
        surface.footprint = ctx.pixelSpread * travelled;
        if (m.bump() != null) {
            m.bump().apply(surface);
            counters.textureLookups += 4;          // four height samples for the central differences
        }
        Vec3 d = ray.direction();
        // Both normals are turned to face the incoming ray: surfaces are lit from whichever side they are seen.
        boolean fromOutside = d.dot(surface.normal) < 0;
        Vec3 geometricNormal = fromOutside ? surface.normal : surface.normal.negated();
        Vec3 normal = fromOutside ? surface.shadingNormal : surface.shadingNormal.negated();
        if (normal.dot(d) > 0) normal = geometricNormal;   // a bent normal facing away would light the back
        Vec3 toEye = d.negated();
        Vec3 point = surface.point;
        // How far the point may be off its surface: secondary rays start beyond that (SecondaryRays).
        double pointError = SecondaryRays.pointError(ray, hit.t, surface);
        ctx.pointError = pointError;

        Color texel = Color.WHITE;
        if (m.texture() != null) {
            texel = m.texture().colorAt(surface);
            counters.textureLookups++;
        } else if (!analysis.skipping()) {
            counters.textureLookups++;             // analysis off: an untextured material looks up a white texture
        }

        // Ambient and emitted light, then "for each light source k ... compute the amount of light c_k reaching t".
        Color c = m.emission().plus(m.ambient().times(texel).times(settings.ambientLight()));
        c = c.plus(directLight(m, m.diffuse().times(texel), point, normal, geometricNormal, toEye, ctx));

        if (depth < settings.maxDepth()) {
            c = c.plus(reflectedAndRefracted(m, d, point, pointError, normal, geometricNormal, fromOutside, depth, weight, band, ctx));
        } else if (m.isReflective() || m.isTransparent()) {
            counters.raysStoppedAtMaxDepth++;
        }
        return fog == null ? c : fog.apply(c, hit.t);
    }

    /** The sum over lights (and an area light's samples) of Phong's c_k, each only if its shadow ray is clear. */
    private Color directLight(Material m, Color kd, Vec3 point, Vec3 normal, Vec3 geometricNormal, Vec3 toEye, TraceContext ctx) {
        double r = 0, g = 0, b = 0;
        LightSample sample = ctx.lightSample;
        for (Light light : lights) {
            for (int i = 0, n = light.sampleCount(); i < n; i++) {
                light.sample(point, i, ctx.random, sample);
                Color ck = Phong.illuminate(settings.shadingModel(), normal, sample.direction, toEye, sample.color,
                        kd, m.specular(), m.shininess(), settings.specularNeedsLitSide());
                if (ck.isBlack() && analysis.skipping()) {
                    // The light is behind the surface (N.L <= 0) or the material takes no direct light: no shadow ray.
                    ctx.counters.shadowRaysSkipped++;
                    continue;
                }
                if (settings.shadows() && !isVisible(point, geometricNormal, sample, ctx)) continue;
                r += ck.r();
                g += ck.g();
                b += ck.b();
            }
        }
        return new Color(r, g, b);
    }

    /**
     * The slides' shadow test: "cast a ray from t to l_k. If this line segment intersects with any of the other
     * objects, t is in the shadow" and the light is ignored. Only occluders between the point and the light count.
     * The ray starts off the surface ({@link SecondaryRays#spawn}, with the point's error bound {@code ctx.pointError}).
     */
    boolean isVisible(Vec3 point, Vec3 geometricNormal, LightSample light, TraceContext ctx) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Ray tracer (raytrace-shadows) step 1: cast a shadow ray towards the light; is anything in between?");
        Ray shadowRay = secondaryRays.spawn(point, ctx.pointError, geometricNormal, light.direction);
        ctx.counters.shadowRays++;
        double length = secondaryRays.shadowRayLength(light.distance);
        if (analysis.skipping()) {
            return !accelerator.anyHit(shadowRay, 0, length, ctx.shadowScratch, ctx.counters);   // stops at the first occluder
        }
        return !accelerator.closestHit(shadowRay, 0, ctx.shadowScratch.reset(length), ctx.counters);
        // END SOLUTION
    }

    /**
     * "If n is reflective and we haven't reached the maximum recursion depth, compute the perfect reflection
     * vector r and call raytrace(t, r) to obtain c_r; if n is transparent ..., compute the refraction vector r'
     * and call raytrace(t, r') to obtain c_t." Returns k_r c_r + k_t c_t, or with Fresnel weighting
     * (k_r + k_t F) c_r + k_t (1 - F) c_t. Under total internal reflection all of k_t goes to reflection.
     */
    private Color reflectedAndRefracted(Material m, Vec3 d, Vec3 point, double pointError, Vec3 normal, Vec3 geometricNormal,
                                        boolean fromOutside, int depth, double weight, int band, TraceContext ctx) {
        RayCounters counters = ctx.counters;
        boolean skipping = analysis.skipping();
        boolean refracts = m.isTransparent() || !skipping;
        boolean dispersive = m.isDispersive() && band < 0 && bands.count() > 1;
        Color kr = m.reflective(), kt = m.transparent();

        // The refracted direction (and whether there is one) decides how much is reflected.
        double ior = band < 0 ? m.ior().nominal() : m.ior().at(bands.wavelength(band));
        double n1 = fromOutside ? 1 : ior, n2 = fromOutside ? ior : 1;
        Vec3 refracted = refracts ? Refraction.refract(d, normal, n1 / n2) : null;
        boolean totalInternalReflection = refracts && refracted == null;
        Color reflectWeight = kr, refractWeight = kt;
        if (m.isTransparent()) {
            if (totalInternalReflection) {
                reflectWeight = kr.plus(kt);
                refractWeight = Color.BLACK;
            } else if (m.fresnel()) {
                double f = Fresnel.schlick(n1, n2, -d.dot(normal), -refracted.dot(normal));
                reflectWeight = kr.plus(kt.times(f));
                refractWeight = kt.times(1 - f);
            }
        }

        Color c = Color.BLACK;
        if (!reflectWeight.isBlack() || !skipping) {
            double childWeight = weight * reflectWeight.max();
            if (skipping && childWeight < settings.minWeight()) {
                counters.raysSkippedBelowWeight++;
            } else {
                Ray reflectedRay = secondaryRays.spawn(point, pointError, geometricNormal, Reflection.reflect(d, normal));
                counters.reflectionRays++;
                c = c.plusWeighted(reflectWeight, raytrace(reflectedRay, depth + 1, childWeight, band, ctx));
            }
        }
        if (refracted != null && (!refractWeight.isBlack() || !skipping)) {
            double childWeight = weight * refractWeight.max();
            if (skipping && childWeight < settings.minWeight()) {
                counters.raysSkippedBelowWeight++;
            } else if (dispersive) {
                // Split white light into bands, each refracted by its own index: n(lambda) = A + B / lambda^2.
                for (int b = 0; b < bands.count(); b++) {
                    double nb = m.ior().at(bands.wavelength(b));
                    Vec3 dir = Refraction.refract(d, normal, fromOutside ? 1 / nb : nb);
                    Color bandWeight = refractWeight.times(bands.weight(b));
                    if (dir == null) {
                        // This band is totally reflected while the others pass: its share goes to reflection.
                        Ray reflectedRay = secondaryRays.spawn(point, pointError, geometricNormal, Reflection.reflect(d, normal));
                        counters.reflectionRays++;
                        c = c.plusWeighted(bandWeight, raytrace(reflectedRay, depth + 1, childWeight, b, ctx));
                        continue;
                    }
                    Ray bandRay = secondaryRays.spawn(point, pointError, geometricNormal, dir);
                    counters.refractionRays++;
                    c = c.plusWeighted(bandWeight, raytrace(bandRay, depth + 1, childWeight, b, ctx));
                }
            } else {
                Ray refractedRay = secondaryRays.spawn(point, pointError, geometricNormal, refracted);
                counters.refractionRays++;
                c = c.plusWeighted(refractWeight, raytrace(refractedRay, depth + 1, childWeight, band, ctx));
            }
        }
        return c;
    }
}
