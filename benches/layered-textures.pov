// Texture-heavy rendering: 48 balls and a floor, each with three layers of turbulent
// patterns (granite, marble, bozo, agate, wood) in filtering and transmitting colour
// maps, bump normals and a texture_map, lit by two lights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.3, 0.35, 0.45> }
camera { location <0, 7, -12> look_at <0, 0.5, 0> right x*image_width/image_height }
light_source { <-10, 15, -10> color rgb 1 }
light_source { <12, 8, -6> color rgb 0.4 }
#declare Base = texture {
  pigment { granite turbulence 0.6 octaves 6 color_map { [0 rgb <0.7, 0.6, 0.5>] [0.5 rgb <0.3, 0.25, 0.2>] [1 rgb <0.9, 0.85, 0.8>] } scale 0.8 }
  normal { bumps 0.3 scale 0.15 }
  finish { phong 0.4 }
}
#declare Veins = texture {
  pigment { marble turbulence 0.9 octaves 5 color_map { [0 rgbt <0.2, 0.1, 0.1, 0.2>] [0.4 rgbt 1] [0.8 rgbf <0.8, 0.3, 0.1, 0.5>] [1 rgbt 1] } scale 0.6 rotate <10, 20, 30> }
}
#declare Glaze = texture {
  pigment { bozo turbulence 0.4 color_map { [0.3 rgbt 1] [0.6 rgbf <0.2, 0.4, 0.9, 0.7>] [1 rgbt <1, 1, 1, 0.6>] } scale 0.3 }
  finish { specular 0.5 roughness 0.02 }
}
#declare Marked = texture {
  agate agate_turb 0.5
  texture_map {
    [0.3 Base]
    [0.5 pigment { wood turbulence 0.2 color_map { [0 rgb <0.6, 0.3, 0.1>] [1 rgb <0.9, 0.6, 0.3>] } scale 0.1 }]
    [0.8 Base pigment { rgb <0.5, 0.5, 0.55> }]
  }
  scale 0.7
}
plane { y, 0 texture { Base scale 2 } texture { Veins scale 3 } }
#for (i, 0, 7)
  #for (j, 0, 5)
    sphere { <(i - 3.5) * 1.4, 0.6, (j - 2.5) * 1.4>, 0.6
      #if (mod(i + j, 2) = 0)
        texture { Base rotate <i * 20, j * 30, 0> }
        texture { Veins translate <i, j, 0> }
        texture { Glaze }
      #else
        texture { Marked rotate <0, i * 40, j * 15> }
      #end
    }
  #end
#end
