// The old forms: finish { refraction F ior F } and finish { caustics F } on the object
// (promoted to its interior), next to the same glass written with interior { }; and a
// declared interior reused and changed.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.45, 0.6, 0.8> }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-4, 8, -5> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb <0.2, 0.2, 0.5> scale 0.5 } }
plane { z, 4 pigment { gradient x color_map { [0 rgb 1] [0.5 rgb <0.9, 0.3, 0.1>] [1 rgb 1] } } }
sphere { <-2, 1, 0>, 0.9 pigment { rgbf <1, 1, 1, 0.9> } finish { refraction 1 ior 1.5 phong 0.7 } }
sphere { <0, 1, 0>, 0.9 pigment { rgbf <1, 1, 1, 0.9> } finish { refraction 0.7 ior 1.3 caustics 0.8 } }
#declare Glass = interior { ior 1.5 caustics 0.5 }
sphere { <2, 1, 0>, 0.9 pigment { rgbf <1, 0.9, 0.9, 0.9> } interior { Glass ior 1.7 } }
sphere { <1, 0.35, -1.8>, 0.35 pigment { rgbt <0.9, 1, 0.9, 0.8> } interior { Glass } }
