#version 330 core
// Bump and normal mapping (the lecture's "Bump Mapping"): the vertex shader only carries the position,
// the normal, the tangent frame and the texture coordinates into view space; the normals are
// perturbed per pixel in sphere.frag ("requires illumination computation for each pixel").

layout(location = 0) in vec3 vPosition;   // viscomp.gl.Mesh.POSITION
layout(location = 1) in vec3 vNormal;     // Mesh.NORMAL
layout(location = 2) in vec2 vTexCoord;   // Mesh.TEX_COORD
layout(location = 3) in vec4 vTangent;    // Mesh.TANGENT: xyz points the way s grows, w = +1 or -1 (handedness)

uniform mat4 ModelView;
uniform mat4 Projection;

out vec3 viewPosition;
out vec3 normal;
out vec4 tangent;     // w is the same at the three corners of a triangle, so interpolation keeps it exact
out vec2 texCoord;

void main()
{
    vec4 p = ModelView * vec4(vPosition, 1.0);
    viewPosition = p.xyz;
    // ModelView is a rotation and a translation here: it carries directions as they are (no inverse transpose needed).
    normal = mat3(ModelView) * vNormal;
    tangent = vec4(mat3(ModelView) * vTangent.xyz, vTangent.w);
    texCoord = vTexCoord;
    gl_Position = Projection * p;
}
