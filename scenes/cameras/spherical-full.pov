// Spherical camera with one angle (the vertical one is half of it) seeing all round:
// 360° × 180° from a point low above the floor.
#version 3.7;
camera {
  spherical
  angle 360
  location <0.5, 0.6, -1.5>
  look_at <0.5, 0.6, 3>
}
#include "world.inc"
