// height_field { function W, H { … } }: a smooth ripple from an expression, a declared
// function called with its grid point, a ramp that passes 1 and below 0 (the heights
// wrap around as POV-Ray stores them in a 16-bit image), and a water level.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 4.2, -6.5>
  look_at <0, 0.3, 0>
  angle 52
}
light_source { <-5, 10, -7> color rgb 1 }
light_source { <6, 5, -5> color rgb 0.3 shadowless }

plane { y, -0.01 pigment { checker color rgb 0.8 color rgb 0.55 } }

#declare Dome = function(a, b) { 1 - (pow(a - 0.5, 2) + pow(b - 0.5, 2)) * 3 }

height_field {
  function 64, 48 { 0.5 + 0.35 * sin(x * 12) * cos(y * 9) }
  smooth
  pigment { color rgb <0.9, 0.45, 0.2> }
  finish { phong 0.4 }
  translate <-0.5, 0, -0.5>
  scale <2.2, 0.8, 2.2>
  rotate <0, 20, 0>
  translate <-1.8, 0, 0.4>
}

height_field {
  function 33, 33 { Dome(x, y) }
  water_level 0.4
  pigment { color rgb <0.25, 0.55, 0.9> }
  translate <-0.5, 0, -0.5>
  scale <1.8, 1.2, 1.8>
  translate <1.5, 0, 1.2>
}

height_field {
  function 24, 16 { x * 1.3 - 0.15 + y * 0.1 }
  pigment { color rgb <0.35, 0.8, 0.35> }
  translate <-0.5, 0, -0.5>
  scale <1.6, 0.6, 1.2>
  rotate <0, -30, 0>
  translate <1.4, 0, -1.6>
}
