package viscomp.raytrace.material;

import viscomp.raytrace.math.Color;

/**
 * What the slides say each object must know: how it reflects light (Phong's model: ambient, diffuse,
 * specular, shininess), how it refracts (transparency and Snell's index), how it emits (emission), plus
 * perfect mirror reflection for the recursion. A texture modulates the ambient and diffuse colours
 * (GL_MODULATE, C = C_f C_t); a bump map bends the shading normal. Immutable; make one with {@link #builder}.
 */
public final class Material {
    private final String name;
    private final Color ambient, diffuse, specular, emission, reflective, transparent;
    private final double shininess;
    private final RefractiveIndex ior;
    private final Fresnel.Form fresnel;
    private final Color absorption;
    private final Texture texture;
    private final BumpMap bump;

    private Material(Builder b) {
        this.name = b.name;
        this.ambient = b.ambient;
        this.diffuse = b.diffuse;
        this.specular = b.specular;
        this.emission = b.emission;
        this.reflective = b.reflective;
        this.transparent = b.transparent;
        this.shininess = b.shininess;
        this.ior = b.ior;
        this.fresnel = b.fresnel;
        this.absorption = b.absorption;
        this.texture = b.texture;
        this.bump = b.bump;
    }

    public static Builder builder(String name) { return new Builder(name); }

    /** This material with its reflection and refraction weighted by {@code form} (for comparing the forms). */
    public Material withFresnel(Fresnel.Form form) {
        Builder b = builder(name).ambient(ambient).diffuse(diffuse).specular(specular).emission(emission).reflective(reflective)
                .transparent(transparent).shininess(shininess).ior(ior).fresnel(form).texture(texture).bump(bump);
        b.absorption = absorption;
        return b.build();
    }

    /** A grey diffuse material for shapes that name none. */
    public static final Material DEFAULT = builder("default").diffuse(Color.gray(0.8)).build();

    public String name() { return name; }

    /** k_a: multiplied by the scene's ambient light. */
    public Color ambient() { return ambient; }

    /** k_d. */
    public Color diffuse() { return diffuse; }

    /** k_s, the highlight's colour. */
    public Color specular() { return specular; }

    /** Light the surface gives off itself (added, not lit). */
    public Color emission() { return emission; }

    /** k_r: the weight of the perfectly reflected colour c_r. */
    public Color reflective() { return reflective; }

    /** k_t: the weight of the refracted colour c_t. */
    public Color transparent() { return transparent; }

    /** The Phong exponent n. */
    public double shininess() { return shininess; }

    public RefractiveIndex ior() { return ior; }

    /**
     * How reflection and refraction are weighted: the fixed k_r and k_t ({@link Fresnel.Form#NONE}), or by Schlick's
     * approximation or the exact Fresnel equations of the indices on the two sides.
     */
    public Fresnel.Form fresnel() {
        return fresnel;
    }

    /**
     * Beer-Lambert absorption inside the material as a medium: per channel the coefficient sigma with transmittance
     * exp(-sigma d) after a distance d travelled inside. Black (the default) absorbs nothing.
     */
    public Color absorption() { return absorption; }

    public boolean absorbs() { return !absorption.isBlack(); }

    /**
     * Nothing but a medium's boundary: transparent, with no Phong terms, mirror, emission or texture. Where such a boundary
     * separates two media of the same index it is no surface at all (the ray tracer lets the ray pass on).
     */
    public boolean isOnlyTransparent() {
        return isTransparent() && ambient.isBlack() && diffuse.isBlack() && specular.isBlack() && emission.isBlack()
                && reflective.isBlack() && texture == null && bump == null;
    }

    /** May be null: then the material does no texture lookups. */
    public Texture texture() { return texture; }

    /** May be null. */
    public BumpMap bump() { return bump; }

    /** Casts reflection rays: a mirror, or a transparent material (its Fresnel reflection, total internal reflection). */
    public boolean isReflective() {
        return !reflective.isBlack() || isTransparent();
    }

    /** Casts refraction rays. */
    public boolean isTransparent() { return !transparent.isBlack(); }

    public boolean isTextured() { return texture != null || bump != null; }

    public boolean isDispersive() { return isTransparent() && ior.isDispersive(); }

    @Override
    public String toString() { return "Material[" + name + "]"; }

    /** Every colour starts black, shininess at 1, index of refraction at 1. */
    public static final class Builder {
        private final String name;
        private Color ambient = Color.BLACK, diffuse = Color.BLACK, specular = Color.BLACK, emission = Color.BLACK,
                reflective = Color.BLACK, transparent = Color.BLACK;
        private double shininess = 1;
        private RefractiveIndex ior = RefractiveIndex.VACUUM;
        private Fresnel.Form fresnel = Fresnel.Form.NONE;
        private Color absorption = Color.BLACK;
        private Texture texture;
        private BumpMap bump;

        private Builder(String name) { this.name = name; }

        public Builder ambient(Color c) { this.ambient = check(c, "ambient"); return this; }
        public Builder diffuse(Color c) { this.diffuse = check(c, "diffuse"); return this; }
        public Builder specular(Color c) { this.specular = check(c, "specular"); return this; }
        public Builder emission(Color c) { this.emission = check(c, "emission"); return this; }
        public Builder reflective(Color c) { this.reflective = check(c, "reflective"); return this; }
        public Builder transparent(Color c) { this.transparent = check(c, "transparent"); return this; }
        public Builder ior(RefractiveIndex n) { this.ior = n; return this; }
        /** Schlick's approximation (true, as scene files have said since before the exact form) or the fixed weights. */
        public Builder fresnel(boolean on) {
            return fresnel(on ? Fresnel.Form.SCHLICK : Fresnel.Form.NONE);
        }
        public Builder fresnel(Fresnel.Form form) { this.fresnel = java.util.Objects.requireNonNull(form); return this; }

        /**
         * Beer-Lambert absorption given as what is left of white light after {@code distance} inside: {@code remaining}
         * (each channel in (0, 1]), so sigma = -ln(remaining) / distance.
         */
        public Builder absorption(Color remaining, double distance) {
            if (!(distance > 0) || !Double.isFinite(distance)) {
                throw new IllegalArgumentException("absorption distance must be a number > 0, not " + distance);
            }
            double[] c = {remaining.r(), remaining.g(), remaining.b()};
            for (double x : c) {
                if (!(x > 0 && x <= 1)) {
                    throw new IllegalArgumentException(
                            "absorption color: each channel is the share left after the distance, in (0, 1], not " + remaining);
                }
            }
            this.absorption = new Color(-Math.log(c[0]) / distance, -Math.log(c[1]) / distance, -Math.log(c[2]) / distance);
            return this;
        }
        public Builder texture(Texture t) { this.texture = t; return this; }
        public Builder bump(BumpMap b) { this.bump = b; return this; }

        public Builder shininess(double s) {
            if (!(s >= 0) || !Double.isFinite(s)) throw new IllegalArgumentException("shininess must be a number >= 0, not " + s);
            this.shininess = s;
            return this;
        }

        public Material build() { return new Material(this); }

        private static Color check(Color c, String what) {
            if (!c.isFinite() || c.r() < 0 || c.g() < 0 || c.b() < 0) {
                throw new IllegalArgumentException(what + " must be finite and not negative, not " + c);
            }
            return c;
        }
    }
}
