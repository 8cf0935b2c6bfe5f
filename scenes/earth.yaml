# A texture-mapped earth: the NASA Blue Marble map (textures/earth_day.jpg, equirectangular) wrapped on a
# sphere by longitude and latitude, read through viscomp.sampling with the GL labs' wrap modes and a
# trilinear MIP filter, lit by a distant sun. The sphere is tilted by the earth's 23.4 degrees. 16:9, framed
# whole: the fov is horizontal (the slides'), so the sphere's 9.3 degrees of angular radius from 7.4 units
# away fit in the 11.6 degrees that a 40-degree fov leaves above and below the centre at 16:9.
camera:
  eye: [0, 0.5, 7.4]
  lookAt: [0, 0, 0]
  up: [0, 1, 0]
  fov: 40
render:
  width: 640
  height: 360
  samplesPerPixel: 4
  antialiasing: jittered
  maxDepth: 1
  background: [0.0, 0.0, 0.02]
materials:
  earth:
    ambient: [0.06, 0.06, 0.08]
    diffuse: [1, 1, 1]
    specular: [0.25, 0.25, 0.25]
    shininess: 40
    texture:
      image: {file: ../textures/earth_day.jpg, wrapS: repeat, wrapT: clamp-to-edge, minFilter: linear-mipmap-linear, magFilter: linear}
lights:
  - directional: {direction: [-1, 0.3, 0.8], color: [1, 0.97, 0.92]}
shapes:
  - sphere:
      radius: 1.2
      material: earth
      transform: [{rotate: {axis: [0, 1, 0], degrees: -20}}, {rotate: {axis: [0, 0, 1], degrees: 23.4}}]
