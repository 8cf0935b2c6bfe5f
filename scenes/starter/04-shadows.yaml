# Starter scene 4 (labs/13-raytrace.md, "A picture at every step"): shadow rays. The sphere's shadow falls
# on the floor, to the right of it and behind.
# Needs what scene 3 needs and raytrace-shadows step 1.
#   render scenes/starter/04-shadows.yaml --out 04.png
camera:
  eye: [0, 1.2, 6]
  lookAt: [0, 1, 0]
  fov: 45
render:
  width: 320
  height: 240
  background: [0.35, 0.55, 0.9]
  sphereIntersector: algebraic
materials:
  red: {ambient: [0.15, 0.03, 0.02], diffuse: [0.8, 0.2, 0.15], specular: 0.6, shininess: 40}
  floor: {ambient: [0.1, 0.1, 0.08], diffuse: [0.55, 0.6, 0.45]}
lights:
  - point: {position: [-4, 6, 5], color: 1.2, attenuation: [1, 0.02, 0]}
shapes:
  - plane: {normal: [0, 1, 0], offset: 0, material: floor}
  - sphere: {center: [0, 1, 0], radius: 1, material: red}
