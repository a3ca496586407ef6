// Focal blur with a minimum and a maximum (4 to 50 samples) stopped by the confidence
// test, the default focal distance (the direction's length, here set by angle) and a
// camera turned after it is built.
#version 3.7;
camera {
  angle 60
  location <0, 3, -8>
  look_at <0, 0.8, 0>
  right x * image_width / image_height
  aperture 0.4
  blur_samples 4, 50
  confidence 0.95
  variance 1 / 2000
  rotate <0, 25, 0>
}
#include "world.inc"
