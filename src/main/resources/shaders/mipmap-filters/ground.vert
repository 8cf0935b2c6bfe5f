#version 330 core
// A ground plane in perspective. Texture coordinates come from the vertices (one repeat per tile);
// uvOffset slides them along the plane in the demo, so the aliasing is seen shimmering.

layout(location = 0) in vec4 vPosition;
layout(location = 2) in vec2 vTexCoord;

out vec2 texCoord;

uniform mat4 ModelView;
uniform mat4 Projection;
uniform vec2 uvOffset;

void main()
{
    gl_Position = Projection * ModelView * vPosition;
    texCoord    = vTexCoord + uvOffset;
}
