# Starter scene 8 (labs/13-raytrace.md, "A picture at every step"): the lecture's other shapes, one each:
# a concave polygon (an arrow), a general quad, a triangle and an ellipsoid (a sphere stretched by a transform).
# Needs what scene 7 needs (without --accel bvh) and raytrace-polygon step 1, raytrace-quad step 1 and
# raytrace-transform steps 1 and 2.
#   render scenes/starter/08-shapes.yaml --out 08.png
camera:
  eye: [0, 1.8, 9]
  lookAt: [0, 1, 0]
  fov: 55
render:
  width: 320
  height: 240
  background: [0.35, 0.55, 0.9]
  sphereIntersector: algebraic
materials:
  floor: {ambient: [0.1, 0.1, 0.08], diffuse: [0.55, 0.6, 0.45]}
  orange: {ambient: 0.1, diffuse: [0.95, 0.55, 0.1], specular: 0.3, shininess: 30}
  blue: {ambient: 0.1, diffuse: [0.2, 0.35, 0.85], specular: 0.3, shininess: 30}
  green: {ambient: 0.1, diffuse: [0.2, 0.7, 0.3], specular: 0.3, shininess: 30}
  red: {ambient: [0.15, 0.03, 0.02], diffuse: [0.8, 0.2, 0.15], specular: 0.6, shininess: 40}
lights:
  - point: {position: [-4, 6, 5], color: 1.2, attenuation: [1, 0.02, 0]}
shapes:
  - plane: {normal: [0, 1, 0], offset: 0, material: floor}
  - polygon:
      vertices: [[-4.4, 0.3, 0], [-3.2, 0.3, 0], [-3.2, -0.1, 0], [-2.4, 0.8, 0], [-3.2, 1.7, 0], [-3.2, 1.3, 0], [-4.4, 1.3, 0]]
      material: orange
  - quad: {corners: [[-1.9, 0.01, 0.5], [-0.3, 0.01, 0.5], [-0.6, 2.0, 0.5], [-1.7, 1.5, 0.5]], material: blue}
  - triangle: {vertices: [[0.2, 0.01, 0.8], [1.8, 0.01, 0.6], [0.9, 2.1, 0.2]], material: green}
  - sphere:
      radius: 1
      material: red
      transform: [{scale: [0.5, 1.2, 0.5]}, {rotate: {axis: [0, 0, 1], degrees: -25}}, {translate: [3.2, 1.15, -0.5]}]
