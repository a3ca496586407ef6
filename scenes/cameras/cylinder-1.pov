// Cylinder camera type 1, axis along up: the angle spans the width, the height is up's length.
#version 3.7;
camera {
  cylinder 1
  angle 200
  location <0, 1.5, -0.5>
  look_at <0, 1.4, 3>
  up y * 3
}
#include "world.inc"
