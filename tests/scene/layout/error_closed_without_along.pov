// #layout error (section 4): closed without along. A parse error naming #layout, at the line written.
// expect-error: #layout: 'closed' needs 'along SPLINE'
// expect-error-line: 7
#version 3.7;
#macro M() #end
#layout { inside box { 0, 1 } count 3
  closed
  macro M }
