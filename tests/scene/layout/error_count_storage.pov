// #layout error: a count whose min_distance hash cannot fit in memory is an
// error before the run (naming the count and the memory it needs), not a
// std::bad_alloc after it. 4e9 points at 128 bytes each need 512 GB: more
// than any machine this suite runs on.
// expect-exit: nonzero
// expect-error: error_count_storage\.pov' line 10: Parse Error: #layout: count 4000000000 needs up to 512 GB to store its points for min_distance \(128 bytes per point\), more than this machine's .* of memory; lower the count\.
#version 3.7;
#macro M(P) #end
// the error names the line of #layout
#layout { inside sphere { 0, 1 } count 4e9 min_distance 1e-6
          macro M }
