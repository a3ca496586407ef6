// No camera at all: POV-Ray's default camera sits at the origin looking along
// +z with right <1.33, 0, 0> and up <0, 1, 0>, whatever the image size. On a
// square image the balls therefore look squeezed horizontally. Legacy mode
// (no #version), with a tinted ambient light.

global_settings { ambient_light rgb <0.5, 0.7, 1> }

background { color rgb <0.1, 0.1, 0.1> }

light_source { <-5, 10, -5> color rgb <1, 1, 1> }

/* three balls in a line, 5 units in front of the camera */
sphere { <-1.6, 0, 5>, 0.7 pigment { rgb <1, 0.4, 0.2> } finish { ambient 0.3 } }
sphere { <0, 0, 5>, 0.7 pigment { rgb <0.3, 1, 0.4> } finish { ambient 0.3 diffuse 0.5 } }
sphere { <1.6, 0, 5>, 0.7 pigment { rgb <0.3, 0.5, 1> } finish { ambient 0.3 phong 0.8 } }
// a flat disc-like ellipsoid below them, seen nearly edge-on
sphere { 0, 1 scale <2.5, 0.1, 1> translate <0, -1.3, 6> pigment { color rgb (0.5 + 0.25) } }
