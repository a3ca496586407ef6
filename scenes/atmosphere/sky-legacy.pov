// sky_sphere by the rules before 3.7 (#version 3.6): layers with filter and transmit
// over a background colour that shows through the sky.
#version 3.6;
global_settings { assumed_gamma 1 }

camera { location <0, 1, -5> look_at <0, 1.6, 0> angle 80 }
light_source { <-5, 8, -6> rgb 1 }
background { rgb <0.2, 0.05, 0.1> }

sky_sphere {
  pigment {
    gradient y
    color_map { [0 rgbt <0.9, 0.9, 0.7, 0.2>] [0.5 rgbf <0.2, 0.4, 0.9, 0.5>] [1 rgbft <0, 0, 0.3, 0.3, 0.6>] }
  }
  pigment {
    wrinkles
    color_map { [0.4 rgbt 1] [0.8 rgbf <1, 0.9, 0.8, 0.4>] [1 rgb <1, 0.9, 0.8>] }
    scale 0.2
  }
  rotate x * -20
}

plane { y, 0 pigment { rgb 0.5 } finish { reflection 0.3 } }
sphere { <0, 1, 0>, 1 pigment { rgb 0.2 } finish { reflection 0.8 } }
