#version 330 core
// "Shading and Texture Interaction": what glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode) did in old
// OpenGL, "in the shader version of OpenGL ... implemented in the fragment shader".
//   Cf: the pixel colour (here the interpolated vertex colour), Ct: the texture colour, Cc: a constant colour.

in  vec4 color;
in  vec2 texCoord;

out vec4 fColor;

uniform sampler2D tex;
uniform vec4 constantColour;
uniform int envMode;

// The values of envMode (TextureShadingLab.Mode.shaderValue).
const int VERTEX_COLOUR = 0;
const int REPLACE = 1;
const int BLEND = 2;
const int MODULATE = 3;

void main()
{
    vec4 Cf = color;
    vec4 Ct = texture( tex, texCoord );
    vec4 Cc = constantColour;

    // BEGIN SOLUTION
    // STUB: fColor = vec4(1.0, 0.0, 1.0, 1.0); // magenta placeholder. Lab 5 (texture-shading) step 2: GL_REPLACE, GL_BLEND and GL_MODULATE by envMode
    if (envMode == REPLACE) {
        fColor = Ct;                                                   // GL_REPLACE: C = Ct
    } else if (envMode == BLEND) {
        fColor = vec4(Cf.rgb * (1.0 - Ct.rgb) + Cc.rgb * Ct.rgb, Cf.a * Ct.a); // GL_BLEND: C = Cf (1 - Ct) + Cc Ct
    } else if (envMode == MODULATE) {
        fColor = Cf * Ct;                                              // GL_MODULATE: C = Cf Ct
    } else {
        fColor = Cf;                                                   // no texture: the pixel colour alone
    }
    // END SOLUTION
}
