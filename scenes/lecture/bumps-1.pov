// Lecture bump-mapping series: the red sphere of the Phong series (phong 1,
// phong_size 5) with its normal perturbed by POV-Ray's bumps noise,
// amount 1 at scale 0.05.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb <1,1,1> }
sphere { <0,0,0>, 1 texture { pigment { color rgb <1, 0.2, 0.2> } normal { bumps 1 scale 0.05 } finish { phong 1 phong_size 5 } } }
