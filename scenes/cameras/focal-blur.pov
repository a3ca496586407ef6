// Focal blur with a fixed number of samples (20: the 19-point hexagonal grid and one
// Halton point on the disc), focused on the column behind the ring.
#version 3.7;
camera {
  location <2.5, 2, -9.5>
  look_at <0, 1, 0>
  right x * image_width / image_height
  aperture 0.8
  blur_samples 20
  focal_point <0, 1, -7>
}
#include "world.inc"
