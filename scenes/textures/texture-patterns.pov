// Patterned textures: a checker of two textures, a texture_map on a turbulent gradient
// whose entries have their own normals and finishes and move with the pattern, `tiles`,
// an `average` of textures, a hexagon of three textures one of which is glass (refracted
// and filtering the shadow), a map whose entry is itself patterned, and a layered
// texture as an entry.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.3, 0.35, 0.45> }
camera { location <0, 5, -9> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-6, 10, -7> color rgb 1 }
light_source { <5, 6, -3> color rgb <0.3, 0.3, 0.35> }

#declare Shiny = texture { pigment { rgb <0.8, 0.1, 0.1> } finish { phong 0.8 reflection 0.2 } }
#declare Dull = texture { pigment { rgb <0.9, 0.85, 0.6> } normal { bumps 0.4 scale 0.1 } }
#declare Veined = texture {
  gradient y turbulence 0.4
  texture_map {
    [0.3 Shiny]
    [0.5 pigment { rgb <0.1, 0.3, 0.8> } finish { specular 0.6 }]
    [0.7 Dull]
  }
  scale 0.7
}

plane { y, 0
  texture { checker texture { Dull } texture { pigment { rgb 0.2 } finish { reflection 0.3 } } scale 1.5 }
}
sphere { <-3, 1, 0>, 1 texture { Veined rotate z*30 } }
box { <-1.6, 0, -0.6>, <-0.4, 1.2, 0.6>
  texture {
    tiles {
      texture { pigment { rgb <0.2, 0.7, 0.3> } }
      texture { pigment { bozo color_map { [0.5 rgbt 1] [0.5 rgb <1, 1, 0>] } scale 0.1 } }
      tile2 texture { Shiny }
    }
    scale 0.3
  }
}
sphere { <0.5, 1, 0.5>, 1
  texture { average texture_map { [1 Shiny] [2 Dull] [1 pigment { rgb <0, 0.5, 1> }] } }
}
sphere { <2.8, 1, 0>, 1
  texture {
    hexagon
    texture { pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { reflection 0.1 } }
    texture { Veined }
    texture { pigment { marble turbulence 0.5 color_map { [0 rgb 0.1] [1 rgb 0.9] } scale 0.3 } }
    rotate x*90 scale 0.4
  }
  interior { ior 1.3 }
}
sphere { <-1.2, 0.5, -2.3>, 0.5
  texture {
    spherical
    texture_map {
      [0.2 Veined]
      [0.6 Dull pigment { rgb <0.5, 0.2, 0.7> } normal { dents 0.8 scale 0.05 }]
    }
    scale 0.5 translate <-1.2, 0.5, -2.3>
  }
}
#declare Glazed = texture { Dull } texture { pigment { radial frequency 8 color_map { [0.5 rgbt 1] [0.5 rgbt <0, 0, 1, 0.3>] } } }
sphere { <1.4, 0.5, -2.3>, 0.5
  texture { wood texture_map { [0 Glazed] [1 Shiny] } scale 0.2 rotate y*70 }
}
