// Camera items: the perspective keyword, explicit direction, up and right
// vectors, a sky vector that tilts the horizon, and a narrow field of view set
// with angle, looking at a ring of balls from above. Language 3.7 with a
// working gamma of 2.2.
#version 3.7;

global_settings { assumed_gamma 2.2 ambient_light colour rgb <1, 0.95, 0.9> }

#declare CamPos = <5, 5, -10>;
#declare Target = <0, 0.3, 0>;
#declare Ring = 2.2;              // radius of the ring of balls
#declare Small = 0.45;

background { colour rgb <0.85, 0.9, 1> }

camera {
  perspective
  location CamPos
  direction 2*z
  up y
  right x*image_width/image_height
  sky <0.3, 1, 0>
  angle 42
  look_at Target
}

light_source { CamPos + <-2, 6, 0> color rgb <1, 1, 1> }

sphere { <0, -1000, 0>, 1000 pigment { color rgb <0.5, 0.6, 0.5> } }

// The centre ball, flattened, then stretched along x.
sphere { 0, 1
  scale <1.4, 0.7, 1>
  translate 0.7*y
  pigment { color rgb <1, 0.3, 0.2> }
  finish { phong 0.6 phong_size 25 }
}

// Eight balls around the centre, each placed by rotating a point on +x.
sphere { Ring*x, Small translate Small*y rotate y*0   pigment { rgb <1, 0.8, 0.1> } }
sphere { Ring*x, Small translate Small*y rotate y*45  pigment { rgb <0.2, 0.8, 0.2> } }
sphere { Ring*x, Small translate Small*y rotate y*90  pigment { rgb <0.1, 0.5, 1> } }
sphere { Ring*x, Small translate Small*y rotate y*135 pigment { rgb <0.7, 0.2, 0.9> } }
sphere { Ring*x, Small translate Small*y rotate y*180 pigment { rgb <1, 0.5, 0.7> } }
sphere { Ring*x, Small translate Small*y rotate y*225 pigment { rgb <0.9, 0.9, 0.9> } }
sphere { Ring*x, Small translate Small*y rotate y*270 pigment { rgb <0.2, 0.2, 0.2> } }
sphere { Ring*x, Small translate Small*y rotate y*315 pigment { rgb <0, 0.8, 0.8> } }
