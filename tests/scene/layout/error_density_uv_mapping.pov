// #layout error (section 4): a density pigment with uv_mapping. A density reads its pigment as a pigment function
// does, without a surface: a parse error naming #layout at the density, not a crash.
// expect-error: #layout: the density pigment cannot be read as a density \(.*uv_mapping.*\); a density reads its pigment as a pigment function does, without a surface, so no uv_mapping
// expect-error-line: 8
#version 3.7;
#macro M() #end
#layout { on_top box { 0, 1 } count 5
  density pigment { uv_mapping checker rgb 1, rgb 0 }
  macro M }
