#version 330 core
// Per-pixel Phong: the vertex shader only moves position and normal into view space (eye at the origin).

layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vTexCoord;

out vec3 position;
out vec3 normal;
out vec2 texCoord;

uniform mat4 ModelView;
uniform mat4 Projection;

void main()
{
    vec4 p = ModelView * vPosition;
    gl_Position = Projection * p;
    position = p.xyz;
    normal   = mat3(ModelView) * vNormal; // ModelView only rotates and moves: its 3x3 part turns normals too
    texCoord = vTexCoord;
}
