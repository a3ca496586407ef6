// slope: the surface's slope against a direction (slope y, a tilted vector with a
// range), blended with the altitude of the pattern point, towards a point (point_at);
// in pigments, a slope_map'd normal, a texture_map, and a layer whose pigment sees the
// normal its own bumps left.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.6, 0.7, 0.9> }
camera { location <0, 1.6, -8> look_at <0, 0.1, 0> angle 48 }
light_source { <30, 60, -40> rgb 1 }
light_source { <-40, 20, -30> rgb 0.3 }
#declare Fin = finish { diffuse 0.7 ambient 0.15 phong 0.2 }
// Top left: plain `slope y`.
sphere { <-2.3, 1.2, 0>, 0.85 finish { Fin }
  pigment { slope y color_map { [0 rgb <0.2, 0.1, 0.5>] [0.5 rgb <0.9, 0.3, 0.1>] [1 rgb <1, 1, 0.8>] } }
}
// Top middle: a tilted direction with a range, and a wave form.
sphere { <0, 1.2, 0>, 0.85 finish { Fin }
  pigment { slope { <1, 2, -0.5>, 0.3, 0.9 } triangle_wave frequency 2
    color_map { [0 rgb <0.1, 0.4, 0.1>] [1 rgb <0.9, 0.9, 0.5>] } }
}
// Top right: towards a point in front and above.
sphere { <2.3, 1.2, 0>, 0.85 finish { Fin }
  pigment { slope { point_at <4, 4, -4> 0.5, 1 }
    color_map { [0 rgb 0.05] [0.6 rgb <0.2, 0.5, 0.9>] [1 rgb 1] } }
}
// Bottom left: slope and altitude (the altitude moves with the pattern's transform).
torus { 0.7, 0.3 rotate x * -50 translate <-2.3, -0.9, 0> finish { Fin }
  pigment { slope { -y * 2, 0, 0.6 altitude y, -1.3, -0.3 }
    color_map { [0 rgb <0.1, 0.6, 0.2>] [0.5 rgb <0.5, 0.35, 0.2>] [0.7 rgb <0.6, 0.6, 0.6>] [0.7 rgb 1] [1 rgb 1] } }
}
// Bottom middle: a normal from slope with altitude, reshaped by a slope_map, and a
// texture_map chosen by the slope.
sphere { <0, -0.9, 0>, 0.85
  texture {
    slope { y altitude <0, 1, 0.3>, -1.7, -0.1 }
    texture_map {
      [0.45 pigment { rgb <0.7, 0.3, 0.2> } normal { slope { x altitude y * 3 } 2 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.2 } finish { Fin }]
      [0.55 pigment { rgb <0.3, 0.7, 0.3> } finish { Fin }]
      [0.75 pigment { rgb <0.9, 0.9, 1> } finish { Fin phong 0.6 }]
    }
  }
}
// Bottom right: bumps under a slope pigment of the same layer, and a lower layer that
// still sees those bumps.
sphere { <2.3, -0.9, 0>, 0.85 finish { Fin }
  texture { pigment { slope y color_map { [0 rgb <0.3, 0, 0>] [1 rgb <1, 0.9, 0.5>] } } }
  texture { normal { bumps 0.9 scale 0.15 }
    pigment { slope { <-1, 1, 0> } color_map { [0.4 rgbt <0, 0, 0.6, 0>] [0.6 rgbt <1, 1, 1, 0.6>] } } }
}
plane { y, -1.9 pigment { slope { z, 0.4, 0.6 } color_map { [0 rgb 0.2] [1 rgb 0.8] } } finish { Fin } }
