#version 3.7;
global_settings { assumed_gamma 1 }
// POV-Ray 3.7.0.10 crashes on a short normal list.
camera { location <0,0,-3> look_at 0 }
sphere { 0, 1 pigment { rgb 1 }
  normal { brick normal { bumps 0.5 } brick_size <0.3,0.15,0.2> }
}
