#version 330 core
// Per-pixel Phong with one of three normals: the sphere's own ("Sphere w/Texture"), one perturbed from
// the height map's partial derivatives ("Bumpy Sphere"), or one read from a normal map. Both perturbed
// normals are given in the tangent frame (T, B, N) and turned into view space by the matrix TBN.

in vec3 viewPosition;
in vec3 normal;
in vec4 tangent;
in vec2 texCoord;

out vec4 fColor;

uniform sampler2D colourMap;   // texture unit 0
uniform sampler2D heightMap;   // texture unit 1: GL_R8, .r is the height (0 = low, 1 = high)
uniform sampler2D normalMap;   // texture unit 2: OpenGL convention, +y (green) is the direction t grows

uniform int shading;           // 0 the sphere's normal, 1 the height map as grey, 2 bump mapping, 3 normal mapping
uniform float bumpScale;       // how high a white texel stands above a black one, in texel widths
uniform bool useHandedness;    // the TBN pitfall: false ignores the tangent's w (as if every texture were unmirrored)
uniform vec3 lightDirection;   // unit vector towards the light, view space
uniform bool useColourMap;     // false: baseColour instead of the colour map
uniform vec3 baseColour;
uniform bool maskOnly;         // white wherever the sphere covers the pixel: the silhouette, for tests

const vec4 PLACEHOLDER = vec4(1.0, 0.0, 1.0, 1.0); // magenta: a step below is not written yet
const float AMBIENT = 0.15;
const float DIFFUSE = 0.85;
const float SPECULAR = 0.25;
const float SHININESS = 32.0;

// Step 1: the tangent frame. Columns T (the way s grows), B (the way t grows) and N, all unit length,
// so that TBN * (x, y, z) turns a tangent-space direction into view space.
mat3 tangentFrame(vec3 n, vec4 t)
{
    // BEGIN SOLUTION
    // STUB: // Lab 7 (bump-mapping) step 1: make T perpendicular to n, B = w * cross(n, T) (w = 1 when useHandedness is false)
    // STUB: return mat3(0.0);
    // Gram-Schmidt: interpolation across a triangle tilts T slightly off the surface.
    vec3 T = normalize(t.xyz - dot(t.xyz, n) * n);
    // w = -1 where the texture is mirrored: there cross(n, T) points the way t shrinks.
    float w = useHandedness ? t.w : 1.0;
    vec3 B = w * cross(n, T);
    return mat3(T, B, n);
    // END SOLUTION
}

// Step 2: bump mapping. "Changes in texture (partial derivatives) tell how to change the height of the normals."
vec3 bumpNormal(mat3 tbn, vec2 uv)
{
    // BEGIN SOLUTION
    // STUB: // Lab 7 (bump-mapping) step 2: dh/ds and dh/dt from the height map, then tilt the normal in the tangent frame
    // STUB: return vec3(0.0);
    // Central differences one texel either side: the height change per texel along s and along t.
    vec2 texel = 1.0 / vec2(textureSize(heightMap, 0));
    float dhds = 0.5 * (texture(heightMap, uv + vec2(texel.x, 0.0)).r - texture(heightMap, uv - vec2(texel.x, 0.0)).r);
    float dhdt = 0.5 * (texture(heightMap, uv + vec2(0.0, texel.y)).r - texture(heightMap, uv - vec2(0.0, texel.y)).r);
    // A surface rising along s faces back against s: in the tangent frame its normal is (-dh/ds, -dh/dt, 1).
    vec3 perturbed = vec3(-bumpScale * dhds, -bumpScale * dhdt, 1.0);
    return normalize(tbn * perturbed);
    // END SOLUTION
}

// Step 3: normal mapping. The map stores the tangent-space normal itself, as a colour.
vec3 normalFromMap(mat3 tbn, vec2 uv)
{
    // BEGIN SOLUTION
    // STUB: // Lab 7 (bump-mapping) step 3: turn the colour back into a direction and bring it into view space
    // STUB: return vec3(0.0);
    vec3 m = texture(normalMap, uv).rgb * 2.0 - 1.0; // colours 0..1 back to directions -1..1
    return normalize(tbn * m);
    // END SOLUTION
}

vec3 phong(vec3 albedo, vec3 N, vec3 geometricN)
{
    vec3 L = lightDirection;
    vec3 V = normalize(-viewPosition);
    float diffuse = max(dot(N, L), 0.0);
    float specular = pow(max(dot(reflect(-L, N), V), 0.0), SHININESS);
    // Where the sphere itself faces away from the light no bump can catch it: no lit bumps on the night side.
    float facing = smoothstep(0.0, 0.1, dot(geometricN, L));
    return albedo * (AMBIENT + DIFFUSE * diffuse * facing) + SPECULAR * specular * facing;
}

void main()
{
    if (maskOnly) {
        fColor = vec4(1.0);
        return;
    }
    if (shading == 1) {
        fColor = vec4(texture(heightMap, texCoord).rgb, 1.0); // swizzled (r, r, r, 1): grey
        return;
    }
    vec3 n = normalize(normal);
    vec3 shadingNormal = n;
    if (shading >= 2) {
        mat3 tbn = tangentFrame(n, tangent);
        if (abs(determinant(tbn)) < 0.5) {
            fColor = PLACEHOLDER;
            return;
        }
        shadingNormal = shading == 2 ? bumpNormal(tbn, texCoord) : normalFromMap(tbn, texCoord);
        if (dot(shadingNormal, shadingNormal) < 0.25) {
            fColor = PLACEHOLDER;
            return;
        }
    }
    vec3 albedo = useColourMap ? texture(colourMap, texCoord).rgb : baseColour;
    fColor = vec4(phong(albedo, normalize(shadingNormal), n), 1.0);
}
