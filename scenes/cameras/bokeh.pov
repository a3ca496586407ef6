// Focal blur through a shaped lens: `bokeh { pigment { … } }` reads a pigment on the
// aperture's unit square and draws the lens samples where it is bright, here the five
// arms of a `radial` pattern. Small bright balls far behind the focal point show the
// lens's shape.
#version 3.7;
global_settings { assumed_gamma 1 }
camera {
  location <0, 1.5, -7>
  look_at <0, 1, 0>
  right x * image_width / image_height
  angle 50
  aperture 0.8
  blur_samples 40
  focal_point <0, 1, -1>
  bokeh {
    pigment {
      radial frequency 5
      color_map { [0 rgb 0] [0.3 rgb 0] [0.5 rgb 1] [0.7 rgb 0] [1 rgb 0] }
      translate <0.5, 0, 0.5>
      rotate -90 * x
      translate <0, 0.5, 0>
    }
  }
}
light_source { <-5, 8, -9> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.7 color rgb 0.3 } }
sphere { <0, 1, -1>, 0.5 pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.5 } }
#declare I = 0;
#while (I < 7)
  sphere { <-4.5 + I * 1.5, 1.2 + mod(I, 2) * 0.8, 8>, 0.12
    pigment { rgb 1 } finish { emission 3 diffuse 0 } }
  #declare I = I + 1;
#end
