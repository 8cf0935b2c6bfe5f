# Bump mapping in the ray tracer: the same sphere smooth, with a procedural height field and with the GL
# bump-mapping lab's height map (textures/gravel_height.png, read through viscomp.sampling). The surface does not
# move (the silhouette stays round, as the texture lecture says); only the normal is bent by the height's
# slopes, N' = dP'/ds x dP'/dt with P' = P + scale h(s, t) N, so the shading shows bumps.
camera:
  eye: [0, 1.3, 7]
  lookAt: [0, 0.9, 0]
  up: [0, 1, 0]
  fov: 52
render:
  width: 640
  height: 360
  samplesPerPixel: 4
  antialiasing: jittered
  maxDepth: 2
  background: [0.1, 0.1, 0.12]
materials:
  smooth: {ambient: [0.08, 0.06, 0.05], diffuse: [0.8, 0.6, 0.4], specular: 0.5, shininess: 60}
  bumpy:
    ambient: [0.08, 0.06, 0.05]
    diffuse: [0.8, 0.6, 0.4]
    specular: 0.5
    shininess: 60
    bump: {waves: {frequency: 12}, scale: 0.02}
  gravel:
    ambient: [0.08, 0.06, 0.05]
    diffuse: [0.8, 0.6, 0.4]
    specular: 0.5
    shininess: 60
    bump: {image: {file: ../textures/gravel_height.png, wrapS: repeat, wrapT: repeat}, scale: 0.015}
  floor: {ambient: 0.1, diffuse: 0.6, bump: {waves: {frequency: 1.5}, scale: 0.05}}
lights:
  - point: {position: [-3, 5, 5], color: 0.9}
  - point: {position: [4, 2, 3], color: 0.25}
shapes:
  - plane: {normal: [0, 1, 0], material: floor}
  - sphere: {center: [-2.3, 1, 0], radius: 1, material: smooth}
  - sphere: {center: [0, 1, 0], radius: 1, material: bumpy}
  - sphere: {center: [2.3, 1, 0], radius: 1, material: gravel}
