// diffuse with a backside amount: a leaf-like disc and an open cylinder lit from behind
// (the far side shows the backside diffuse, without highlights), a translucent ball, and
// a disc whose second `diffuse` resets the backside amount to 0.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.3, 0.4, 0.6> }
camera { location <0, 1.6, -5> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <2, 4, 6> color rgb 1 }
light_source { <-4, 3, -3> color rgb 0.3 }
plane { y, 0 pigment { checker rgb 1 rgb 0.3 } }
disc { <-1.6, 1.2, 0>, <0.2, 0, -1>, 0.8 pigment { rgb <0.3, 0.9, 0.2> } finish { diffuse 0.5, 0.6 phong 0.5 } }
cylinder { <1.5, 0.2, 0.5>, <1.5, 1.8, 0.5>, 0.7 open pigment { rgb <0.9, 0.6, 0.3> } finish { diffuse 0.7 0.3 brilliance 2 specular 0.4 } }
sphere { <0, 0.6, -1.5>, 0.5 pigment { rgbf <1, 1, 1, 0.5> } finish { diffuse 0.4, 0.4 } }
disc { <0, 2.2, 1>, <0, -0.3, -1>, 0.6 pigment { rgb <0.8, 0.3, 0.8> } finish { diffuse 0.5, 0.8 diffuse 0.6 } }
