// function patterns: an expression with a colour map, x²+y²+z² (wrapped above 1), the
// gamma correction of a pigment function through an average of three function patterns
// (as woods.inc's 3.7 macros do), and a function as a normal.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
#declare Pig_fn = function { pigment { wood scale 0.1 } }
sphere { <-0.8,0.65,0>, 0.6 pigment { function { abs(sin(x*10)*cos(y*10)) } color_map { [0 rgb <0,0,0.4>] [1 rgb <1,1,0.5>] } } }
sphere { <0.8,0.65,0>, 0.6 pigment { function { x*x + y*y + z*z } scale 0.3 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { average pigment_map {
   [function { pow(Pig_fn(x,y,z).x, 2.2) } color_map { [0 rgb 0] [1 rgb <3,0,0>] }]
   [function { pow(Pig_fn(x,y,z).y, 2.2) } color_map { [0 rgb 0] [1 rgb <0,3,0>] }]
   [function { pow(Pig_fn(x,y,z).z, 2.2) } color_map { [0 rgb 0] [1 rgb <0,0,3>] }] } } }
sphere { <0.8,-0.65,0>, 0.6 pigment { rgb 1 } normal { function { sin(x*20) * 0.5 + 0.5 } 1 } }
