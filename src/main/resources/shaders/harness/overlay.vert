#version 330 core
// The harness's overlay (caption, help): one texture covering the viewport, which is set to the box's rectangle.
// No vertex buffer: the four corners come from gl_VertexID (a triangle strip).

out vec2 uv;

void main()
{
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
    uv = vec2(corner.x, 1.0 - corner.y); // the texture's first row is the box's top row
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
