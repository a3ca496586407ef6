// material { }: a declared glass material (texture and interior) reused as it is and
// with its interior changed, a declared material whose transforms move its texture, and
// a material with a texture, an interior texture and an interior written in place.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.8, 0> }
light_source { <-3, 6, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 } }
#declare M_Glass = material {
  texture { pigment { rgbf <0.9, 1, 0.95, 0.9> } finish { reflection 0.1 phong 0.8 } }
  interior { ior 1.5 fade_distance 1 fade_power 2 fade_colour <0.2, 0.6, 0.9> }
}
#declare M_Stripes = material { texture { pigment { gradient x color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } } } scale 0.3 rotate z*30 }
sphere { <-1.5, 1, 0>, 0.9 material { M_Glass } }
sphere { <0, 1, 0.5>, 0.9 material { M_Glass interior { ior 1.2 } } }
sphere { <1.5, 1, 0>, 0.9 material { M_Stripes } }
box { <-0.4, 0, -1.8>, <0.4, 0.8, -1> material { texture { pigment { rgbt <1,0.8,0.6,0.8> } } interior_texture { pigment { rgbt <0.2,0.2,1,0.5> } } interior { ior 1.3 } } }
