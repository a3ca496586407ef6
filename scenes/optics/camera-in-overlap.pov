// The camera inside two overlapping glass balls of different ior, and inside a third,
// hollow one. The list of interiors a camera ray starts in follows the order of
// POV-Ray's bounding tree (the balls sorted by centre along the widest axis), not the
// scene's: the last interior of that list is the one the rays refract out of, so the
// two halves of the view bend differently.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 10 }

camera { location <0, 0.4, 0> look_at <0, 0.1, 5> angle 80 }
light_source { <-6, 9, -4> color rgb 1 }
light_source { <5, 4, 3> color rgb 0.3 }

plane { y, -3.2 pigment { checker color rgb 0.9 color rgb 0.15 scale 0.7 } }
plane { z, 12 pigment { gradient x color_map { [0 rgb <0.9, 0.3, 0.2>] [0.5 rgb <0.2, 0.7, 0.3>] [1 rgb <0.2, 0.3, 0.9>] } scale 3 } }

// Declared first, but centred right of the other: second in POV-Ray's tree.
sphere { <0.7, 0, 0.3>, 2.6
  pigment { rgbf <1, 0.97, 0.9, 0.95> }
  finish { phong 0.5 reflection 0.04 }
  interior { ior 1.25 }
}
sphere { <-0.8, 0.1, 0>, 2.4
  pigment { rgbf <0.9, 0.97, 1, 0.95> }
  finish { phong 0.5 reflection 0.04 }
  interior { ior 1.7 }
}
// A wide hollow ball round everything near the camera (air, ior 1).
sphere { <0, 0, 6>, 7.5 hollow pigment { rgbf 1 } interior { ior 1.05 } }

// Things seen through the glass.
#declare I = 0;
#while (I < 5)
  sphere { <-4 + I * 2, -2.2 + mod(I, 2) * 1.5, 5 + mod(I, 3)>, 0.8
    pigment { rgb <mod(I, 3) / 2, 0.4, 1 - mod(I, 2)> } finish { phong 0.6 } }
  #declare I = I + 1;
#end
box { <-1, -3.2, 3>, <1, -2.2, 4> pigment { rgb <0.9, 0.8, 0.2> } }
