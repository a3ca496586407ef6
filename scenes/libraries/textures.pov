// Every texture, pigment, normal, finish, material and interior that textures.inc
// declares, one ball each, in declaration order from the top left, row by row.
// Made by scenes/libraries/generate.py; the names are listed in README.md.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
#include "colors.inc"
#include "textures.inc"
background { rgb <0.35, 0.38, 0.45> }
camera { location <5.5, -4.0, -60.0> look_at <5.5, -4.0, 0> angle 11.421186 right x*image_width/image_height }
light_source { <-40, 60, -80> color rgb 1 }
light_source { <60, 20, -60> color rgb 0.35 shadowless }
// A checkered wall behind the balls, for what they reflect and let through.
plane { z, 1 pigment { checker rgb 0.25 rgb 0.45 scale 0.5 } }
sphere { <0, 0, 0>, 0.45 pigment { Jade } } // Jade
sphere { <1, 0, 0>, 0.45 pigment { Red_Marble } } // Red_Marble
sphere { <2, 0, 0>, 0.45 pigment { White_Marble } } // White_Marble
sphere { <3, 0, 0>, 0.45 pigment { Blood_Marble } } // Blood_Marble
sphere { <4, 0, 0>, 0.45 pigment { Blue_Agate } } // Blue_Agate
sphere { <5, 0, 0>, 0.45 pigment { Sapphire_Agate } } // Sapphire_Agate
sphere { <6, 0, 0>, 0.45 pigment { Brown_Agate } } // Brown_Agate
sphere { <7, 0, 0>, 0.45 pigment { Pink_Granite } } // Pink_Granite
sphere { <8, 0, 0>, 0.45 texture { PinkAlabaster } } // PinkAlabaster
sphere { <9, 0, 0>, 0.45 pigment { Blue_Sky } } // Blue_Sky
sphere { <10, 0, 0>, 0.45 pigment { Bright_Blue_Sky } } // Bright_Blue_Sky
sphere { <11, 0, 0>, 0.45 pigment { Blue_Sky2 } } // Blue_Sky2
sphere { <0, -1, 0>, 0.45 pigment { Blue_Sky3 } } // Blue_Sky3
sphere { <1, -1, 0>, 0.45 pigment { Blood_Sky } } // Blood_Sky
sphere { <2, -1, 0>, 0.45 pigment { Apocalypse } } // Apocalypse
sphere { <3, -1, 0>, 0.45 pigment { Clouds } } // Clouds
sphere { <4, -1, 0>, 0.45 pigment { FBM_Clouds } } // FBM_Clouds
sphere { <5, -1, 0>, 0.45 texture { Shadow_Clouds } } // Shadow_Clouds
sphere { <6, -1, 0>, 0.45 pigment { Cherry_Wood } } // Cherry_Wood
sphere { <7, -1, 0>, 0.45 pigment { Pine_Wood } } // Pine_Wood
sphere { <8, -1, 0>, 0.45 pigment { Dark_Wood } } // Dark_Wood
sphere { <9, -1, 0>, 0.45 pigment { Tan_Wood } } // Tan_Wood
sphere { <10, -1, 0>, 0.45 pigment { White_Wood } } // White_Wood
sphere { <11, -1, 0>, 0.45 pigment { Tom_Wood } } // Tom_Wood
sphere { <0, -2, 0>, 0.45 pigment { DMFWood1 } } // DMFWood1
sphere { <1, -2, 0>, 0.45 pigment { DMFWood2 } } // DMFWood2
sphere { <2, -2, 0>, 0.45 pigment { DMFWood3 } } // DMFWood3
sphere { <3, -2, 0>, 0.45 pigment { DMFWood4 } } // DMFWood4
sphere { <4, -2, 0>, 0.45 pigment { DMFWood5 } } // DMFWood5
sphere { <5, -2, 0>, 0.45 texture { DMFWood6 } } // DMFWood6
sphere { <6, -2, 0>, 0.45 pigment { DMFLightOak } } // DMFLightOak
sphere { <7, -2, 0>, 0.45 pigment { DMFDarkOak } } // DMFDarkOak
sphere { <8, -2, 0>, 0.45 texture { EMBWood1 } } // EMBWood1
sphere { <9, -2, 0>, 0.45 texture { Yellow_Pine } } // Yellow_Pine
sphere { <10, -2, 0>, 0.45 texture { Rosewood } } // Rosewood
sphere { <11, -2, 0>, 0.45 texture { Sandalwood } } // Sandalwood
sphere { <0, -3, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { Glass_Finish } } // Glass_Finish
sphere { <1, -3, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { Glass_Interior } } // Glass_Interior
sphere { <2, -3, 0>, 0.45 texture { Glass } } // Glass
sphere { <3, -3, 0>, 0.45 material { M_Glass } } // M_Glass
sphere { <4, -3, 0>, 0.45 texture { Glass2 } } // Glass2
sphere { <5, -3, 0>, 0.45 material { M_Glass2 } } // M_Glass2
sphere { <6, -3, 0>, 0.45 texture { Glass3 } } // Glass3
sphere { <7, -3, 0>, 0.45 material { M_Glass3 } } // M_Glass3
sphere { <8, -3, 0>, 0.45 texture { Green_Glass } } // Green_Glass
sphere { <9, -3, 0>, 0.45 material { M_Green_Glass } } // M_Green_Glass
sphere { <10, -3, 0>, 0.45 texture { NBglass } } // NBglass
sphere { <11, -3, 0>, 0.45 material { M_NB_Glass } } // M_NB_Glass
sphere { <0, -4, 0>, 0.45 texture { NBoldglass } } // NBoldglass
sphere { <1, -4, 0>, 0.45 material { M_NB_Old_Glass } } // M_NB_Old_Glass
sphere { <2, -4, 0>, 0.45 texture { NBwinebottle } } // NBwinebottle
sphere { <3, -4, 0>, 0.45 material { M_NB_Winebottle_Glass } } // M_NB_Winebottle_Glass
sphere { <4, -4, 0>, 0.45 texture { NBbeerbottle } } // NBbeerbottle
sphere { <5, -4, 0>, 0.45 material { M_NB_Beerbottle_Glass } } // M_NB_Beerbottle_Glass
sphere { <6, -4, 0>, 0.45 texture { Ruby_Glass } } // Ruby_Glass
sphere { <7, -4, 0>, 0.45 material { M_Ruby_Glass } } // M_Ruby_Glass
sphere { <8, -4, 0>, 0.45 texture { Dark_Green_Glass } } // Dark_Green_Glass
sphere { <9, -4, 0>, 0.45 material { M_Dark_Green_Glass } } // M_Dark_Green_Glass
sphere { <10, -4, 0>, 0.45 texture { Yellow_Glass } } // Yellow_Glass
sphere { <11, -4, 0>, 0.45 material { M_Yellow_Glass } } // M_Yellow_Glass
sphere { <0, -5, 0>, 0.45 texture { Orange_Glass } } // Orange_Glass
sphere { <1, -5, 0>, 0.45 material { M_Orange_Glass } } // M_Orange_Glass
sphere { <2, -5, 0>, 0.45 texture { Vicks_Bottle_Glass } } // Vicks_Bottle_Glass
sphere { <3, -5, 0>, 0.45 material { M_Vicks_Bottle_Glass } } // M_Vicks_Bottle_Glass
sphere { <4, -5, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { Metal } } // Metal
sphere { <5, -5, 0>, 0.45 texture { Chrome_Texture } } // Chrome_Texture
sphere { <6, -5, 0>, 0.45 texture { Brass_Texture } } // Brass_Texture
sphere { <7, -5, 0>, 0.45 texture { Gold_Texture } } // Gold_Texture
sphere { <8, -5, 0>, 0.45 texture { Bronze_Texture } } // Bronze_Texture
sphere { <9, -5, 0>, 0.45 texture { Copper_Texture } } // Copper_Texture
sphere { <10, -5, 0>, 0.45 texture { Silver_Texture } } // Silver_Texture
sphere { <11, -5, 0>, 0.45 texture { Chrome_Metal } } // Chrome_Metal
sphere { <0, -6, 0>, 0.45 texture { Brass_Metal } } // Brass_Metal
sphere { <1, -6, 0>, 0.45 texture { Bronze_Metal } } // Bronze_Metal
sphere { <2, -6, 0>, 0.45 texture { Gold_Metal } } // Gold_Metal
sphere { <3, -6, 0>, 0.45 texture { Silver_Metal } } // Silver_Metal
sphere { <4, -6, 0>, 0.45 texture { Copper_Metal } } // Copper_Metal
sphere { <5, -6, 0>, 0.45 texture { Polished_Chrome } } // Polished_Chrome
sphere { <6, -6, 0>, 0.45 texture { Polished_Brass } } // Polished_Brass
sphere { <7, -6, 0>, 0.45 texture { New_Brass } } // New_Brass
sphere { <8, -6, 0>, 0.45 texture { Spun_Brass } } // Spun_Brass
sphere { <9, -6, 0>, 0.45 texture { Brushed_Aluminum } } // Brushed_Aluminum
sphere { <10, -6, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { SilverFinish } } // SilverFinish
sphere { <11, -6, 0>, 0.45 texture { Silver1 } } // Silver1
sphere { <0, -7, 0>, 0.45 texture { Silver2 } } // Silver2
sphere { <1, -7, 0>, 0.45 texture { Silver3 } } // Silver3
sphere { <2, -7, 0>, 0.45 texture { Brass_Valley } } // Brass_Valley
sphere { <3, -7, 0>, 0.45 texture { Rust } } // Rust
sphere { <4, -7, 0>, 0.45 texture { Rusty_Iron } } // Rusty_Iron
sphere { <5, -7, 0>, 0.45 texture { Soft_Silver } } // Soft_Silver
sphere { <6, -7, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { Metallic_Finish } } // Metallic_Finish
sphere { <7, -7, 0>, 0.45 texture { New_Penny } } // New_Penny
sphere { <8, -7, 0>, 0.45 texture { Tinny_Brass } } // Tinny_Brass
sphere { <9, -7, 0>, 0.45 texture { Gold_Nugget } } // Gold_Nugget
sphere { <10, -7, 0>, 0.45 texture { Aluminum } } // Aluminum
sphere { <11, -7, 0>, 0.45 texture { Bright_Bronze } } // Bright_Bronze
sphere { <0, -8, 0>, 0.45 pigment { Candy_Cane } } // Candy_Cane
sphere { <1, -8, 0>, 0.45 pigment { Peel } } // Peel
sphere { <2, -8, 0>, 0.45 pigment { Y_Gradient } } // Y_Gradient
sphere { <3, -8, 0>, 0.45 pigment { X_Gradient } } // X_Gradient
sphere { <4, -8, 0>, 0.45 texture { Water } } // Water
sphere { <5, -8, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { Water_Int } } // Water_Int
sphere { <6, -8, 0>, 0.45 material { M_Water } } // M_Water
sphere { <7, -8, 0>, 0.45 texture { Cork } } // Cork
sphere { <8, -8, 0>, 0.45 texture { Lightning1 } } // Lightning1
sphere { <9, -8, 0>, 0.45 texture { Lightning2 } } // Lightning2
sphere { <10, -8, 0>, 0.45 texture { Starfield } } // Starfield
