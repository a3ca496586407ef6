// Lecture sphere series: the same red sphere and two white lights, this time
// with a Blinn-style specular highlight of full strength and roughness 0.5.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb <1,1,1> }
sphere { <0,0,0>, 1 texture { pigment { color rgb <1, 0.2, 0.2> } finish { specular 1 roughness 0.5 } } }
