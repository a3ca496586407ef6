// Constant fog: a filtering, transmitting fog colour with turbulence (octaves, omega,
// lambda, turb_depth), over a background and a floor that runs to the horizon; glass
// balls, one hollow, seen through it; a mirror.
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 1.5, -6> look_at <0, 1, 4> angle 65 }
light_source { <-5, 10, -6> rgb 1 }
background { rgb <0.1, 0.2, 0.5> }

fog {
  distance 9
  color rgbft <0.85, 0.8, 0.9, 0.3, 0.05>
  turbulence <0.6, 0.3, 0.6>
  octaves 4 omega 0.6 lambda 2.5
  turb_depth 0.4
}

plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 scale 1.5 } }
sphere { <-2, 1, 2>, 1 pigment { rgbf <1, 0.8, 0.8, 0.8> } interior { ior 1.3 } }
sphere { <0.5, 1, 5>, 1 pigment { rgbt <0.8, 0.9, 1, 0.7> } hollow }
box { <2, 0, 0>, <3.5, 3, 0.2> pigment { rgb 0.1 } finish { reflection 0.8 } rotate y * -30 }
cylinder { <-1, 0, 14>, <-1, 5, 14>, 0.8 pigment { rgb <1, 0.5, 0.2> } }
