#version 330 core
// What the wall shows in each mode. "Both" reads the surface cache, where the product of texture map and
// light map was stored once (product.frag) instead of being multiplied again for every pixel of every frame.
// The same program draws the post in front of the wall (show = OCCLUDER), plain wood, darker towards its foot.

in  vec2 texCoord;

out vec4 fColor;

uniform sampler2D tex;           // the texture map (sandstone bricks), repeated
uniform sampler2D lightMap;      // the precomputed illumination, low resolution
uniform sampler2D surfaceCache;  // texture map x light map, at the texture's resolution
uniform vec2 tiles;
uniform int show;
uniform vec3 occluderColour;

// The values of show (LightMapLab.Mode.shaderValue).
const int TEXTURE_ONLY = 0;
const int LIGHT_MAP_ONLY = 1;
const int LIGHT_MAP_LUXELS = 2;
const int BOTH = 3;
const int OCCLUDER = 4;

void main()
{
    if (show == OCCLUDER) {
        // Brighter on the side towards the torch (left) and towards the top: a plank, not a hole in the wall.
        fColor = vec4(occluderColour * (0.6 + 0.5 * (1.0 - texCoord.x)) * (0.8 + 0.2 * texCoord.y), 1.0);
        return;
    }
    if (show == TEXTURE_ONLY) {
        fColor = texture( tex, texCoord * tiles );
    } else if (show == LIGHT_MAP_ONLY) {
        fColor = texture( lightMap, texCoord );  // GL_LINEAR: the luxels blended, as Quake drew them
    } else if (show == LIGHT_MAP_LUXELS) {
        // The one luxel under the pixel, as GL_NEAREST would: shows how coarse the light map is.
        ivec2 size = textureSize( lightMap, 0 );
        fColor = texelFetch( lightMap, min(ivec2(texCoord * vec2(size)), size - 1), 0 );
    } else {
        fColor = texture( surfaceCache, texCoord );
    }
    fColor.a = 1.0;
}
