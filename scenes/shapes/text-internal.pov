// text { internal N }: POV-Ray's built-in fonts, 1 to 3 and a number past them (which
// falls back to the logo font), with a thickness, an offset and a rotation each.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 3.0, -7>
  look_at <0, 1.2, 0>
  angle 52
}
light_source { <-5, 9, -9> color rgb 1 }
light_source { <7, 5, -5> color rgb 0.35 shadowless }

plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.6 scale 0.8 } }

text {
  internal 1 "Internal 1" 0.3, 0
  pigment { color rgb <0.9, 0.35, 0.2> }
  finish { phong 0.5 }
  translate <-3.1, 2.6, 0.8>
}

text {
  internal 2 "Font 2" 0.6, <0.04, 0, 0>
  pigment { color rgb <0.2, 0.5, 0.9> }
  rotate <0, -20, 0>
  translate <-3.0, 1.2, 0>
}

text {
  internal 3 "three" 0.5, 0
  pigment { color rgb <0.3, 0.8, 0.35> }
  scale 0.8
  rotate <0, 25, 0>
  translate <0.4, 1.6, -0.6>
}

text {
  internal 7 "PQ" 0.8, 0
  pigment { color rgb <0.85, 0.75, 0.2> }
  scale 0.7
  rotate <0, 30, 0>
  translate <0.8, 0.02, -2.6>
}
