// bump_map: the slope of an image's grey or palette index under three texels, with
// bump_size (inside and after the block), interpolate, once, map_type, use_index and
// use_colour, gamma, turbulence and transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <1, 1, 1> }
camera { location <0,0,-3.2> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <-500,200,-1000> rgb 0.4 }
#declare Fin = finish { phong 0.6 specular 0.3 }
// A grey image, planar, nearest texels.
box { <-1.65,0.1,0>, <-0.55,1.23,0.1> pigment { rgb <0.9,0.8,0.6> } finish { Fin }
  normal { bump_map { png "bump-grey.png" bump_size 3 } scale 1.1 translate <-1.65,0.1,0> }
}
// A colour image by its grey, bilinear, amount after the block, rotated.
box { <-0.55,0.1,0>, <0.55,1.23,0.1> pigment { rgb <0.6,0.8,0.9> } finish { Fin }
  normal { bump_map { png "bump-tiles.png" interpolate 2 use_colour }, 1.5 scale 0.55 rotate z*20 }
}
// A palette image by its indices, normalised-distance interpolation.
box { <0.55,0.1,0>, <1.65,1.23,0.1> pigment { rgb <0.9,0.6,0.6> } finish { Fin }
  normal { bump_map { png "bump-palette.png" use_index bump_size 0.2 interpolate 4 } scale 1.1 translate <0.55,0.1,0> }
}
// Spherical map_type with once and a file gamma.
sphere { <-1.1,-0.65,0>, 0.5 pigment { rgb <0.7,0.9,0.6> } finish { Fin }
  normal { bump_map { png "bump-grey.png" gamma 2.2 map_type 1 once bump_size 4 } rotate y*30 }
}
// The palette image by its colours, cylindrical, with turbulence.
sphere { <0,-0.65,0>, 0.5 pigment { rgb <0.8,0.7,0.9> } finish { Fin }
  normal { bump_map { png "bump-palette.png" map_type 2 bump_size 2 } turbulence 0.2 scale <1, 0.5, 1> }
}
// once on a planar map: no bumps outside the image.
sphere { <1.1,-0.65,0>, 0.5 pigment { rgb <0.9,0.9,0.6> } finish { Fin }
  normal { bump_map { png "bump-grey.png" once interpolate 2 bump_size 5 } scale 0.6 translate <0.8,-0.9,0> }
}
