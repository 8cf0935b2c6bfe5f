#version 330 core
// "Generalising Texture Mapping": the texture as a label (the pixel's colour, no light) or as material
// (it sets the reflection coefficients of the Phong model, for all light terms or only some of them):
//   I = ka Ia + kd Id max(N.L, 0) + ks Is max(R.V, 0)^shininess

in vec3 position;
in vec3 normal;
in vec2 texCoord;

out vec4 fColor;

uniform sampler2D tex;

uniform vec3 lightPosition;    // view space
uniform vec3 ambientLight;     // Ia
uniform vec3 lightColour;      // Id = Is
uniform vec3 materialAmbient;  // ka, kd, ks of the untextured material
uniform vec3 materialDiffuse;
uniform vec3 materialSpecular;
uniform float shininess;

uniform bool textureAsLabel;
uniform bool textureInAmbient;
uniform bool textureInDiffuse;
uniform bool textureInSpecular;

void main()
{
    vec3 Ct = texture( tex, texCoord ).rgb;
    vec3 ka = materialAmbient;
    vec3 kd = materialDiffuse;
    vec3 ks = materialSpecular;

    // BEGIN SOLUTION
    // STUB: kd = vec3(1.0, 0.0, 1.0); // magenta placeholder. Lab 6 (texture-as-material) step 2: the texture as label, or as ka, kd, ks
    if (textureAsLabel) {
        fColor = vec4(Ct, 1.0); // the label: the texture colour is the pixel colour, light plays no part
        return;
    }
    if (textureInAmbient)  ka = Ct;
    if (textureInDiffuse)  kd = Ct;
    if (textureInSpecular) ks = Ct;
    // END SOLUTION

    vec3 N = normalize(normal);
    vec3 L = normalize(lightPosition - position);
    vec3 V = normalize(-position);
    vec3 R = reflect(-L, N);
    float diffuse = max(dot(N, L), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(R, V), 0.0), shininess) : 0.0;

    vec3 I = ka * ambientLight + kd * lightColour * diffuse + ks * lightColour * specular;
    fColor = vec4(I, 1.0);
}
