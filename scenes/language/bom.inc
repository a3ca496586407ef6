// Included by bom.pov. POV-Ray 3.7.0.10 refuses a byte order mark at the start of an include file (povrs accepts one there too), so this file has none.
#declare Bom_Colour = rgb <0.2, 0.6, 0.9>;
