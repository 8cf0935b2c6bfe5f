# Starter scene 1 (labs/13-raytrace.md, "A picture at every step"): one sphere, flat shaded.
# Needs raytrace-camera steps 1 and 2 and raytrace-sphere step 1 (the algebraic form, chosen below).
# There is no light: a pixel is the sphere's ambient colour where its ray hits, else the background.
#   render scenes/starter/01-sphere.yaml --out 01.png
#   ... --sphere-intersector geometric --out 01-geometric.png            (step 2: the same picture)
#   ... --sphere-intersector precision-improved --out 01-improved.png    (step 3: the same picture)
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
shapes:
  - sphere: {center: [0, 1, 0], radius: 1, material: red}
