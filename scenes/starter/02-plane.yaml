# Starter scene 2 (labs/13-raytrace.md, "A picture at every step"): the sphere stands on a plane.
# Needs what scene 1 needs and raytrace-plane step 1. Still no light: flat colours, so the plane is one colour
# up to the horizon and the sphere is a disc on it.
#   render scenes/starter/02-plane.yaml --out 02.png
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
  red: {ambient: [0.85, 0.2, 0.15]}
  floor: {ambient: [0.55, 0.6, 0.45]}
shapes:
  - plane: {normal: [0, 1, 0], offset: 0, material: floor}
  - sphere: {center: [0, 1, 0], radius: 1, material: red}
