// Height fields from the images in hf/ (made by hf/make_images.py): an 8-bit grey PNG
// flat-shaded, a 16-bit grey PNG smooth with a water level, a palette PNG (heights by
// index) and a PGM, rotated; the camera sits low for grazing rays across the terrain.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 1.1, -5>
  look_at <0, 0.4, 0>
  right x*image_width/image_height
}
light_source { <-5, 10, -7> color rgb 1 }
light_source { <6, 4, -6> color rgb <0.3, 0.35, 0.4> }

plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.5 scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.12 diffuse 0.75 phong 0.4 phong_size 20 };

height_field { png "hf/grey8.png"
  pigment { color rgb <0.9, 0.5, 0.3> } finish { F }
  translate <-0.5, 0, -0.5> scale <2.2, 0.8, 1.6> translate <-1.6, 0, 1.2> }

height_field { "hf/grey16.png" smooth water_level 0.35
  pigment { color rgb <0.4, 0.7, 0.4> } finish { F }
  translate <-0.5, 0, -0.5> scale <2.4, 1.0, 2.0> rotate <0, 25, 0> translate <1.4, 0, 1.8> }

height_field { png "hf/palette.png" hierarchy off
  pigment { color rgb <0.4, 0.6, 0.9> } finish { F }
  translate <-0.5, 0, -0.5> scale <1.2, 1.6, 1.2> rotate <0, -30, 0> translate <-0.6, 0, -1.6> }

height_field { pgm "hf/bumps.pgm" smooth
  pigment { color rgb <0.9, 0.8, 0.4> } finish { F }
  translate <-0.5, 0, -0.5> rotate <-90, 0, 0> scale <1.2, 1.2, 0.3> rotate <0, -20, 0> translate <1.5, 0.8, -1.2> }
