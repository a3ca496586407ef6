// The object pattern: inside or outside an object, with two colours, two pigments, two
// textures or two normals, the object transformed on its own and with the pattern, a
// CSG, a colour left to its default and a normal of the inside value alone.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.9, 0.9, 0.95> }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 50 }
light_source { <20, 30, -40> rgb 1 }
#declare Fin = finish { diffuse 0.7 ambient 0.2 phong 0.3 }
#declare Star = union {
  box { <-0.6, -0.15, -2>, <0.6, 0.15, 2> }
  box { <-0.15, -0.6, -2>, <0.15, 0.6, 2> }
  rotate z * 20
}
box { <-3.05, 0.1, 0>, <-1.05, 2.1, 0.1> finish { Fin }
  pigment { object { Star rgb <0.9, 0.2, 0.1> rgb <0.1, 0.2, 0.8> } translate <-2.05, 1.1, 0> }
}
box { <-1, 0.1, 0>, <1, 2.1, 0.1> finish { Fin }
  pigment { object { difference { sphere { 0, 0.8 } cylinder { -z * 2, z * 2, 0.4 } }
      pigment { checker rgb 1 rgb 0.7 scale 0.2 }, pigment { bozo color_map { [0 rgb <0.9, 0.6, 0>] [1 rgb <0.4, 0, 0.3>] } scale 0.3 } }
    scale <1.2, 1, 1> translate <0, 1.1, 0> }
}
box { <1.05, 0.1, 0>, <3.05, 2.1, 0.1> finish { Fin }
  pigment { object { sphere { 0, 1 scale <0.5, 0.9, 4> } rgb <1, 1, 0.6> }
    rotate z * -30 translate <2.05, 1.1, 0> }
}
sphere { <-1.9, -1.1, 0>, 0.9
  texture { object { torus { 0.6, 0.25 rotate x * 90 }
      texture { pigment { rgb <0.8, 0.8, 0.2> } finish { Fin } }
      texture { pigment { rgb <0.2, 0.3, 0.9> } finish { Fin reflection 0.2 } } }
    translate <-1.9, -1.1, -0.6> }
}
sphere { <0, -1.1, 0>, 0.9 pigment { rgb <0.9, 0.6, 0.5> } finish { Fin }
  normal { object { box { <-0.3, -2, -2>, <0.3, 2, 2> rotate z * 45 }
      normal { bumps 0.8 scale 0.1 }, normal { gradient y 0.6 scale 0.2 } } }
}
sphere { <1.9, -1.1, 0>, 0.9 pigment { rgb <0.5, 0.7, 0.9> } finish { Fin }
  normal { object { cylinder { -z * 3, z * 3, 0.45 } } 2 accuracy 0.05 translate <1.9, -1.1, 0> }
}
