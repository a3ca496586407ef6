// spline { } of every kind (linear, quadratic, cubic, natural), a spline copied and
// retyped, evaluation with another kind (S(t, natural_spline)), float and vector points,
// points given out of order.
#version 3.7;
global_settings { assumed_gamma 1 }

#declare Path = spline {
  cubic_spline
  -1, <-3, 0, 0>
   0, <-2, 0.5, 0>
   2, <2, 1.5, 0>     // out of order: points are sorted by their parameter
   1, <0, -0.5, 0>
   3, <3, 0, 0>
}
#declare Straight = spline { Path linear_spline }
#declare Bend = spline { quadratic_spline 0, <-3, -1.2, 0>, 1, <0, 0.2, 0>, 2, <3, -1.2, 0> }
#declare Size = spline { natural_spline 0, 0.08, 0.5, 0.2, 1, 0.1, 1.5, 0.16, 2, 0.06 }

camera { location <0, 0.5, -8> look_at <0, 0, 0> angle 50 }
light_source { <-5, 8, -6> rgb 1 }

#for (I, 0, 40)
  #local T = I / 20;
  sphere { Path(T), Size(T).x pigment { rgb <1, 0.4, 0.2> } }
  sphere { Straight(T) - 1.4 * y, 0.07 pigment { rgb <0.3, 0.6, 1> } }
  sphere { Path(T, natural_spline) + 1.2 * y, 0.06 pigment { rgb <0.4, 0.9, 0.4> } }
  sphere { Bend(T) - 0.6 * y, 0.05 pigment { rgb 0.9 } }
#end
