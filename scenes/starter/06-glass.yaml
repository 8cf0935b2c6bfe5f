# Starter scene 6 (labs/13-raytrace.md, "A picture at every step"): a glass sphere in front, which bends
# what is behind it upside down, and reflects a little (Fresnel).
# Needs what scene 5 needs and raytrace-recursion step 2 (Snell's law).
#   render scenes/starter/06-glass.yaml --out 06.png
camera:
  eye: [0, 1.2, 6]
  lookAt: [0, 1, 0]
  fov: 45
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
lights:
  - point: {position: [-4, 6, 5], color: 1.2, attenuation: [1, 0.02, 0]}
shapes:
  - plane: {normal: [0, 1, 0], offset: 0, material: floor}
  - sphere: {center: [-0.9, 1, -0.6], radius: 1, material: red}
  - sphere: {center: [1.3, 0.9, -0.2], radius: 0.9, material: mirror}
  - sphere: {center: [0.1, 0.55, 2.2], radius: 0.55, material: glass}
