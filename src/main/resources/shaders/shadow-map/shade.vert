#version 330 core
// Shading pass: the camera's view. World positions go to the fragment shader, which looks them up in
// the shadow buffer.

layout(location = 0) in vec3 vPosition;   // viscomp.gl.Mesh.POSITION
layout(location = 1) in vec3 vNormal;     // Mesh.NORMAL

uniform mat4 Model;
uniform mat4 NormalMatrix;                // transpose(inverse(Model)): boxes are scaled unevenly
uniform mat4 View;
uniform mat4 Projection;

out vec3 worldPosition;
out vec3 worldNormal;

void main()
{
    vec4 world = Model * vec4(vPosition, 1.0);
    worldPosition = world.xyz;
    worldNormal = mat3(NormalMatrix) * vNormal;
    gl_Position = Projection * View * world;
}
