// Included by while_with_include.pov on every pass of its loops.
#declare Passes = Passes + 1;
#declare Total = Total + Step;
