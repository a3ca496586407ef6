// crand: graininess drawn from the tracer's one random stream. A mirror ball and a
// glass ball make secondary rays draw numbers too, two lights draw two per hit, and a
// shadowed floor draws none where both lights are blocked.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.2, 0.25, 0.35> }
camera { location <0, 2.2, -6> look_at <0, 0.7, 0> right x*image_width/image_height }
light_source { <-5, 8, -5> color rgb 1 }
light_source { <6, 5, -3> color rgb <0.5, 0.45, 0.4> }
plane { y, 0
  pigment { checker rgb <0.8, 0.75, 0.7> rgb <0.3, 0.35, 0.4> }
  finish { crand 0.15 }
}
sphere { <-1.4, 1, 0.5>, 1
  pigment { rgb <0.9, 0.5, 0.2> }
  finish { crand 0.4 diffuse 0.8 phong 0.5 }
}
sphere { <1.3, 0.8, 0>, 0.8
  pigment { rgb 0.1 }
  finish { reflection 0.7 crand 0.2 }
}
sphere { <0.1, 0.45, -1.6>, 0.45
  pigment { rgbf <0.9, 1, 0.9, 0.8> }
  finish { crand 0.3 }
  interior { ior 1.4 }
}
box { <-3, 0, 2>, <3, 2.5, 2.2> pigment { rgb <0.4, 0.6, 0.9> } finish { crand 0.05 diffuse 0.7 } }
