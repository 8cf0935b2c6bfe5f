# The default scene: Whitted's 1980 picture, remade. A mirror sphere and a glass sphere over a
# checkerboard plane, under a blue sky. Everything the lecture's raytrace(v, d) does is in it: shadow
# rays, perfect reflection, refraction by Snell's law (with Fresnel weighting), recursion to a depth.
# The main job renders the copy embedded in the jar (src/main/resources/scenes/whitted.yaml).
camera:
  eye: [0, 1.6, 6.5]        # the viewing position v
  lookAt: [0, 0.9, 0]       # the look-at point a
  up: [0, 1, 0]             # the up vector u
  fov: 50                   # degrees across the width (the slides' fov)
render:
  width: 640
  height: 480
  samplesPerPixel: 4        # 2 x 2 jittered samples a pixel
  antialiasing: jittered
  maxDepth: 6
  background: [0.35, 0.55, 0.90]
materials:
  floor:
    ambient: 0.15
    diffuse: 0.85
    specular: 0.15
    shininess: 20
    texture:
      checker: {even: [0.95, 0.15, 0.1], odd: [0.98, 0.88, 0.2], size: 1}
  mirror:
    ambient: 0.02
    diffuse: 0.05
    specular: 0.9
    shininess: 300
    reflective: 0.85
  glass:
    specular: 0.9
    shininess: 300
    transparent: 0.95
    ior: 1.5
    fresnel: true
lights:
  - point: {position: [-5, 9, 7], color: 0.85}
  - point: {position: [6, 7, 3], color: 0.35}
shapes:
  - plane: {normal: [0, 1, 0], offset: 0, material: floor}
  - sphere: {center: [-1.1, 1.0, -1.2], radius: 1.0, material: mirror}
  - sphere: {center: [1.05, 0.8, 0.9], radius: 0.8, material: glass}
