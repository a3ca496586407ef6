// A perspective camera whose rays are perturbed by a normal pattern (wrinkles, scaled in
// the image plane's -0.5..0.5 coordinates) and a second, added one (its amount).
#version 3.7;
camera {
  location <0, 2.5, -6.5>
  look_at <0, 1, 0>
  right x * image_width / image_height
  normal { wrinkles 0.4 scale 0.05 }
  normal { bump_size 0.6 }
}
#include "world.inc"
