// A CSG-heavy benchmark scene: 400 drilled and cut blocks (differences and
// intersections) standing on a plane.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 9, -16> look_at <0, 0, 2> angle 55 }
light_source { <-10, 20, -15> rgb 1 }
light_source { <12, 8, -10> rgb 0.3 }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.4 } }
#declare R = seed(11);
#for (I, 0, 19)
  #for (J, 0, 19)
    #declare C = <(I - 9.5) * 1.2, 0.5, (J - 9.5) * 1.2>;
    #if (mod(I + J, 2) = 0)
      difference {
        box { -0.45, 0.45 }
        sphere { 0, 0.58 }
        cylinder { <0, -1, 0>, <0, 1, 0>, 0.2 }
        rotate y * rand(R) * 90
        translate C
        pigment { rgb <0.4 + rand(R) * 0.6, 0.5, 0.3> }
        finish { phong 0.4 }
      }
    #else
      intersection {
        sphere { 0, 0.5 }
        cylinder { <0, -1, 0>, <0, 1, 0>, 0.38 }
        plane { <rand(R) - 0.5, 1, rand(R) - 0.5>, 0.2 }
        translate C
        pigment { rgb <0.3, 0.5, 0.4 + rand(R) * 0.6> }
        finish { phong 0.4 }
      }
    #end
  #end
#end
