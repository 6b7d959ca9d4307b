// #warning goes to the warning stream and does not fail the run.
// expect-warning: ^File '.*warning\.pov' line 6: Parse Warning: watch out 42$
// expect-no-warning: #version
// expect-exit: 0
#version 3.7;
#warning concat("watch out ", str(42, 0, 0))
