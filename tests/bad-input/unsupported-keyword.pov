#version 3.7;
global_settings { assumed_gamma 1 }
media { absorption rgb 0.1 }
