// Cylinder camera type 3, axis along up, rays parallel in height (origins move up the axis).
#version 3.7;
camera {
  cylinder 3
  angle 240
  location <0, 1.6, -0.5>
  look_at <0, 1.6, 3>
  up y * 2.5
}
#include "world.inc"
