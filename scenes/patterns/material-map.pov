// material_map: the textures of a palette image picked by palette index (an index
// past the count taken modulo, one at the count the last texture), then of an RGB
// image by its red level, with once, interpolate and map_type, the textures moving
// with the map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.8, 0.8, 0.85> }
camera { location <0, 0, -7> look_at <0, 0, 0> angle 50 }
light_source { <20, 30, -40> rgb 1 }
#declare Fin = finish { diffuse 0.7 ambient 0.2 }
#declare T0 = texture { pigment { rgb <0.9, 0.2, 0.1> } finish { Fin } }
#declare T1 = texture { pigment { checker rgb <0.1, 0.6, 0.2> rgb 1 scale 0.05 } finish { Fin } }
#declare T2 = texture { pigment { rgb <0.2, 0.3, 0.9> } normal { bumps 0.8 scale 0.05 } finish { Fin phong 0.6 } }
box { <0, 0, 0>, <1, 1, 0.1>
  texture { material_map { png "materials.png" texture { T0 } texture { T1 } texture { T2 } } }
  scale 2 translate <-3, 0.1, 0>
}
box { <0, 0, 0>, <1, 1, 0.1>
  texture { material_map { png "materials.png" once interpolate 2
      texture { T2 } texture { T0 } texture { T1 } texture { pigment { rgb <1, 1, 0> } finish { Fin } } }
    scale 1.2 rotate z * 20 }
  scale 1.4 translate <-0.7, 0.3, 0>
}
box { <0, 0, 0>, <1, 1, 0.1>
  texture { material_map { png "tiles.png" texture { T0 } texture { T1 } texture { T2 } texture { pigment { rgb 0.2 } finish { Fin } } } }
  scale 2 translate <1, 0.1, 0>
}
sphere { <-1.5, -1.2, 0>, 0.9
  texture { material_map { png "materials.png" map_type 1 texture { T1 } texture { T2 } texture { T0 } texture { pigment { rgb <0.9, 0.6, 0.9> } finish { Fin } } texture { pigment { rgb <0.5, 0.3, 0.1> } finish { Fin } } } }
  translate <0, 0, 0>
}
sphere { <1.5, -1.2, 0>, 0.9
  texture { material_map { png "materials.png" map_type 2 interpolate 4 texture { T0 } texture { T2 } } rotate y * 30 }
}
