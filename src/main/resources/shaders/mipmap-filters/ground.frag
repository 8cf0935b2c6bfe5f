#version 330 core
// The filtering is all in the texture object's parameters (glTexParameteri): the shader only samples.
// In the false-colour modes tex is a texture whose every MIP level is one flat colour, so the colour
// says which level the sampler read.

in  vec2 texCoord;

out vec4 fColor;

uniform sampler2D tex;

void main()
{
    fColor = vec4(texture( tex, texCoord ).rgb, 1.0);
}
