// Light-transport benchmark: mirrored and glass balls on a checkered floor between two
// mirrors, lit by a 5 × 5 area light (adaptive, not jittered, so both renderers trace
// the same rays). Reflection, refraction with total internal reflection, filtered
// shadows and soft shadows in one scene.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 }

camera { location <0, 3.2, -9> look_at <0, 0.9, 0> angle 55 }
light_source {
  <-4, 9, -5> color rgb 1
  area_light <3, 0, 0>, <0, 0, 3>, 5, 5
  adaptive 1
}
light_source { <6, 5, -7> color rgb 0.25 shadowless }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.8, 0.85, 1>] [1 rgb <0.3, 0.45, 0.8>] } } }

plane { y, 0
  pigment { checker color rgb 0.9 color rgb 0.25 scale 0.8 }
  finish { reflection 0.15 }
}
// Two facing mirrors behind and beside the balls.
box { <-7, 0, 4>, <7, 5, 4.2> pigment { rgb 0.1 } finish { reflection 0.85 } }
box { <6, 0, -6>, <6.2, 5, 4> pigment { rgb 0.1 } finish { reflection 0.85 } }

#declare Glass = material {
  texture { pigment { rgbf <0.95, 0.98, 1, 0.9> } finish { phong 0.8 phong_size 120 reflection 0.08 } }
  interior { ior 1.5 }
}
#declare Chrome = texture { pigment { rgb 0.7 } finish { reflection 0.75 phong 0.6 } }

#declare I = 0;
#while (I < 4)
  #declare J = 0;
  #while (J < 3)
    #declare P = <-3 + I * 2, 0.6, -1.5 + J * 2>;
    #if (mod(I + J, 2) = 0)
      sphere { P, 0.6 material { Glass } }
    #else
      sphere { P, 0.6 texture { Chrome } }
    #end
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
// A glass slab with a hollow cylinder through it.
difference {
  box { <-1.2, 0, -3.6>, <1.2, 1.4, -3.2> }
  cylinder { <0, 0.7, -4>, <0, 0.7, -3>, 0.45 }
  material { Glass }
}
