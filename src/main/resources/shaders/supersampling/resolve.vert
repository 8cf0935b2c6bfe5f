#version 330 core
// One triangle over the whole target, from gl_VertexID: (-1,-1), (3,-1), (-1,3).

void main()
{
    vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID >> 1) * 4 - 1);
    gl_Position = vec4(p, 0.0, 1.0);
}
