#version 330 core
// The aliasing scene: a floor to the horizon and a star of thin wedges, in perspective.

layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec3 vColour;

out vec3 colour;
out vec3 worldPosition;

uniform mat4 ModelView;
uniform mat4 Projection;

void main()
{
    gl_Position = Projection * ModelView * vPosition;
    colour = vColour;
    worldPosition = vPosition.xyz;
}
