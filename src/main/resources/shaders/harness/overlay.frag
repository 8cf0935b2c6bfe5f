#version 330 core
// The box's texels as they are (premultiplied alpha); blending puts them over the frame.

in vec2 uv;
out vec4 fragColour;

uniform sampler2D box;

void main()
{
    fragColour = texture(box, uv);
}
