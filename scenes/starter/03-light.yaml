# Starter scene 3 (labs/13-raytrace.md, "A picture at every step"): a point light. The sphere becomes round.
# Needs what scene 2 needs and raytrace-shading steps 1 (Phong) and 2 (the light's attenuation).
# Shadows are off here (the next scene turns them on), so the floor under the sphere is lit too.
#   render scenes/starter/03-light.yaml --out 03.png
camera:
  eye: [0, 1.2, 6]
  lookAt: [0, 1, 0]
  fov: 45
render:
  width: 320
  height: 240
  background: [0.35, 0.55, 0.9]
  sphereIntersector: algebraic
  shadows: false
materials:
  red: {ambient: [0.15, 0.03, 0.02], diffuse: [0.8, 0.2, 0.15], specular: 0.6, shininess: 40}
  floor: {ambient: [0.1, 0.1, 0.08], diffuse: [0.55, 0.6, 0.45]}
lights:
  - point: {position: [-4, 6, 5], color: 1.2, attenuation: [1, 0.02, 0]}
shapes:
  - plane: {normal: [0, 1, 0], offset: 0, material: floor}
  - sphere: {center: [0, 1, 0], radius: 1, material: red}
