// `gamma` after an image_map's file name overrides how the file is decoded: a power law
// (2.2, 1.0, 1.5) or sRGB, in a 3.7 scene with a linear working space.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <1, 1, 1> }
camera { location <0,0,-3.6> look_at <0,0,0> }
light_source { <0,0,-1000> rgb 1 }
#macro Tile(G, X, Y)
  box { <0,0,0>, <1,1,0.1>
    pigment { image_map { png "tiles.png" gamma G interpolate 2 } }
    finish { ambient 0.2 diffuse 0.8 }
    scale 0.93 translate <X, Y, 0> }
#end
Tile(2.2, -2, 0.5)
Tile(1.0, -1, 0.5)
Tile(1.5, 0, 0.5)
box { <0,0,0>, <1,1,0.1> pigment { image_map { png "tiles.png" gamma srgb interpolate 2 } } finish { ambient 0.2 diffuse 0.8 } scale 0.93 translate <1,0.5,0> }
box { <0,0,0>, <1,1,0.1> pigment { image_map { png "tiles.png" gamma 1.8 } } finish { ambient 0.2 diffuse 0.8 } scale 0.93 translate <-2,-0.5,0> }
box { <0,0,0>, <1,1,0.1> pigment { image_map { gif "planisphere.gif" gamma 2.0 interpolate 4 } } finish { ambient 0.2 diffuse 0.8 } scale <1.93,0.93,1> translate <-1,-0.5,0> }
box { <0,0,0>, <1,1,0.1> pigment { image_map { png "tiles.png" } } finish { ambient 0.2 diffuse 0.8 } scale 0.93 translate <1,-0.5,0> }
