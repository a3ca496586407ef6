// Filter and transmit of single palette entries: `filter N, F` and `transmit N, T` on a
// palette GIF (the world map) and a palette PNG, with `filter all` / `transmit all`
// before them (which they override) and after them (which override them).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0.5, -4.5> look_at <0, 0.3, 0> angle 55 }
light_source { <-3, 6, -6> color rgb 1 }
plane { y, -1 pigment { checker color rgb <0.9, 0.3, 0.2> color rgb 0.9 scale 0.5 } }
plane { z, 3 pigment { gradient x color_map { [0 rgb <0.2, 0.4, 0.9>] [1 rgb <0.9, 0.9, 0.2>] } scale 0.7 } }

box { <-2.6, -0.8, 0>, <-0.2, 1.4, 0.05>
  pigment {
    image_map { gif "planisphere.gif" transmit all 0.3 transmit 1, 0.9 filter 2, 0.8 filter 0, 0.6 }
    scale <2.4, 2.2, 1> translate <-2.6, -0.8, 0>
  }
  finish { diffuse 0.8 }
}
box { <0.2, -0.8, 0>, <2.6, 1.4, 0.05>
  pigment {
    image_map { png "palette8.png" filter 3, 0.9 transmit 5, 1 filter all 0.2 transmit 2, 0.7 }
    scale <2.4, 2.2, 1> translate <0.2, -0.8, 0>
  }
  finish { diffuse 0.8 }
}
