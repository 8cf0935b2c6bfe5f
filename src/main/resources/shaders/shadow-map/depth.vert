#version 330 core
// Shadow pass: "render scene from the viewpoint of each light source and only keep depth buffer values
// in shadow buffers". There is no colour attachment: this pass writes depth only.

layout(location = 0) in vec3 vPosition;   // viscomp.gl.Mesh.POSITION

uniform mat4 Model;
uniform mat4 lightSpaceMatrix;            // world -> the light's clip space (its projection * its view)

out vec3 worldPosition;

void main()
{
    vec4 world = Model * vec4(vPosition, 1.0);
    worldPosition = world.xyz;
    gl_Position = lightSpaceMatrix * world;
}
