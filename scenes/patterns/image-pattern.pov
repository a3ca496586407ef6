// image_pattern: an image's grey (or alpha) as a pattern value, read without gamma
// handling, in a pigment with a colour map, a pigment_map and a normal; with
// interpolate, once, map_type, use_alpha, use_index (which POV-Ray reads as the grey)
// and gamma.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <1, 1, 1> }
camera { location <0,0,-3.2> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <-500,200,-1000> rgb 0.4 }
#declare Fin = finish { phong 0.4 }
box { <-1.65,0.1,0>, <-0.55,1.23,0.1> finish { Fin }
  pigment { image_pattern { png "rings.png" } color_map { [0 rgb <0.1,0.1,0.5>] [0.5 rgb <0.9,0.4,0.1>] [1 rgb 1] }
    scale 1.1 translate <-1.65,0.1,0> }
}
box { <-0.55,0.1,0>, <0.55,1.23,0.1> finish { Fin }
  pigment { image_pattern { png "tiles.png" interpolate 2 } color_map { [0 rgb 0] [1 rgb <1,0.8,0.2>] }
    frequency 2 scale 0.55 rotate z*15 }
}
box { <0.55,0.1,0>, <1.65,1.23,0.1> finish { Fin }
  pigment { image_pattern { png "tiles-alpha.png" use_alpha interpolate 4 }
    pigment_map { [0 rgb <0.2,0.6,0.2>] [1 checker rgb 1 rgb <0.8,0.2,0.2> scale 0.1] }
    scale 1.1 translate <0.55,0.1,0> }
}
sphere { <-1.1,-0.65,0>, 0.5 finish { Fin } pigment { rgb <0.9,0.8,0.6> }
  normal { image_pattern { png "rings.png" map_type 1 interpolate 2 } 1.5 }
}
sphere { <0,-0.65,0>, 0.5 finish { Fin }
  pigment { image_pattern { png "tiles.png" gamma 2.2 map_type 2 use_index } color_map { [0 rgb <0.2,0,0.4>] [1 rgb <0.4,1,0.8>] } turbulence 0.1 }
}
sphere { <1.1,-0.65,0>, 0.5 finish { Fin }
  pigment { image_pattern { png "rings.png" once } color_map { [0 rgb <0.6,0.6,0.9>] [1 rgb <0.9,0.9,0.3>] } scale 0.6 translate <0.8,-0.9,0> }
}
