// The shared set of the camera scenes: a checkered floor, a ring of coloured spheres and
// boxes round the origin, a tall column on the -z side, a striped sphere and a sky of two
// colours (a shell round everything), so that every direction shows something.
global_settings { assumed_gamma 1 }

light_source { <-6, 10, -8> color rgb 1 }
light_source { <7, 5, 6> color rgb <0.35, 0.35, 0.4> }

plane { y, 0
  pigment { checker color rgb 0.85 color rgb 0.35 scale 0.75 }
  finish { diffuse 0.8 ambient 0.12 } }

// The sky is a shell, so that no camera is inside it.
difference {
  sphere { 0, 60 }
  sphere { 0, 59 }
  pigment { gradient y color_map { [0 color rgb <0.9, 0.8, 0.6>] [0.3 color rgb <0.3, 0.5, 0.9>] } scale 60 }
  finish { ambient 1 diffuse 0 } }

#declare Ring = 8;
#declare I = 0;
#while (I < Ring)
  #declare A = I * 360 / Ring;
  #if (mod(I, 2) = 0)
    sphere { <0, 0.7, 0>, 0.7
      pigment { color rgb <0.5 + 0.5 * sin(radians(A)), 0.5 + 0.5 * cos(radians(A)), 0.4> }
      finish { ambient 0.1 diffuse 0.75 phong 0.6 phong_size 40 }
      translate <3.2, 0, 0> rotate <0, A, 0> }
  #else
    box { <-0.5, 0, -0.5>, <0.5, 1.2, 0.5>
      pigment { color rgb <0.4, 0.5 + 0.4 * sin(radians(A)), 0.5 + 0.4 * cos(radians(A))> }
      finish { ambient 0.1 diffuse 0.8 }
      rotate <0, 30, 0> translate <3.2, 0, 0> rotate <0, A, 0> }
  #end
  #declare I = I + 1;
#end

cylinder { <0, 0, -7>, <0, 4, -7>, 0.4
  pigment { gradient y color_map { [0 color rgb <0.9, 0.2, 0.2>] [0.5 color rgb <0.9, 0.9, 0.2>] [1 color rgb <0.9, 0.2, 0.2>] } }
  finish { ambient 0.1 diffuse 0.8 } }

sphere { <0, 1, 0>, 1
  pigment { radial frequency 12 color_map { [0.5 color rgb <0.95, 0.95, 0.9>] [0.5 color rgb <0.2, 0.3, 0.6>] } }
  finish { ambient 0.1 diffuse 0.8 phong 0.8 phong_size 80 } }

torus { 0.8, 0.15 pigment { color rgb <1, 0.6, 0.1> } finish { ambient 0.1 diffuse 0.8 }
  rotate <90, 0, 0> translate <0, 1, 5> }
