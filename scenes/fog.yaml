# Fog, one of the slides' advanced phenomena: exponential extinction along every ray, c' = f c + (1 - f)
# c_fog with f = e^(-density d). A row of spheres fades into the haze with distance; so does the floor.
camera:
  eye: [0, 1.3, 4]
  lookAt: [0.6, 0.8, -6]
  up: [0, 1, 0]
  fov: 55
render:
  width: 640
  height: 360
  samplesPerPixel: 4
  antialiasing: jittered
  maxDepth: 2
fog:
  color: [0.72, 0.74, 0.78]
  density: 0.09
materials:
  ground: {ambient: 0.15, diffuse: 0.7, texture: {checker: {even: [0.55, 0.5, 0.4], odd: [0.3, 0.28, 0.22], size: 1}}}
  red: {ambient: [0.12, 0.02, 0.02], diffuse: [0.8, 0.15, 0.1], specular: 0.4, shininess: 50}
  mirror: {diffuse: 0.05, specular: 0.6, shininess: 100, reflective: 0.7}
lights:
  - directional: {direction: [-0.5, 1, 0.7], color: 0.9}
shapes:
  - plane: {normal: [0, 1, 0], material: ground}
  - sphere: {center: [-1.2, 0.7, 0], radius: 0.7, material: red}
  - sphere: {center: [1.4, 0.7, -3], radius: 0.7, material: mirror}
  - sphere: {center: [-1.2, 0.7, -6], radius: 0.7, material: red}
  - sphere: {center: [1.4, 0.7, -9], radius: 0.7, material: red}
  - sphere: {center: [-1.2, 0.7, -12], radius: 0.7, material: red}
  - sphere: {center: [1.4, 0.7, -15], radius: 0.7, material: red}
  - sphere: {center: [-1.2, 0.7, -18], radius: 0.7, material: red}
