// normal { bumps } directly in the object, with a non-uniform scale and turbulence, and the default amount on the second sphere

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-1.1,0,0>, 1 pigment { rgb <0.9,0.4,0.3> } normal { bumps 0.6 turbulence 0.4 scale <0.3,0.1,0.2> } finish { phong 0.7 } }
sphere { <1.1,0,0>, 1 pigment { rgb <0.9,0.4,0.3> } normal { bumps scale 0.15 } finish { specular 0.6 roughness 0.05 } }
