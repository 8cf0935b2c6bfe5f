#version 330 core
// The Quake slide: "Multiply light map with texture map at run-time (and cache it)". Drawn into the
// surface cache, one fragment per cache texel, only when the texture map or the light map changed.

in  vec2 texCoord;

out vec4 fColor;

uniform sampler2D tex;       // the texture map, repeated `tiles` times over the surface
uniform sampler2D lightMap;  // the light map, once over the surface
uniform vec2 tiles;

void main()
{
    // BEGIN SOLUTION
    // STUB: fColor = vec4(1.0, 0.0, 1.0, 1.0); // magenta placeholder. Lab 9 (light-map) step 2: the texture map times the light map
    fColor = texture( tex, texCoord * tiles ) * texture( lightMap, texCoord );
    // END SOLUTION
    fColor.a = 1.0;
}
