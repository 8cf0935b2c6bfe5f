# The Stanford bunny (meshes/bunny.off, 75,408 triangles), seen as DESIGN.md's performance anchor sees it:
# pinhole at (0, 0, 2.435) looking at the box centre, 30 degrees, 512 x 512, one ray per pixel, one point
# light. With brute force every primary ray that enters the bunny's box tests all 75,408 triangles; an
# acceleration structure (--accel bvh) brings that down to a handful.
camera:
  eye: [0, 0, 2.435]
  lookAt: [0, 0, 0]
  up: [0, 1, 0]
  fov: 30
render:
  width: 512
  height: 512
  maxDepth: 0               # ray casting: primary and shadow rays only
  background: [0.12, 0.12, 0.14]
materials:
  clay: {ambient: [0.08, 0.07, 0.06], diffuse: [0.85, 0.72, 0.55], specular: [0.15, 0.15, 0.15], shininess: 30}
lights:
  - point: {position: [1.5, 2.5, 3], color: 1}
shapes:
  - mesh: {file: meshes/bunny.off, material: clay}
