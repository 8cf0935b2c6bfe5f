# Every intersection of the lecture side by side, each with its texture coordinates shown by a
# checkerboard: the plane (t = -(P0.N + D) / (V.N)), a concave polygon (plane, then point in polygon),
# a general quad with the bilinear (s, t) of p = s a + t b + s t (c - b), a triangle (Moller-Trumbore,
# barycentrics), a sphere (geometric form) and an ellipsoid (a sphere intersected in its own space).
camera:
  eye: [0, 2.8, 9.5]
  lookAt: [0, 1.1, 0]
  up: [0, 1, 0]
  fov: 56
render:
  width: 800
  height: 450
  samplesPerPixel: 9
  antialiasing: regular
  maxDepth: 2
  background: [0.55, 0.7, 0.9]
materials:
  floor: {ambient: 0.12, diffuse: 0.8, texture: {checker: {even: [0.85, 0.85, 0.8], odd: [0.35, 0.35, 0.4], size: 1}}}
  unitChecker: {ambient: 0.15, diffuse: 0.85, specular: 0.3, shininess: 40, texture: {checker: {even: [0.95, 0.6, 0.1], odd: [0.15, 0.3, 0.8], size: 0.125}}}
  sphereChecker: {ambient: 0.15, diffuse: 0.85, specular: 0.4, shininess: 60, texture: {checker: {even: [0.9, 0.15, 0.15], odd: [0.95, 0.95, 0.9], size: 0.0625}}}
lights:
  - point: {position: [-4, 8, 6], color: 0.8}
  - directional: {direction: [1, 2, 1], color: 0.3}
shapes:
  - plane: {normal: [0, 1, 0], offset: 0, material: floor}
  # A concave polygon: an arrow.
  - polygon:
      vertices: [[-5.2, 0.2, 0], [-3.6, 0.2, 0], [-3.6, -0.3, 0], [-2.6, 0.7, 0], [-3.6, 1.7, 0], [-3.6, 1.2, 0], [-5.2, 1.2, 0]]
      material: unitChecker
      transform: [{scale: 0.85}, {translate: [0.15, 0.4, 0.3]}]
  # A general (not parallelogram) convex quad: the checkerboard follows its bilinear (s, t).
  - quad: {corners: [[-2.3, 0.01, 0.8], [-0.4, 0.01, 0.8], [-0.7, 2.2, 0.8], [-2.0, 1.6, 0.8]], material: unitChecker, transform: [{rotate: {axis: [0, 1, 0], degrees: 15}}]}
  - triangle: {vertices: [[0.2, 0.01, 1.2], [2.0, 0.01, 0.8], [0.9, 2.3, 0.3]], uvs: [[0, 0], [1, 0], [0.5, 1]], material: unitChecker}
  - sphere: {center: [2.8, 1, 0.8], radius: 1, material: sphereChecker}
  - sphere:
      radius: 1
      material: sphereChecker
      transform: [{scale: [0.5, 1.3, 0.5]}, {rotate: {axis: [0, 0, 1], degrees: -30}}, {translate: [4.3, 1.25, -1.6]}]
