// density_file df3: 8-, 16- and 32-bit voxel files as pigment and normal patterns, with
// no, trilinear and tricubic interpolation; zero outside the unit cube.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <1, 1, 1> }
camera { location <0,0,-3.2> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <-500,200,-1000> rgb 0.4 }
#declare Fin = finish { phong 0.4 }
#declare Map = color_map { [0 rgb <0.1,0.1,0.4>] [0.4 rgb <0.9,0.3,0.1>] [0.8 rgb <1,1,0.6>] [1 rgb 1] }
#macro Slab(X, Y) box { <-0.5,-0.5,-0.5>, <0.5,0.5,0.5> scale <1,1,0.1> translate <X,Y,0> } #end
object { Slab(-1.1, 0.6) finish { Fin } pigment { density_file df3 "blob8.df3" color_map { Map } translate -0.5 scale <1,1,0.1> translate <-1.1,0.6,0> } }
object { Slab(0, 0.6) finish { Fin } pigment { density_file df3 "blob8.df3" interpolate 1 color_map { Map } translate -0.5 scale <1,1,0.1> translate <0,0.6,0> } }
object { Slab(1.1, 0.6) finish { Fin } pigment { density_file df3 "blob8.df3" interpolate 2 color_map { Map } translate -0.5 scale <1,1,0.1> translate <1.1,0.6,0> } }
object { Slab(-1.1, -0.6) finish { Fin } pigment { density_file df3 "rings16.df3" interpolate 1 color_map { Map } translate -0.5 rotate z*20 translate <-1.1,-0.6,0> } }
sphere { <0,-0.6,0>, 0.5 finish { Fin } pigment { rgb <0.9,0.85,0.7> }
  normal { density_file df3 "rings16.df3", 1.5 interpolate 2 translate -0.5 translate <0,-0.6,0> } }
sphere { <1.1,-0.6,0>, 0.5 finish { Fin } pigment { density_file df3 "cube32.df3" interpolate 12 color_map { Map } translate -0.5 scale 0.8 translate <1.1,-0.6,0> } }
