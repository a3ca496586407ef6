// A mesh of W × H small triangles, one per pixel in row-major order, each facing out of a
// sphere round the eye E along the direction a perspective camera would give that pixel
// (spanning Right × Up at distance 1), offset sideways by Shift.
#macro Pixel_Mesh(W, H, E, Right, Up, Shift)
mesh {
  #local J = 0;
  #while (J < H)
    #local I = 0;
    #while (I < W)
      #local D = vnormalize(<(I + 0.5) / W - 0.5, 0.5 - (J + 0.5) / H, 0> * <Right, Up, 1> + z);
      #local S = vnormalize(vcross(y, D));
      #local T = vcross(D, S);
      #local C = E + Shift * x + D * 0.5;
      triangle { C - S * 0.001 - T * 0.001, C + S * 0.001 - T * 0.001, C + T * 0.001 }
      #local I = I + 1;
    #end
    #local J = J + 1;
  #end
}
#end
