# The Utah teapot (meshes/teapot.obj, 6,320 triangles, positions only: smooth normals averaged from the faces) in
# chrome on a checkerboard, reflecting it: meshes, mirror reflection and shadows together.
camera:
  eye: [0, 4.2, 8]
  lookAt: [0, 1.3, 0]
  up: [0, 1, 0]
  fov: 46
render:
  width: 480
  height: 360
  samplesPerPixel: 4
  antialiasing: jittered
  maxDepth: 3
  background: [0.25, 0.28, 0.35]
materials:
  floor: {ambient: 0.12, diffuse: 0.8, texture: {checker: {even: [0.9, 0.9, 0.9], odd: [0.15, 0.15, 0.18], size: 1}}}
  chrome: {ambient: [0.03, 0.03, 0.04], diffuse: [0.1, 0.1, 0.12], specular: [0.9, 0.9, 0.9], shininess: 120, reflective: [0.75, 0.75, 0.78]}
lights:
  - point: {position: [-4, 9, 6], color: 0.9}
  - point: {position: [6, 4, 2], color: 0.3}
shapes:
  - plane: {normal: [0, 1, 0], material: floor}
  - mesh: {file: meshes/teapot.obj, material: chrome}
