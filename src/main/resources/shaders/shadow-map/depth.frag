#version 330 core
// The shadow buffer keeps, per texel, the length of L (from the light to the nearest surface) divided
// by farPlane, so the shading pass can compare lengths as the slide does. Along one ray from the light
// this length grows with the perspective depth, so the depth test still keeps the nearest surface.

in vec3 worldPosition;

uniform vec3 lightPosition;
uniform float farPlane;

void main()
{
    gl_FragDepth = length(worldPosition - lightPosition) / farPlane;
}
