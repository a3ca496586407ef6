// Orthographic camera without angle, up or right: the image plane is resized to what a
// perspective camera sees at the look_at distance (1.33 × 1 at distance 1), here from
// high up and tilted by a sky vector.
#version 3.7;
camera {
  orthographic
  location <6, 9, -8>
  look_at <0, 0.5, 0>
  sky <0.3, 1, 0>
}
#include "world.inc"
