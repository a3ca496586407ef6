// A pigment block without a pattern changes the pattern already there: its turbulence
// (octaves, lambda, omega), frequency, phase, wave form and colour map, on plain and on
// declared textures, and on the top layer of a layered texture. `quick_color` and the
// old `hf_gray_16` are read and ignored, as POV-Ray 3.7 does at its default quality.
#version 3.7;
global_settings { assumed_gamma 1.0 hf_gray_16 on }
background { rgb <0.2, 0.2, 0.25> }
camera { location <0, 6, -9> look_at <0, 0.4, 0> right x*image_width/image_height }
light_source { <-5, 9, -6> color rgb 1 }
#declare Vein = texture {
  pigment { granite turbulence 0.6 color_map { [0 rgb <0.8, 0.7, 0.6>] [0.5 rgb <0.3, 0.2, 0.2>] [1 rgb <0.9, 0.9, 0.8>] } scale 2 }
}
#declare Glaze = texture { Vein } texture { pigment { marble turbulence 0.5 color_map { [0.3 rgbt <0.2, 0.4, 0.8, 0.2>] [0.6 rgbt 1] } } }
plane { y, 0 texture { Vein pigment { octaves 3 } } }
sphere { <-3, 1, 0>, 1 texture { Vein pigment { turbulence 0.2 lambda 3 omega 0.7 } } }
sphere { <-1, 1, 0>, 1 texture { Vein pigment { frequency 3 phase 0.2 color_map { [0 rgb 1] [1 rgb <1, 0, 0>] } } } }
sphere { <1, 1, 0>, 1 pigment { checker rgb 0.1 rgb 0.9 scale 0.4 quick_color rgb <1, 0, 0> } pigment { turbulence 0.3 octaves 2 } }
sphere { <3, 1, 0>, 1 texture { Glaze pigment { octaves 2 frequency 2 } rotate y*30 } }
sphere { <0, 0.6, -2.5>, 0.6 pigment { wood color_map { [0 rgb <0.6, 0.3, 0.1>] [1 rgb <0.9, 0.7, 0.4>] } scale 0.2 } pigment { sine_wave turbulence 0.1 } }
