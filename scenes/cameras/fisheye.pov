// Fisheye camera with a 220° field: outside the image circle no ray is traced (black);
// a tall image squeezes the circle, and the camera is turned about its axis.
#version 3.7;
camera {
  fisheye
  angle 220
  location <0, 1.5, -2.2>
  look_at <1, 1.2, 5>
  right x * 1.2
  up y
  rotate <0, 0, 20>
}
#include "world.inc"
