// text { ttf … }: strings in POV-Ray's timrom.ttf and cyrvetic.ttf (found through the
// library path), different thicknesses and offsets, turned so their sides show, one cut
// by a box in a difference.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <1.5, 3.2, -6.5>
  look_at <1.6, 0.9, 0>
  angle 50
}
light_source { <-6, 10, -8> color rgb 1 }
light_source { <8, 6, -4> color rgb 0.4 shadowless }

plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.55 scale 0.75 } }

text {
  ttf "timrom.ttf" "POV-Ray" 0.4, 0
  pigment { color rgb <0.9, 0.3, 0.2> }
  finish { phong 0.6 }
  rotate <0, -25, 0>
  translate <-1.6, 1.9, 0.5>
}

text {
  ttf "cyrvetic.ttf" "Text 37" 1.0, <0.05, 0.02, 0>
  pigment { color rgb <0.2, 0.5, 0.9> }
  scale <0.9, 1.1, 0.6>
  rotate <20, 30, 0>
  translate <0.2, 0.15, 0.3>
}

difference {
  text {
    ttf "timrom.ttf" "AWgy" 0.8, <0.1, 0, 0>
    scale 1.2
  }
  box { <1.0, 0.45, -0.5>, <4, 0.8, 0.3> }
  pigment { color rgb <0.3, 0.8, 0.3> }
  rotate <0, 35, 0>
  translate <2.2, 0.05, -1.4>
}
