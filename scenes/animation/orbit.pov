// An animation driven by `clock`: a moon orbits a striped planet once as the clock
// runs from 0 to 1, and the planet turns a quarter turn. Rendered frame by frame with
// orbit.ini (cyclic: four frames at clock 0, 0.25, 0.5 and 0.75), or one frame with +K.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -8> look_at <0, 0, 0> angle 40 }
light_source { <-6, 8, -5> rgb 1 }
background { rgb <0.02, 0.03, 0.08> }

// clock_on is 1 whenever a clock is given (+K or an animation frame).
#declare Spin = clock_on * clock * 90;

sphere {
  0, 1.5
  pigment { gradient y color_map { [0.5 rgb <0.9, 0.6, 0.3>] [0.5 rgb <0.6, 0.3, 0.2>] } scale 0.4 }
  finish { phong 0.4 }
  rotate <0, Spin, 20>
}

sphere {
  <3, 0, 0>, 0.4
  pigment { rgb <0.7, 0.75, 0.8> }
  rotate <0, -360 * clock, 0>
  rotate <15, 0, 0>
}

plane { y, -2 pigment { checker rgb 0.3 rgb 0.5 scale 2 } }
