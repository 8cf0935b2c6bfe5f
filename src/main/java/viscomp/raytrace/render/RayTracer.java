package viscomp.raytrace.render;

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
import viscomp.raytrace.material.Texture;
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
 * (it holds only the read-only scene); each thread passes its own {@link TraceContext}. What the scene analysis
 * leaves out ({@link SkipUnneeded}) is decided when the tracer is built.
 */
public final class RayTracer {
    private final Accelerator accelerator;
    private final SceneObject[] objects;
    private final Light[] lights;
    private final Fog fog;
    private final RenderSettings settings;
    private final SceneAnalysis analysis;
    private final SkipUnneeded skipping;
    private final WavelengthBands bands;
    private final SecondaryRays secondaryRays;
    private final Media media;
    /** For tests: told of every transparent surface crossed, with the indices on its two sides; null when nobody listens. */
    CrossingLog crossingLog;

    /** What a test learns of each transparent surface a ray meets ({@link Media}). */
    interface CrossingLog {
        void crossed(int depth, int object, double n1, double n2, Vec3 point, Vec3 direction);
    }

    /** Index-matched boundaries passed in a row without spending a recursion level; beyond this they are shaded. */
    static final int MAX_PASS_THROUGH = 32;

    public RayTracer(Scene scene, Accelerator accelerator) {
        this.objects = scene.objects().toArray(new SceneObject[0]);
        this.lights = scene.lights().toArray(new Light[0]);
        this.fog = scene.fog();
        this.settings = scene.settings();
        this.analysis = SceneAnalysis.of(scene);
        this.skipping = new SkipUnneeded(settings);
        this.accelerator = skipping.forShadowRays(accelerator);
        this.bands = new WavelengthBands(settings.wavelengthBands());
        this.secondaryRays = SecondaryRays.of(settings);
        this.media = new Media(objects);
    }

    public SceneAnalysis analysis() { return analysis; }

    /** A primary ray's colour: raytrace(v, d) at depth 0 with full weight, all wavelengths together. */
    public Color tracePrimary(Ray ray, TraceContext ctx) {
        ctx.counters.rays.primary++;
        ctx.mediaCount[0] = 0; // the camera is in air
        Color c = raytrace(ray, 0, 1, -1, ctx);
        if (c.isFinite()) return c;
        ctx.counters.nonFiniteSamples++; // never expected: every input is checked; but a pixel must never be NaN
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
        return raytrace(ray, depth, weight, band, 0, ctx);
    }

    private Color raytrace(Ray ray, int depth, double weight, int band, int passedThrough, TraceContext ctx) {
        // "Initialise position t on ray l to infinity and the nearest object n to empty;
        //  for each object o: if its closest intersection p is closer than t, set t to p and n to o."
        Hit hit = ctx.hits[depth].reset(Double.POSITIVE_INFINITY);
        Material medium = media.innermostMaterial(ctx.media[depth], ctx.mediaCount[depth]);
        if (!accelerator.closestHit(ray, 0, hit, ctx.counters, ctx.traversal)) {
            // "If n is empty, return background colour."
            return absorbed(medium, Double.POSITIVE_INFINITY, fog == null ? settings.background() : fog.color());
        }
        ShadingPoint t = shadingPoint(ray, hit, depth, ctx);
        Material m = t.material;
        if (m.isTransparent()) {
            cross(ray, hit, t, depth, band, ctx);
            if (t.n1 == t.n2 && m.isOnlyTransparent() && settings.refraction() && passedThrough < MAX_PASS_THROUGH) {
                // Two media of the same index meet here: no surface at all. The ray goes on, one level no deeper.
                Ray beyond = secondaryRays.spawn(t.point, t.pointError, t.geometricNormal, t.direction);
                double travelled = hit.t;
                ctx.mediaCount[depth] = Media.copy(ctx.mediaBeyond[depth], ctx.mediaBeyondCount[depth], ctx.media[depth]);
                Color kt = m.transparent();
                Color c = kt.times(raytrace(beyond, depth, weight * kt.max(), band, passedThrough + 1, ctx));
                c = absorbed(medium, travelled, c);
                return fog == null ? c : fog.apply(c, travelled);
            }
        }
        // Ambient and emitted light, then "for each light source k ... compute the amount of light c_k reaching t".
        Color c = m.emission().plus(m.ambient().times(t.texel).times(settings.ambientLight()));
        c = c.plus(directLight(t, ctx));
        // "If n is reflective (transparent) and we haven't reached the maximum recursion depth": c_r and c_t.
        if (depth < settings.maxDepth()) {
            c = c.plus(reflectedAndRefracted(t, depth, weight, band, ctx));
        } else if (m.isReflective() || m.isTransparent()) {
            ctx.counters.skipped.raysAtMaxDepth++;
        }
        // The medium the ray came through absorbs on the way (Beer-Lambert); "return combination of colours c_r, c_t and c_k."
        c = absorbed(medium, hit.t, c);
        return fog == null ? c : fog.apply(c, hit.t);
    }

    /** Beer-Lambert: {@code c} after {@code distance} through {@code medium} (null: air, nothing absorbed). */
    private static Color absorbed(Material medium, double distance, Color c) {
        if (medium == null || !medium.absorbs()) return c;
        Color sigma = medium.absorption();
        return new Color(c.r() * transmittance(sigma.r(), distance), c.g() * transmittance(sigma.g(), distance),
                c.b() * transmittance(sigma.b(), distance));
    }

    private static double transmittance(double sigma, double distance) {
        return sigma == 0 ? 1 : Math.exp(-sigma * distance); // exp(-0 * infinity) would be NaN
    }

    /**
     * The media on both sides of the transparent surface at t ({@link Media}): n1, n2 and the media beyond, including
     * the surfaces of other transparent objects that coincide with this one.
     */
    private void cross(Ray ray, Hit hit, ShadingPoint t, int depth, int band, TraceContext ctx) {
        int[] before = ctx.media[depth], beyond = ctx.mediaBeyond[depth];
        int count = Media.copy(before, ctx.mediaCount[depth], beyond);
        if (t.fromOutside) {
            t.n1 = media.innermost(before, ctx.mediaCount[depth], band, bands);
            count = Media.enter(beyond, count, hit.shape);
        } else {
            t.n1 = Media.index(t.material, band, bands);
            count = media.leave(beyond, count, hit.shape);
        }
        if (media.coincidenceCandidates() > 0) {
            double cos = Math.max(Math.abs(t.direction.dot(t.geometricNormal)), 1e-3);
            double tolerance = 2 * secondaryRays.offsetDistance(t.point, t.pointError) / cos;
            count = media.crossCoincident(ray, hit.t, tolerance, hit.shape, beyond, count, ctx);
        }
        ctx.mediaBeyondCount[depth] = count;
        t.n2 = media.innermost(beyond, count, band, bands);
        if (crossingLog != null) crossingLog.crossed(depth, hit.shape, t.n1, t.n2, t.point, t.direction);
    }

    /** The point t that {@code hit} found: n's surface there (bumped), its normals facing the ray, its error bound, its texel. */
    private ShadingPoint shadingPoint(Ray ray, Hit hit, int depth, TraceContext ctx) {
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
            ctx.counters.textureLookups += 4; // four height samples for the central differences
        }
        ShadingPoint t = ctx.points[depth];
        t.faceForward(ray.direction(), surface);
        t.material = m;
        t.point = surface.point;
        // How far the point may be off its surface: secondary rays start beyond that (SecondaryRays).
        t.pointError = SecondaryRays.pointError(ray, hit.t, surface);
        t.texel = texel(m, surface, ctx.counters);
        return t;
    }

    /** The material's texture colour at the surface (white without a texture); every lookup is counted. */
    private Color texel(Material m, SurfacePoint surface, RayCounters counters) {
        Texture texture = skipping.textureOf(m);
        if (texture == null) return Color.WHITE;
        counters.textureLookups++;
        return texture.colorAt(surface);
    }

    /** The sum over lights (and an area light's samples) of Phong's c_k, each only if its shadow ray is clear. */
    private Color directLight(ShadingPoint t, TraceContext ctx) {
        Material m = t.material;
        Color kd = m.diffuse().times(t.texel);
        Vec3 toEye = t.direction.negated();
        double r = 0, g = 0, b = 0;
        LightSample sample = ctx.lightSample;
        for (Light light : lights) {
            for (int i = 0, n = light.sampleCount(); i < n; i++) {
                light.sample(t.point, i, ctx.random, sample);
                Color ck = Phong.illuminate(settings.shading(), t.normal, sample.direction, toEye, sample.color,
                        kd, m.specular(), m.shininess(), settings.specularNeedsLitSide());
                if (!skipping.castsShadowRay(ck, ctx.counters)) continue;
                if (settings.shadows() && !isVisible(t.point, t.pointError, t.geometricNormal, sample, ctx)) continue;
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
     * The ray starts off the surface ({@link SecondaryRays#spawn}, with the point's error bound {@code pointError}).
     */
    boolean isVisible(Vec3 point, double pointError, Vec3 geometricNormal, LightSample light, TraceContext ctx) {
        // BEGIN SOLUTION
        // STUB: throw new UnsupportedOperationException("Ray tracer (raytrace-shadows) step 1: cast a shadow ray towards the light; is anything in between?");
        Ray shadowRay = secondaryRays.spawn(point, pointError, geometricNormal, light.direction);
        ctx.counters.rays.shadow++;
        double length = secondaryRays.shadowRayLength(light.distance);
        return !accelerator.anyHit(shadowRay, 0, length, ctx.shadowScratch, ctx.counters, ctx.traversal); // stops at the first occluder
        // END SOLUTION
    }

    /**
     * "If n is reflective and we haven't reached the maximum recursion depth, compute the perfect reflection
     * vector r and call raytrace(t, r) to obtain c_r; if n is transparent ..., compute the refraction vector r'
     * and call raytrace(t, r') to obtain c_t." Returns k_r c_r + k_t c_t, or with Fresnel weighting
     * (k_r + k_t F) c_r + k_t (1 - F) c_t. Under total internal reflection all of k_t goes to reflection. The settings
     * {@code reflection} and {@code refraction} switch either kind of ray off (its term is then left out).
     */
    private Color reflectedAndRefracted(ShadingPoint t, int depth, double weight, int band, TraceContext ctx) {
        Material m = t.material;
        Vec3 d = t.direction, normal = t.normal;
        // The refracted direction (and whether there is one) decides how much is reflected. n1 is the medium the ray
        // is in, n2 the one beyond the surface (Media: 1 and the material's index for one object in air).
        double n1 = t.n1, n2 = t.n2;
        boolean refracts = skipping.refracts(m);
        Vec3 refracted = refracts ? Refraction.refract(d, normal, n1 / n2) : null;
        Color kr = m.reflective(), kt = m.transparent();
        Color reflectWeight = kr, refractWeight = kt;
        if (m.isTransparent()) {
            if (refracts && refracted == null) { // total internal reflection
                reflectWeight = kr.plus(kt);
                refractWeight = Color.BLACK;
            } else if (m.fresnel() != Fresnel.Form.NONE) {
                double f = m.fresnel().reflectance(n1, n2, -d.dot(normal), -refracted.dot(normal));
                reflectWeight = kr.plus(kt.times(f));
                refractWeight = kt.times(1 - f);
            }
        }

        Color c = Color.BLACK;
        // c_r: raytrace(t, r) along the perfect reflection r of d at t.
        double reflectedPath = weight * reflectWeight.max();
        if (settings.reflection() && skipping.castsSecondaryRay(reflectWeight, reflectedPath, ctx.counters)) {
            ctx.counters.rays.reflection++;
            c = c.plusWeighted(reflectWeight, raytraceFrom(t, Reflection.reflect(d, normal), false, depth, reflectedPath, band, ctx));
        }
        // c_t: raytrace(t, r') along the refraction r' (one per wavelength band for dispersive glass).
        double refractedPath = weight * refractWeight.max();
        if (settings.refraction() && refracted != null && skipping.castsSecondaryRay(refractWeight, refractedPath, ctx.counters)) {
            if (m.isDispersive() && band < 0 && bands.count() > 1) {
                c = dispersed(c, t, refractWeight, depth, refractedPath, ctx);
            } else {
                ctx.counters.rays.refraction++;
                c = c.plusWeighted(refractWeight, raytraceFrom(t, refracted, true, depth, refractedPath, band, ctx));
            }
        }
        return c;
    }

    /**
     * Adds to {@code c} the refracted light split into bands, each refracted by its own index n(lambda) = A + B / lambda^2
     * and weighted by its share of k_t ({@code refractWeight}).
     */
    private Color dispersed(Color c, ShadingPoint t, Color refractWeight, int depth, double weight, TraceContext ctx) {
        Vec3 d = t.direction, normal = t.normal;
        for (int b = 0; b < bands.count(); b++) {
            // n1 and n2 at this band's wavelength, between the same media as the nominal pair.
            double n1 = t.fromOutside
                    ? media.innermost(ctx.media[depth], ctx.mediaCount[depth], b, bands)
                    : Media.index(t.material, b, bands);
            double n2 = media.innermost(ctx.mediaBeyond[depth], ctx.mediaBeyondCount[depth], b, bands);
            Vec3 dir = Refraction.refract(d, normal, n1 / n2);
            Color bandWeight = refractWeight.times(bands.weight(b));
            if (dir == null) {
                // This band is totally reflected while the others pass: its share goes to reflection.
                if (!settings.reflection()) continue;
                ctx.counters.rays.reflection++;
                c = c.plusWeighted(bandWeight, raytraceFrom(t, Reflection.reflect(d, normal), false, depth, weight, b, ctx));
            } else {
                ctx.counters.rays.refraction++;
                c = c.plusWeighted(bandWeight, raytraceFrom(t, dir, true, depth, weight, b, ctx));
            }
        }
        return c;
    }

    /**
     * raytrace(t, r): the colour seen from the point t along r, one bounce deeper; the ray starts off the surface, inside
     * the media beyond it ({@code crossed}: a refracted ray) or the media it arrived in (a reflected one).
     */
    private Color raytraceFrom(ShadingPoint t, Vec3 r, boolean crossed, int depth, double weight, int band, TraceContext ctx) {
        ctx.mediaCount[depth + 1] = crossed
                ? Media.copy(ctx.mediaBeyond[depth], ctx.mediaBeyondCount[depth], ctx.media[depth + 1])
                : Media.copy(ctx.media[depth], ctx.mediaCount[depth], ctx.media[depth + 1]);
        return raytrace(secondaryRays.spawn(t.point, t.pointError, t.geometricNormal, r), depth + 1, weight, band, ctx);
    }
}
