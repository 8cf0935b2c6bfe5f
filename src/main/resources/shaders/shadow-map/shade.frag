#version 330 core
// The slide's shadow buffer test, per pixel: "compute vector L from visible point to light source,
// compute the length of L, compare this length with the corresponding value in the shadow buffer: if the
// shadow buffer value is less, then the point is in the shadow and we can ignore the light source".

in vec3 worldPosition;
in vec3 worldNormal;

out vec4 fColor;

uniform sampler2D shadowMap;     // texture unit 0: per texel the length of L to the nearest surface / farPlane
uniform mat4 lightSpaceMatrix;   // world -> the light's clip space, as in the shadow pass
uniform vec3 lightPosition;
uniform float farPlane;
uniform float bias;              // world units: how much farther than the shadow buffer a point must be to be in shadow
uniform bool pcf;                // percentage-closer filtering: average the test over 3 x 3 texels
uniform bool maskOnly;           // the shadow test alone: white lit, black in shadow
uniform vec3 albedo;
uniform vec3 eyePosition;

const vec4 PLACEHOLDER = vec4(1.0, 0.0, 1.0, 1.0); // magenta: a step below is not written yet
const float AMBIENT = 0.25;
const float SPECULAR = 0.2;
const float SHININESS = 24.0;

// Step 2: the shadow buffer test at one texel. Returns 1.0 if the light reaches the point, 0.0 if the
// shadow buffer holds a nearer surface. lengthOfL is the distance from the point to the light.
// Without a bias the surface that wrote the texel shadows itself (shadow acne); too large a bias and
// shadows come loose from their casters (peter panning).
float shadowBufferTest(vec2 uv, float lengthOfL)
{
    // BEGIN SOLUTION
    // STUB: // Lab 10 (shadow-map) step 2: read the shadow buffer at uv (back to world units) and compare with lengthOfL, using bias
    // STUB: return -1.0;
    float nearest = texture(shadowMap, uv).r * farPlane;
    return lengthOfL - bias > nearest ? 0.0 : 1.0;
    // END SOLUTION
}

// Step 3: percentage-closer filtering. Not the depths are averaged (that would mean nothing) but the
// results of the test at the 3 x 3 texels around uv: 0, 1/9, ..., 1 at a shadow's edge.
float filteredShadowBufferTest(vec2 uv, float lengthOfL)
{
    // BEGIN SOLUTION
    // STUB: // Lab 10 (shadow-map) step 3: average shadowBufferTest over the 3 x 3 texels around uv
    // STUB: return -1.0;
    vec2 texel = 1.0 / vec2(textureSize(shadowMap, 0));
    float lit = 0.0;
    for (int dy = -1; dy <= 1; dy++) {
        for (int dx = -1; dx <= 1; dx++) {
            lit += shadowBufferTest(uv + vec2(dx, dy) * texel, lengthOfL);
        }
    }
    return lit / 9.0;
    // END SOLUTION
}

void main()
{
    // Step 1: where the point falls in the shadow buffer: the light's clip space, the perspective divide,
    // then from -1..1 to texture coordinates 0..1.
    vec4 lightClip = lightSpaceMatrix * vec4(worldPosition, 1.0);
    vec2 uv = lightClip.xy / lightClip.w * 0.5 + 0.5;
    vec3 L = lightPosition - worldPosition;
    float lengthOfL = length(L);
    bool insideFrustum = lightClip.w > 0.0 && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)));
    float lit = 1.0; // outside the light's frustum nothing is in its shadow buffer
    if (insideFrustum) lit = pcf ? filteredShadowBufferTest(uv, lengthOfL) : shadowBufferTest(uv, lengthOfL);
    if (lit < 0.0) {
        fColor = PLACEHOLDER;
        return;
    }
    if (maskOnly) {
        fColor = vec4(vec3(lit), 1.0);
        return;
    }
    // Phong with one point light; the shadow test decides whether the light's terms count.
    vec3 N = normalize(worldNormal);
    vec3 l = L / lengthOfL;
    vec3 V = normalize(eyePosition - worldPosition);
    float diffuse = max(dot(N, l), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(reflect(-l, N), V), 0.0), SHININESS) : 0.0;
    fColor = vec4(albedo * AMBIENT + lit * (albedo * (1.0 - AMBIENT) * diffuse + SPECULAR * specular), 1.0);
}
