// Spherical camera with a horizontal and a vertical angle (270° × 120°), tilted by sky.
#version 3.7;
camera {
  spherical
  angle 270, 120
  location <0, 1.5, -0.5>
  look_at <0, 1.2, 3>
  sky <-0.2, 1, 0>
}
#include "world.inc"
