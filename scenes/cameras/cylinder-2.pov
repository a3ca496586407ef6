// Cylinder camera type 2, axis along right: the angle spans the height, the width is right's length.
#version 3.7;
camera {
  cylinder 2
  angle 150
  location <0, 1.2, -1.5>
  look_at <0, 1, 3>
  right x * 5
}
#include "world.inc"
