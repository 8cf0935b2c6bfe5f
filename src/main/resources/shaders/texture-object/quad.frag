#version 330 core
// The lecture's fragment shader: the texture colour modulated by the interpolated vertex colour.

in  vec4 color;
in  vec2 texCoord;

out vec4 fColor;

uniform sampler2D tex;

void main()
{
    fColor = color * texture( tex, texCoord );
}
