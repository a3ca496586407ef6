// tiling and pavement inside pigment functions (mixed in a function pattern) and in a
// normal_map: a pavement normal whose map entries are bumps, a tiling normal and dents.

camera { location <0, 3, -4> look_at 0 }
light_source { <2, 5, -3> rgb 1 }
#declare F = function { pigment { tiling 5 color_map { [0 rgb 0] [1 rgb 1] } scale 0.3 } }
#declare G = function { pigment { pavement number_of_sides 6 number_of_tiles 4 pattern 5 scale 0.2 } }
plane { y, 0 pigment { function { F(x, y, z).red * 0.5 + G(x, y, z).gray * 0.5 } color_map { [0 rgb 0] [1 rgb <1, 0.8, 0.5>] } } }
sphere { <0, 1, 0>, 1
  pigment { rgb 0.8 }
  normal { pavement 0.8 number_of_sides 3 number_of_tiles 6 pattern 11 normal_map { [0 bumps 0.3 scale 0.1] [0.5 tiling 2 0.5 scale 0.05] [1 dents 0.5 scale 0.2] } scale 0.2 }
}
