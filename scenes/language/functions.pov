// User functions: parameters, the default x, y, z, a function calling another, POV-Ray's
// internal functions (internal(61) is f_sphere, internal(76) f_noise3d, internal(70)
// f_torus), select, min, max, comparisons and logic; evaluated while the scene is read.
#version 3.7;
global_settings { assumed_gamma 1 }

#declare F_Sphere = function { internal(61) }
#declare F_Noise = function { internal(76) }
#declare F_Torus = function { internal(70) }
#declare Gain = 0.8;
#declare Wave = function(a, b) { sin(a * pi) * Gain + cos(b) * 0.2 }
#declare Step = function { select(x - 0.5, 0, 0.5, 1) }
#declare Blend = function(s) { min(max(s, 0), 1) * (s < 2 & s > -1) }
#declare Bump = function { Wave(x, y) + 0.1 * F_Noise(x * 3, y * 3, z * 3) }

camera { location <0, 1.2, -7> look_at <0, 0.4, 0> }
light_source { <-5, 8, -6> rgb 1 }

#for (I, 0, 8)
  #local X = (I - 4) * 0.8;
  #local R = 0.15 + 0.2 * Blend(Bump(I / 8, 0.3, 0.1));
  #local H = 0.5 - F_Sphere(X, 0, 0, 1) * 0.1;
  sphere {
    <X, H, 0>, R
    pigment { rgb <Step(I / 8, 0, 0), F_Noise(I, 0.5, 0.25), 0.5 + 0.5 * Wave(I / 4, 0)> }
    finish { phong 0.5 }
  }
#end
sphere { <0, -0.6, 1.5>, 0.4 + F_Torus(2.5, 0, 0, 2, 0.5) pigment { rgb 0.8 } }
triangle { <-5, -1, -3>, <5, -1, -3>, <0, -1, 6> pigment { rgb <0.5, 0.6, 0.4> } }
