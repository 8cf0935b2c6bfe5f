#version 330 core
// The wall: texture coordinates 0..1 across it; the texture map repeats `tiles` times over that,
// the light map and the surface cache cover it once.

layout(location = 0) in vec4 vPosition;
layout(location = 2) in vec2 vTexCoord;

out vec2 texCoord;

uniform mat4 ModelView;
uniform mat4 Projection;

void main()
{
    gl_Position = Projection * ModelView * vPosition;
    texCoord    = vTexCoord;
}
