#version 330 core
// The aliasing slide: "Compute picture at a higher resolution; average the supersamples to find pixel
// colour". scene holds the picture at k x k the resolution: each pixel averages its own k x k block.
// With zoom > 1 every pixel is drawn as a zoom x zoom square, so the class can see the pixels.

out vec4 fColor;

uniform sampler2D scene;
uniform int k;
uniform int zoom;

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy) / zoom;  // the pixel of the picture this fragment shows

    // BEGIN SOLUTION
    // STUB: fColor = vec4(1.0, 0.0, 1.0, 1.0); // magenta placeholder. Lab 11 (supersampling) step 2: average the k x k supersamples of this pixel
    vec4 sum = vec4(0.0);
    for (int j = 0; j < k; j++) {
        for (int i = 0; i < k; i++) {
            sum += texelFetch(scene, pixel * k + ivec2(i, j), 0);
        }
    }
    fColor = sum / float(k * k);
    // END SOLUTION
}
