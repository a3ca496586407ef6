// Ultra wide angle camera at 170°, looking down a little, with a left-handed frame
// flipped by a negative right vector.
#version 3.7;
camera {
  ultra_wide_angle
  angle 170
  location <0, 2.5, -1.5>
  look_at <0, 1, 3>
  right -x * image_width / image_height
}
#include "world.inc"
