// Height fields from a Fractint continuous-potential file (hf/crater.pot, made by
// hf/make_images.py): its 16-bit heights, a high and a low byte per point, give a crater
// whose low bytes carry the fine terraces. Flat-shaded on the left, smooth with a water
// level and turned on the right; the camera sits low for grazing rays across the rims.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 2.4, -4.2>
  look_at <0, 0.2, 0.2>
  right x*image_width/image_height
}
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 3, -5> color rgb <0.35, 0.3, 0.25> }

plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.45 scale 0.7 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.1 diffuse 0.75 phong 0.5 phong_size 30 };

height_field { pot "hf/crater.pot"
  pigment { gradient y color_map { [0 rgb <0.5, 0.35, 0.2>] [1 rgb <0.95, 0.85, 0.6>] } }
  finish { F }
  translate <-0.5, 0, -0.5> scale <2.2, 1.4, 1.7> translate <-1.2, 0, 0.6> }

height_field { pot "hf/crater.pot" smooth water_level 0.3
  pigment { color rgb <0.45, 0.7, 0.5> } finish { F }
  translate <-0.5, 0, -0.5> scale <1.8, 1.2, 1.5> rotate <0, -35, 0> translate <1.4, 0, -0.2> }
