#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0,-3> look_at 0 aperture 0.5 blur_samples 10
  bokeh { pigment { rgb 1 } color rgb 1 }
}
sphere { 0, 1 pigment { rgb 1 } }
