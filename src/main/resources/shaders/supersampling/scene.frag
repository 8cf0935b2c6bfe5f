#version 330 core
// The floor is a checkerboard worked out per pixel from the world position: a signal with detail far
// finer than the pixels towards the horizon, point-sampled once per shading sample. Nothing is filtered
// here, so only more samples per pixel can help (supersampling does; MSAA, which shades once a pixel, does not).

in vec3 colour;
in vec3 worldPosition;

out vec4 fColor;

uniform bool checkerboard;

void main()
{
    if (checkerboard) {
        bool even = ((int(floor(worldPosition.x)) + int(floor(worldPosition.z))) & 1) == 0; // & 1, not % 2: negative squares too
        fColor = vec4(even ? vec3(0.95) : vec3(0.15), 1.0);
    } else {
        fColor = vec4(colour, 1.0);
    }
}
