#version 3.7;
global_settings { assumed_gamma 1 }
text { ttf "/no/such/folder/missing.ttf" "povrs" 1, 0 pigment { rgb 1 } }
