// Lecture sphere series: a red sphere lit by two white lights, shaded with a
// Phong highlight of full strength whose tightness is phong_size 50.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb <1,1,1> }
sphere { <0,0,0>, 1 texture { pigment { color rgb <1, 0.2, 0.2> } finish { phong 1 phong_size 50 } } }
