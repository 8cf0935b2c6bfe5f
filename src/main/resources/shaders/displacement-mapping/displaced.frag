#version 330 core
// Per-pixel Phong on the displaced surface. Its normal is the moved surface's own: the cross product of
// how the view-space position changes from pixel to pixel in x and in y (one flat normal per triangle,
// and the triangles are small). Lighting constants as in bump-mapping/sphere.frag, so the two compare.

in vec3 viewPosition;
in float placeholder;

out vec4 fColor;

uniform vec3 lightDirection;   // unit vector towards the light, view space
uniform vec3 baseColour;
uniform bool maskOnly;         // white wherever the surface covers the pixel: the silhouette, for tests
uniform bool lines;            // drawing the triangles' edges in lineColour (the wireframe overlay)
uniform vec3 lineColour;

const vec4 PLACEHOLDER = vec4(1.0, 0.0, 1.0, 1.0); // magenta: step 1 of the vertex shader is not written yet
const float AMBIENT = 0.15;
const float DIFFUSE = 0.85;
const float SPECULAR = 0.25;
const float SHININESS = 32.0;

void main()
{
    if (maskOnly) {
        fColor = vec4(1.0);
        return;
    }
    if (placeholder > 0.5) {
        fColor = PLACEHOLDER;
        return;
    }
    if (lines) {
        fColor = vec4(lineColour, 1.0);
        return;
    }
    vec3 N = normalize(cross(dFdx(viewPosition), dFdy(viewPosition)));
    vec3 L = lightDirection;
    vec3 V = normalize(-viewPosition);
    float diffuse = max(dot(N, L), 0.0);
    float specular = pow(max(dot(reflect(-L, N), V), 0.0), SHININESS);
    fColor = vec4(baseColour * (AMBIENT + DIFFUSE * diffuse) + SPECULAR * specular * step(0.0, dot(N, L)), 1.0);
}
