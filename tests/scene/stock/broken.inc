// Included by include_error.pov: the #declare on line 3 lacks its semicolon.
#declare Fine = 1;
#declare Missing_Semicolon = 2
#declare After = 3;
