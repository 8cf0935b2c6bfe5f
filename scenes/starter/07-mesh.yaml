# Starter scene 7 (labs/13-raytrace.md, "A picture at every step"): a triangle mesh, the Utah teapot
# (../meshes/teapot.obj, 6,320 triangles), beside the spheres.
# Needs what scene 6 needs and raytrace-triangle step 1. The skeleton renders it with the kd-tree, which has
# no student code; with --accel bvh it needs raytrace-bvh steps 1 and 2 too (the same picture, and --stats
# shows the BVH's box and triangle tests).
#   render scenes/starter/07-mesh.yaml --out 07.png
#   render scenes/starter/07-mesh.yaml --accel bvh --out 07-bvh.png --stats 07-bvh.json
camera:
  eye: [0, 1.6, 6.5]
  lookAt: [0, 0.9, 0]
  fov: 50
render:
  width: 320
  height: 240
  background: [0.35, 0.55, 0.9]
  sphereIntersector: algebraic
  maxDepth: 5
materials:
  red: {ambient: [0.15, 0.03, 0.02], diffuse: [0.8, 0.2, 0.15], specular: 0.6, shininess: 40}
  floor: {ambient: [0.1, 0.1, 0.08], diffuse: [0.55, 0.6, 0.45]}
  mirror: {ambient: 0.02, diffuse: 0.05, specular: 0.9, shininess: 300, reflective: 0.85}
  glass: {specular: 0.9, shininess: 300, transparent: 0.95, ior: 1.5, fresnel: true}
  porcelain: {ambient: 0.08, diffuse: [0.8, 0.8, 0.75], specular: 0.5, shininess: 60}
lights:
  - point: {position: [-4, 6, 5], color: 1.2, attenuation: [1, 0.02, 0]}
shapes:
  - plane: {normal: [0, 1, 0], offset: 0, material: floor}
  - sphere: {center: [-2.2, 0.8, -1.2], radius: 0.8, material: red}
  - sphere: {center: [2.3, 0.8, -1.0], radius: 0.8, material: mirror}
  - sphere: {center: [1.3, 0.45, 1.6], radius: 0.45, material: glass}
  - mesh: {file: ../meshes/teapot.obj, material: porcelain, smooth: true, transform: [{scale: 0.55}, {translate: [-0.1, 0, -0.4]}]}
