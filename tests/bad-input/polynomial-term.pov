// A term of degree 3 in a polynomial of order 2.
#version 3.7;
camera { location <0, 0, -5> look_at 0 }
polynomial { 2, xyz(2, 0, 0): 1, xyz(1, 2, 0): 1, xyz(0, 0, 0): -1 pigment { rgb 1 } }
