# A glass of water (docs/robustness.md, "Media that nest"): the water's side and bottom are the glass's inner wall and
# base (the same triangles, wound the other way), so a ray passes from glass straight into water, n1 = 1.5 to
# n2 = 1.333, with no sliver of air between. A straw-like rod stands in it and is bent where it enters the water. Both
# media use the exact Fresnel equations and absorb a little (Beer-Lambert): the water's colour deepens with its depth.
#   java -jar target/viscomp-labs.jar render scenes/glass-of-water.yaml --out out/glass-of-water.png
camera:
  eye: [0, 2.6, 6.2]
  lookAt: [0, 1.0, 0]
  up: [0, 1, 0]
  fov: 42
render:
  width: 480
  height: 480
  samplesPerPixel: 4
  antialiasing: jittered
  maxDepth: 10
  background: [0.55, 0.65, 0.8]
materials:
  floor: {ambient: 0.2, diffuse: 0.75, texture: {checker: {even: [0.92, 0.9, 0.85], odd: [0.2, 0.22, 0.3], size: 0.5}}}
  glass:
    specular: 0.6
    shininess: 400
    transparent: 1
    ior: 1.5
    fresnel: exact
    absorption: {color: [0.92, 0.97, 0.95], distance: 1}
  water:
    transparent: 1
    ior: 1.333
    fresnel: exact
    absorption: {color: [0.6, 0.85, 0.95], distance: 1}
  rod: {ambient: [0.25, 0.05, 0.05], diffuse: [0.8, 0.15, 0.1], specular: 0.3, shininess: 40}
  wall: {ambient: 0.25, diffuse: 0.7, texture: {checker: {even: [0.95, 0.95, 0.95], odd: [0.3, 0.45, 0.7], size: 0.4}}}
lights:
  - point: {position: [-4, 8, 5], color: 0.75}
  - point: {position: [5, 5, 3], color: 0.3}
shapes:
  - plane: {normal: [0, 1, 0], offset: 0, material: floor}
  - plane: {normal: [0, 0, 1], offset: 3, material: wall}
  - mesh: {file: meshes/tumbler.obj, material: glass}
  - mesh: {file: meshes/tumbler-water.obj, material: water}
  # The rod, leaning in the glass: from the inner base to above the rim.
  - group:
      material: rod
      transform: [{rotate: {axis: [0, 0, 1], degrees: -18}}, {translate: [0.35, 0.2, 0]}]
      shapes:
        - quad: {corners: [[-0.06, 0, 0.0], [0.06, 0, 0.0], [0.06, 3.0, 0.0], [-0.06, 3.0, 0.0]]}
