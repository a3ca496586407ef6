// Spline functions: `function { spline { … } }` read as vectors in the scene language
// (`Path(T)`, `Height(T).y`) and inside other functions (`Path(x).y` in a pattern), with
// natural, linear, quadratic and cubic splines of 2 to 5 components.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.2, -7> look_at <0, 0.4, 0> angle 52 }
light_source { <5, 10, -8> rgb 1 }
light_source { <-6, 4, -3> rgb 0.3 }
plane { y, -1 pigment { rgb 0.8 } }

#declare Path = function {
  spline { natural_spline
    -0.25, <-3, 0, 1>
    0, <-2, 0, 0>
    0.5, <0, 1.5, 0.5>
    1, <2, 0, 0>
    1.25, <3, -0.5, 1>
  }
}
#declare Height = function { spline { linear_spline 0, <0, 0> 1, <1, 0.8> 2, <2, 0.2> } }
#declare Tint = function {
  spline { quadratic_spline
    0, <1, 0.2, 0.1, 0, 0.5>
    0.5, <0.2, 1, 0.3, 0, 0.1>
    1, <0.1, 0.3, 1, 0, 0.9>
  }
}
#declare Wave = function { spline { cubic_spline -1, <0, 0, 0> 0, <0, 0, 0> 1, <1, 1, 1> 2, <2, 0, 0> 3, <3, 0, 0> } }

#for (I, 0, 20)
  #declare T = I / 20;
  #declare C = Tint(T);
  sphere { Path(T), 0.12 + 0.1 * Height(T * 2).y
    pigment { rgb <C.x, C.y, C.z> }
    finish { phong C.t }
  }
#end

// The spline read inside other functions: one evaluated while parsing, one shaping an
// isosurface.
#declare Lift = function(a) { Path(a).y * 0.4 + Height(a * 2).y * 0.2 }
#for (I, 0, 6)
  sphere { <-1.5 + I * 0.5, -0.8 + Lift(I / 6), -2.2>, 0.18 pigment { rgb <0.9, 0.8, 0.3> } }
#end
isosurface {
  function { y - Wave(x * 1.5 + 1.5).y * 0.5 }
  contained_by { box { <-1, -1, -0.4>, <1, 1, 0.4> } }
  max_gradient 4
  translate <-2.2, -0.3, -1>
  pigment { rgb <0.9, 0.3, 0.3> }
}
