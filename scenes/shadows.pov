// Shadows: five balls resting on (or floating above) a huge floor sphere.
// Two coloured point lights make each ball cast a reddish and a bluish shadow,
// and the stacked balls shade one another. Language 3.7 with a linear working
// gamma, so the written image goes through the sRGB transfer curve; the
// background uses rgbt, which 3.7 pre-multiplies onto black.
#version 3.7;

global_settings { assumed_gamma 1.0 ambient_light rgb <0.6, 0.6, 0.7> }

background { color rgbt <0.55, 0.7, 0.9, 0.25> }

camera {
  perspective
  location <0, 6, -14>/2
  look_at <0, 0.6, 0>
  right x*image_width/image_height
}

light_source { <-6, 8, -4> color rgb <1, 0.55, 0.5> }    // warm key light
light_source { <5, 6, -6> colour rgb <0.45, 0.55, 1> }   // cool fill light

/* The floor: a sphere of radius 1000 whose top is the plane y = 0. */
sphere {
  <0, -1000, 0>, 1000
  texture {
    pigment { color rgb <0.9, 0.9, 0.85> }
    finish { ambient 0.1 diffuse 0.8 }
  }
}

// A big ball with a smaller one balanced on top of it.
sphere { <0, 1, 0>, 1
  texture { pigment { color rgb <0.9, 0.9, 0.9> } finish { diffuse 0.7 phong 0.5 } }
}
sphere { <0, 2.5, 0>, 0.5
  texture { pigment { color rgb <0.3, 0.9, 0.4> } finish { diffuse 0.7 phong 0.5 } }
}

// Two small balls near the big one, inside its shadows.
sphere { <-1.8, 0.6, -0.5>, 0.6
  pigment { color rgb <1, 0.85, 0.3> }
  finish { diffuse 0.7 specular 0.4 roughness 0.02 }
}
sphere { <1.6, 0.4, -1.2>, 0.4
  pigment { color rgb <0.8, 0.4, 1> }
  finish { diffuse 0.7 }
}

// A ball floating in the air: its shadow falls on the floor away from it.
sphere { <1.3, 1.8, 1.2>, 0.35
  pigment { color rgb <1, 1, 1> }
}
