// Isosurfaces: container boxes (closed and open) and a container sphere, threshold,
// max_gradient, transforms, and several roots per ray inside a CSG difference.
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 4, -9> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <8, 6, -3> color rgb 0.35 }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.55 scale 0.75 } }

#declare F_Blob = function { x*x + y*y + z*z - 1.2 }

// A sphere-like function cut by its closed box: flat caps where the box is inside.
isosurface {
  function { F_Blob(x, y, z) }
  contained_by { box { -0.9, 0.9 } }
  pigment { color rgb <0.9, 0.3, 0.2> }
  translate <-3.2, 0, 1.5>
}

// The same, open: the cut shows the inside.
isosurface {
  function { x*x + y*y + z*z - 1.2 }
  contained_by { box { <-0.9, -0.9, -0.9>, <0.9, 0.9, 0.9> } }
  open
  pigment { color rgb <0.2, 0.8, 0.3> }
  rotate <0, 35, 0>
  translate <-1.1, 0, 1.5>
}

// A wavy sheet.
isosurface {
  function { y - 0.2*sin(x*4) * cos(z*3) }
  contained_by { box { <-1, -0.5, -1>, <1, 0.5, 1> } }
  max_gradient 2
  pigment { color rgb <0.3, 0.5, 0.95> }
  translate <1.2, 0, 1.5>
}

// A torus-like function in a container sphere, with a threshold.
isosurface {
  function { sqrt(pow(sqrt(x*x + z*z) - 0.7, 2) + y*y) }
  threshold 0.25
  contained_by { sphere { 0, 1.05 } }
  accuracy 0.0005
  pigment { color rgb <0.95, 0.8, 0.2> }
  rotate <60, 0, 20>
  translate <3.3, 0.1, 1.5>
}

// A box with a rounded cut-away, scaled non-uniformly.
isosurface {
  function { max(abs(x), abs(y), abs(z)) - 0.8 + 0.15*sin(y*9) }
  contained_by { box { -1, 1 } }
  max_gradient 2.5
  pigment { color rgb <0.7, 0.4, 0.9> }
  scale <1, 0.7, 0.8>
  translate <-2.3, -0.2, -1.5>
}

// Two roots per ray inside a difference.
difference {
  isosurface {
    function { x*x + y*y + z*z - 0.64 }
    contained_by { box { -1, 1 } }
    max_trace 2
  }
  box { <-1, 0.2, -1>, <0, 1, 0> }
  pigment { color rgb <0.2, 0.8, 0.8> }
  translate <0, -0.1, -1.5>
}

// All roots, a hollow shell seen through a cut.
difference {
  isosurface {
    function { abs(x*x + y*y + z*z - 0.5) - 0.08 }
    contained_by { sphere { 0, 1 } }
    all_intersections
    max_gradient 4
  }
  box { <-1, 0, -1>, <1, 1, 0> }
  pigment { color rgb <0.95, 0.55, 0.2> }
  translate <2.3, 0, -1.5>
}
