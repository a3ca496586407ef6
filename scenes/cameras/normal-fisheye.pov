// A fisheye camera with a ripples normal: the pattern is evaluated at the fisheye's own
// coordinates (the polar angle and the angle off the axis).
#version 3.7;
camera {
  fisheye
  angle 180
  location <0, 1.5, -2>
  look_at <0, 1.2, 3>
  normal { ripples 0.3 frequency 3 }
}
#include "world.inc"
