package viscomp.raytrace.scene;

import viscomp.raytrace.geometry.Shape;
import viscomp.raytrace.material.Material;

/** A shape with its material: one "object o in the scene". */
public record SceneObject(String name, Shape shape, Material material) {}
