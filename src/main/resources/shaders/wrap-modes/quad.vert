#version 330 core
// The lecture's vertex shader without the colour: texture coordinates pass through unchanged, so the
// fragment shader sees s and t from -1 to 2 and the wrap mode decides what lies outside [0, 1].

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
