// Panoramic camera: 180° across, the full ±90° vertically (the poles at BOUND_HUGE).
#version 3.7;
camera {
  panoramic
  location <0, 1.5, -0.5>
  look_at <0, 1.5, 3>
  sky <0.1, 1, 0>
}
#include "world.inc"
