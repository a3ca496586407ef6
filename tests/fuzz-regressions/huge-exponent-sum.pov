#declare A = 1e308 + 1e308;
