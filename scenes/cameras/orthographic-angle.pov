// Orthographic camera with an angle: the width is 2·d·tan(angle/2) at the look_at
// distance d even though right and up are given; then the camera is turned and moved.
#version 3.7;
camera {
  orthographic
  angle 50
  location <0, 2, -9>
  look_at <0, 1, 0>
  right x * image_width / image_height
  up y
  rotate <0, 35, 0>
  translate <0.5, 0.5, 0>
}
#include "world.inc"
