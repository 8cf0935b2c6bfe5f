#version 330 core
// Displacement mapping (the lecture: "use texture map to move surface points"): the vertex shader reads
// the height map and moves each vertex along its normal, so the shape itself changes, and with it the
// silhouette. It needs vertices where the detail is: a finely tessellated sphere or grid.

layout(location = 0) in vec3 vPosition;   // viscomp.gl.Mesh.POSITION
layout(location = 1) in vec3 vNormal;     // Mesh.NORMAL
layout(location = 2) in vec2 vTexCoord;   // Mesh.TEX_COORD

uniform mat4 ModelView;
uniform mat4 Projection;
uniform sampler2D heightMap;   // texture unit 1: GL_R8, .r is the height (0 = low, 1 = high)
uniform float heightScale;     // how far apart black and white are, in model units
uniform float heightLod;       // the MIP level whose texels lie as far apart as the vertices do

out vec3 viewPosition;
out float placeholder;         // 1 while step 1 is not written: the fragment shader shows magenta

// Step 1: move the vertex. Returns the displaced position in model space.
vec3 displace(vec3 position, vec3 normal, vec2 uv)
{
    // BEGIN SOLUTION
    // STUB: // Lab 8 (displacement-mapping) step 1: read the height with textureLod and move the position along the normal
    // STUB: placeholder = 1.0;
    // STUB: return position;
    // textureLod, not texture: a vertex shader has no neighbours to take derivatives from, so the level is given.
    float h = textureLod(heightMap, uv, heightLod).r;
    // Mid grey stays on the surface, white moves out, black moves in: the sphere keeps its mean size.
    return position + normal * heightScale * (h - 0.5);
    // END SOLUTION
}

void main()
{
    placeholder = 0.0;
    vec3 p = displace(vPosition, normalize(vNormal), vTexCoord);
    vec4 v = ModelView * vec4(p, 1.0);
    viewPosition = v.xyz;
    gl_Position = Projection * v;
}
