#version 330 core
// The sampler applies the wrap mode set with glTexParameteri; the shader only looks the texel up.
// With showUnitSquare the lines s = 0, s = 1, t = 0 and t = 1 are drawn, so [0, 1] x [0, 1] is visible.

in  vec2 texCoord;

out vec4 fColor;

uniform sampler2D tex;
uniform bool showUnitSquare;

void main()
{
    fColor = texture( tex, texCoord );

    if (showUnitSquare) {
        // Distance in pixels to the nearest of s = 0, s = 1 (and likewise t), from the screen-space derivative.
        vec2 toEdge = min(abs(texCoord), abs(texCoord - 1.0)) / fwidth(texCoord);
        if (min(toEdge.x, toEdge.y) < 1.0) fColor.rgb = mix(fColor.rgb, vec3(1.0), 0.85);
    }
}
