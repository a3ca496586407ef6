// The 3.7 reflection block: { min, max } with falloff, exponent, metallic reflection
// and metallic highlights, fresnel reflection with an interior ior, and conserve_energy
// on a transparent reflector.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.35, 0.5, 0.75> }
camera { location <0, 3, -8> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-6, 10, -7> color rgb 1 }
light_source { <6, 4, -5> color rgb <0.3, 0.3, 0.35> }
plane { y, 0 pigment { checker rgb <0.95, 0.9, 0.8> rgb <0.3, 0.15, 0.1> scale 1.5 }
  finish { reflection { 0, 0.8 falloff 3 } } }
sphere { <-2.6, 1, 0>, 1 pigment { rgb <0.9, 0.6, 0.1> }
  finish { reflection { 0.1, 0.9 metallic } metallic phong 0.9 phong_size 60 diffuse 0.3 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.05, 0.1, 0.3> }
  finish { reflection { 0.7 fresnel on } specular 0.6 roughness 0.02 }
  interior { ior 1.6 } }
sphere { <2.6, 1, 0>, 1 pigment { rgb <0.7, 0.2, 0.3> }
  finish { reflection { rgb <0.1, 0.2, 0.1>, rgb <0.9, 1, 0.8> exponent 2 falloff 0.5 } diffuse 0.5 } }
sphere { <-1.3, 0.5, -2.2>, 0.5 pigment { rgbf <0.6, 0.9, 1, 0.8> }
  finish { reflection 0.5 conserve_energy } }
sphere { <1.3, 0.5, -2.2>, 0.5 pigment { rgb <0.2, 0.5, 0.9> }
  finish { reflection { 0.2, 1 fresnel metallic 0.6 } } interior { ior 2.2 } }
#declare F = finish { reflection { 0.3 } }
box { <-4, 0, 2>, <4, 2.5, 2.3> pigment { rgb <0.4, 0.5, 0.4> } finish { F } }
