// tiling as a normal and as a texture pattern: hexagons (2) bumped into a floor, the
// octagons and squares (7) as a normal with a slope map on a sphere, and the hexagons
// and triangles (9) as a texture pattern choosing between a shiny and a matt texture;
// a Penrose tiling (26) as a normal with a wave form.

camera { location <0, 3, -4.5> look_at <0, 0.2, 0> }
light_source { <-3, 6, -5> rgb 1 }
light_source { <4, 3, -2> rgb 0.4 }
background { rgb <0.6, 0.7, 0.9> }

plane {
  y, 0
  pigment { rgb <0.8, 0.75, 0.6> }
  normal { tiling 2 bump_size 0.8 scale 0.35 }
  finish { specular 0.4 }
}

sphere {
  <-1.3, 0.8, 0>, 0.8
  pigment { rgb <0.7, 0.3, 0.2> }
  normal {
    tiling 7 0.6
    slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] }
    scale 0.2
  }
  finish { specular 0.6 roughness 0.02 }
}

sphere {
  <0.2, 0.7, 0.4>, 0.7
  texture {
    tiling 9
    texture_map {
      [0.33 pigment { rgb <0.2, 0.4, 0.9> } finish { specular 0.8 roughness 0.01 }]
      [0.34 pigment { rgb <0.95, 0.9, 0.7> } normal { bumps 0.3 scale 0.05 }]
      [0.67 pigment { rgb <0.9, 0.5, 0.1> }]
      [0.68 pigment { rgb <0.1, 0.1, 0.1> }]
    }
    scale 0.18
    rotate <-60, 0, 0>
  }
}

box {
  <1.2, 0, -1>, <2.4, 0.3, 0.6>
  pigment { rgb <0.85, 0.85, 0.8> }
  normal { tiling 26 1.5 sine_wave frequency 2 scale 0.4 }
}
