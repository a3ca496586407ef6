// brick: the default colours and size, then a given brick_size and mortar, on two spheres.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,40>, 30 pigment { brick } finish { ambient 0.6 } }
sphere { <0,0,0>, 1 pigment { brick rgb 0.9, rgb <0.7,0.2,0.1> brick_size <0.5,0.2,0.3> mortar 0.03 } }
