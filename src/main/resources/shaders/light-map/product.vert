#version 330 core
// One triangle that covers the whole surface cache, made from gl_VertexID (no vertex buffer):
// (-1,-1), (3,-1), (-1,3), with texture coordinates 0..1 over the visible square.

out vec2 texCoord;

void main()
{
    vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID >> 1) * 4 - 1);
    texCoord = (p + 1.0) * 0.5;
    gl_Position = vec4(p, 0.0, 1.0);
}
