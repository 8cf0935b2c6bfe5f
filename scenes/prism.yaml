# Frequency-dependent refraction ("Snell's law is different for different wave-lengths"): looking through
# a glass prism at a bright slit behind it. The glass's index follows Cauchy's equation n = A + B / lambda^2,
# so each wavelength band bends by its own angle and the slit is seen spread into its colours. White light
# is split into bands where it enters the dispersive glass; each band is traced with its own index.
# Framed so that the slit is seen twice: directly (the white line across the bottom) and through the prism (the
# band of colours); a grey wall, lit, shows the prism's outline and its shadow.
camera:
  eye: [0, 0.3, 7]
  lookAt: [0, -1.2, 0]
  up: [0, 1, 0]
  fov: 64
render:
  width: 640
  height: 360
  samplesPerPixel: 4
  antialiasing: jittered
  maxDepth: 6
  wavelengthBands: 16
  background: [0.02, 0.02, 0.03]
materials:
  flint: {transparent: [1, 1, 1], ior: {cauchy: [1.62, 0.02]}, specular: [0.4, 0.4, 0.4], shininess: 300}
  slit: {emission: [1, 1, 1]}
  wall: {ambient: [0.1, 0.1, 0.11], diffuse: [0.45, 0.45, 0.48]}
lights:
  - point: {position: [3, 6, 6], color: 1}
shapes:
  # A prism lying along x, apex up: its cross-section is the triangle (y, z) = (1, 0), (-0.8, 0.9), (-0.8, -0.9),
  # tilted so that the camera's rays meet it near the angle of minimum deviation (not totally reflected inside).
  - group:
      material: flint
      transform: [{rotate: {axis: [1, 0, 0], degrees: -21}}]
      shapes:
        - quad: {corners: [[-2.5, -0.8, 0.9], [2.5, -0.8, 0.9], [2.5, 1, 0], [-2.5, 1, 0]]}
        - quad: {corners: [[-2.5, 1, 0], [2.5, 1, 0], [2.5, -0.8, -0.9], [-2.5, -0.8, -0.9]]}
        - quad: {corners: [[-2.5, -0.8, -0.9], [2.5, -0.8, -0.9], [2.5, -0.8, 0.9], [-2.5, -0.8, 0.9]]}
        - polygon: {vertices: [[-2.5, 1, 0], [-2.5, -0.8, -0.9], [-2.5, -0.8, 0.9]]}
        - polygon: {vertices: [[2.5, 1, 0], [2.5, -0.8, 0.9], [2.5, -0.8, -0.9]]}
  - quad: {corners: [[-14, -14, -6], [14, -14, -6], [14, 8, -6], [-14, 8, -6]], material: wall}
  - quad: {corners: [[-12, -6.1, -5.99], [12, -6.1, -5.99], [12, -5.7, -5.99], [-12, -5.7, -5.99]], material: slit}
