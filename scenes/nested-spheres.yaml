# Nested spheres (docs/robustness.md, "Media that nest"): three concentric glass spheres of indices 1.3, 1.5 and 1.8,
# and beside them a sphere of glass 1.5 inside a sphere of the same glass, which is invisible, as it should be: where
# two media of the same index meet there is no surface (the ray tracer lets the ray pass without spending a bounce).
#   java -jar target/viscomp-labs.jar render scenes/nested-spheres.yaml --out out/nested-spheres.png
camera:
  eye: [0, 1.4, 7.5]
  lookAt: [0, 1.1, 0]
  up: [0, 1, 0]
  fov: 48
render:
  width: 640
  height: 400
  samplesPerPixel: 4
  antialiasing: jittered
  maxDepth: 12
  background: [0.5, 0.6, 0.75]
materials:
  floor: {ambient: 0.2, diffuse: 0.75, texture: {checker: {even: [0.95, 0.9, 0.8], odd: [0.25, 0.3, 0.45], size: 0.6}}}
  wall: {ambient: 0.25, diffuse: 0.7, texture: {checker: {even: [0.95, 0.95, 0.95], odd: [0.8, 0.3, 0.2], size: 0.5}}}
  n13: {transparent: 1, ior: 1.3, fresnel: exact}
  n15: {transparent: 1, ior: 1.5, fresnel: exact, absorption: {color: [0.85, 0.95, 0.9], distance: 1}}
  n18: {transparent: 1, ior: 1.8, fresnel: exact, absorption: {color: [0.95, 0.85, 0.6], distance: 1}}
  glass: {transparent: 1, ior: 1.5, fresnel: exact}
  same-glass: {transparent: 1, ior: 1.5, fresnel: exact}
lights:
  - point: {position: [-4, 8, 6], color: 0.8}
  - point: {position: [5, 4, 4], color: 0.3}
shapes:
  - plane: {normal: [0, 1, 0], offset: 0, material: floor}
  - plane: {normal: [0, 0, 1], offset: 3, material: wall}
  - sphere: {center: [-1.5, 1.2, 0], radius: 1.2, material: n13}
  - sphere: {center: [-1.5, 1.2, 0], radius: 0.8, material: n15}
  - sphere: {center: [-1.5, 1.2, 0], radius: 0.4, material: n18}
  - sphere: {center: [1.5, 1.2, 0], radius: 1.2, material: glass}
  - sphere: {center: [1.7, 1.4, 0.2], radius: 0.6, material: same-glass}
