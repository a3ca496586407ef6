// aoi: the angle between the surface normal and the ray, in a pigment (also seen in a
// mirror, by the reflected ray), in a texture_map, with a bumpy normal before it and on
// the shadow ray of a filtering object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.3, 0.3, 0.35> }
camera { location <0, 1.5, -6> look_at <0, 0.2, 0> angle 50 }
light_source { <20, 40, -30> rgb 1 }
#declare Fin = finish { diffuse 0.6 ambient 0.25 }
sphere { <-2.2, 0.9, 0>, 0.9 finish { Fin }
  pigment { aoi color_map { [0.5 rgb <1, 0.2, 0.1>] [0.75 rgb <0.2, 0.2, 1>] [1 rgb 1] } }
}
sphere { <0, 0.9, 0>, 0.9
  texture { aoi
    texture_map {
      [0.6 pigment { rgb <0.1, 0.5, 0.1> } finish { Fin }]
      [0.8 pigment { rgb <1, 0.8, 0.2> } finish { Fin phong 0.5 }]
      [0.95 pigment { rgb <0.8, 0.1, 0.6> } finish { Fin }]
    }
  }
}
sphere { <2.2, 0.9, 0>, 0.9 finish { Fin }
  normal { bumps 0.6 scale 0.2 }
  pigment { aoi poly_wave 3 color_map { [0 rgb 0] [1 rgb <0.4, 1, 1>] } }
}
// A mirror seen at a slant, reflecting a sphere whose aoi follows the reflected rays.
box { <-3.5, -1, 1.6>, <3.5, 1.8, 1.7> rotate y * 20 finish { reflection 0.6 ambient 0 diffuse 0.3 } pigment { rgb 0.6 } }
// A filtering sphere whose transparency depends on aoi: its shadow follows the shadow rays.
sphere { <0, -0.6, -1.2>, 0.5 finish { Fin }
  pigment { aoi color_map { [0.5 rgbf <1, 0.3, 0.3, 0.9>] [1 rgbf <0.3, 0.3, 1, 0.2>] } }
}
plane { y, -1.1 pigment { checker rgb 0.8 rgb 0.5 } finish { Fin } }
