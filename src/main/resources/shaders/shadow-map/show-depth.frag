#version 330 core
// The shadow buffer as the light sees it: near surfaces bright, far ones dark.

in vec2 uv;
out vec4 fColor;

uniform sampler2D shadowMap;   // per texel the length of L / farPlane
uniform float farPlane;
uniform float nearest;         // the lengths shown from white (nearest) ...
uniform float farthest;        // ... to black (farthest)

void main()
{
    float lengthOfL = texture(shadowMap, uv).r * farPlane;
    fColor = vec4(vec3(clamp((farthest - lengthOfL) / (farthest - nearest), 0.0, 1.0)), 1.0);
}
