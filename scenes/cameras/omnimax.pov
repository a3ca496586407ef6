// Omnimax camera (default angle) at a wide aspect ratio: the dome image with its
// untraced corners and the cut below 45° under the axis.
#version 3.7;
camera {
  omnimax
  location <0, 0.6, -2.4>
  look_at <0, 1.6, 4>
  right x * 1.6
}
#include "world.inc"
