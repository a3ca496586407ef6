// Saved with a byte order mark.
#declare Size = 1;
