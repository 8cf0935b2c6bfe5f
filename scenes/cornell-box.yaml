# The Cornell box (geometry from meshes/cornell_box.obj, in millimetres, 17 quads) lit by the area light
# under its ceiling lamp: soft shadows from several shadow rays per point (the slides' "Advanced
# phenomena"). The camera is the published one: 35 mm lens on 25 mm film, 39.3 degrees.
camera:
  eye: [278, 273, -800]
  lookAt: [278, 273, 0]
  up: [0, 1, 0]
  fov: 39.3
  fovAxis: vertical
render:
  width: 512
  height: 512
  samplesPerPixel: 4
  antialiasing: jittered
  maxDepth: 3
materials:
  # Ambient stands in for the light the walls throw at each other, which a Whitted ray tracer does not follow.
  white: {ambient: [0.16, 0.16, 0.16], diffuse: [0.75, 0.75, 0.75]}
  red:   {ambient: [0.13, 0.015, 0.01], diffuse: [0.63, 0.07, 0.05]}
  green: {ambient: [0.03, 0.09, 0.02], diffuse: [0.14, 0.45, 0.09]}
  lamp:  {emission: [1, 1, 1]}
  chrome: {diffuse: [0.05, 0.05, 0.05], specular: [0.8, 0.8, 0.8], shininess: 200, reflective: [0.8, 0.8, 0.8]}
lights:
  # The ceiling lamp's rectangle (x 213..343, z 227..332), a little below the glowing quad that shows it.
  - area:
      corner: [213, 547.5, 227]
      edgeU: [130, 0, 0]
      edgeV: [0, 0, 105]
      color: [0.95, 0.9, 0.8]
      samples: 4            # 4 x 4 shadow rays per shaded point
shapes:
  - mesh:
      file: meshes/cornell_box.obj
      materials: {white: white, red: red, green: green}
      material: white
  - quad: {corners: [[213, 548.7, 227], [343, 548.7, 227], [343, 548.7, 332], [213, 548.7, 332]], material: lamp}
  - sphere: {center: [185, 245, 169], radius: 80, material: chrome}
