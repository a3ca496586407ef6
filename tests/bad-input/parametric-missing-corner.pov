#version 3.7;
global_settings { assumed_gamma 1 }
parametric {
  function { u } function { v } function { 0 }
  <0, 0>
  pigment { rgb 1 }
}
