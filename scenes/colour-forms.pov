// Colour forms: a row of ten balls, each coloured with a different way of
// writing a colour, in a very wide (8:3) image. No #version but an
// assumed_gamma of 2.2, which POV-Ray 3.7 treats as the "3.6 with gamma" mode.

global_settings { assumed_gamma 2.2 }

#declare Step = 1.9;                         // distance between ball centres
#declare Radius = 1.6/2;
#declare Teal = colour rgb <0.1, 0.6, 0.6>;  // a declared colour
#declare Lift = <0, 0.1, 0>;                 // a declared vector

background { colour red 0.15 green 0.15 blue 0.2 }

camera {
  location <0, 0, -8>
  look_at <0, 0, 0>
  right x*image_width/image_height
}

light_source { <-20, 25, -30> color rgb 1 }
light_source { <10, -5, -40> color red 0.3 green 0.3 blue 0.35 }

sphere { <-4.5*Step, 0, 0>, Radius pigment { rgb <1, 0.3, 0.1> } }
sphere { <-3.5*Step, 0, 0>, Radius pigment { rgb 1 } }
sphere { <-2.5*Step, 0, 0>, Radius pigment { color rgb <0.2, 0.8, 0.3> } }
sphere { <-1.5*Step, 0, 0>, Radius pigment { colour rgb <0.2, 0.3, 0.9> } }
sphere { <-0.5*Step, 0, 0>, Radius pigment { color red 0.9 green 0.8 blue 0.1 } }
sphere { <0.5*Step, 0, 0>, Radius pigment { color rgbf <0.8, 0.2, 0.8, 0> } }
sphere { <1.5*Step, 0, 0>, Radius pigment { rgbt <0.1, 0.8, 0.8, 0> } }
sphere { <2.5*Step, 0, 0>, Radius pigment { colour rgbft <0.9, 0.5, 0.2, 0, 0> } }
sphere { <3.5*Step, 0, 0> + Lift, Radius pigment { color Teal } }
sphere { <4.5*Step, 0, 0> - Lift, Radius pigment { color green 0.7 } }
