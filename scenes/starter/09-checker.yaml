# Starter scene 9 (labs/13-raytrace.md, "A picture at every step"): a checkerboard floor to the horizon, whose
# far squares alias at one sample a pixel: the picture that supersampling is for.
# Needs what scene 8 needs and raytrace-textures step 1; with --spp 16 raytrace-antialias step 1 (regular 4 x 4),
# with --spp 16 --antialias jittered step 2.
#   render scenes/starter/09-checker.yaml --out 09.png
#   render scenes/starter/09-checker.yaml --spp 16 --out 09-regular.png
#   render scenes/starter/09-checker.yaml --spp 16 --antialias jittered --out 09-jittered.png
camera:
  eye: [0, 1.2, 6]
  lookAt: [0, 0.8, 0]
  fov: 50
render:
  width: 320
  height: 240
  background: [0.35, 0.55, 0.9]
  sphereIntersector: algebraic
materials:
  floor:
    ambient: 0.15
    diffuse: 0.85
    texture:
      checker: {even: [0.95, 0.15, 0.1], odd: [0.98, 0.88, 0.2], size: 1}
  mirror: {ambient: 0.02, diffuse: 0.05, specular: 0.9, shininess: 300, reflective: 0.85}
lights:
  - point: {position: [-4, 6, 5], color: 1.2, attenuation: [1, 0.02, 0]}
shapes:
  - plane: {normal: [0, 1, 0], offset: 0, material: floor}
  - sphere: {center: [0, 1, -0.5], radius: 1, material: mirror}
