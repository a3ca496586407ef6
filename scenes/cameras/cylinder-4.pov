// Cylinder camera type 4, axis along right, rays parallel in width (origins move along the axis).
#version 3.7;
camera {
  cylinder 4
  angle 120
  location <0, 1.5, -2>
  look_at <0, 0.8, 3>
  right x * 6
  rotate <0, -20, 0>
}
#include "world.inc"
