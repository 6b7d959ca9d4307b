#!/bin/sh
# The cost of a level-of-detail macro living in massscene.inc: parse time of
# an SDL loop of CALLS (default 50 000) calls of Mass_In_View, called from
# massscene.inc, and of the same macro copied into the scene file itself
# (taken from include/massscene.inc and renamed, so both run the same text).
# Upstream POV-Ray re-opens a macro's file and seeks to it at every call from
# another file (Parser::Invoke_Macro), so the first cost more per call; with
# patch 0013 both read text kept in memory.
# One binary, povray's own parse CPU-seconds, best of REPEATS runs each,
# interleaved. Prints the ratio; no target.
#
#   benchmarks/lod/run.sh [POVRAY] [REPEAT]    (REPEAT 3, CALLS=50000 by default)
set -eu
. "$(dirname "$0")/../lib.sh"
bench_start 3 "$@"
calls=${CALLS:-50000}

# loop MACRO_NAME: the benchmark loop, points along a line across the view
loop() {
    cat <<POV
#declare N = 0;
#for (I, 1, $calls)
  #local P = <mod(I, 100) - 50, 0, 10>;
  #if ($1(P, <0, 0, 0>, <0, 0, 1>, 60, 5)) #declare N = N + 1; #end
#end
#debug concat("in view: ", str(N, 0, 0), " of $calls\n")
POV
}
header='#version 3.7;
global_settings { assumed_gamma 1 }
#include "massscene.inc"'
{ echo "$header"; loop Mass_In_View; } > "$out/from_include.pov"
{ echo "$header"
  sed -n '/^#macro Mass_In_View(/,/^#end/p' "$root/include/massscene.inc" | sed 's/Mass_In_View/Here_In_View/g'
  loop Here_In_View; } > "$out/in_scene.pov"
grep -q '^#macro Here_In_View(' "$out/in_scene.pov" || { echo "no Mass_In_View macro in include/massscene.inc" >&2; exit 2; }

echo "binary: $pov"
echo "calls per loop: $calls, best of $repeat runs"
run_kind() { cd "$out" && "$pov" "+I$1.pov" -D -P -V -A -F +W8 +H8 "+L$root/include"; }
best_cpu_interleaved "$repeat" from_include in_scene
[ "$(grep -o 'in view: .*' "$out/from_include.1.log")" = "$(grep -o 'in view: .*' "$out/in_scene.1.log")" ] ||
    { echo "the two macros disagree on the points in view" >&2; exit 2; }
echo "$(grep -o 'in view: .*' "$out/in_scene.1.log") points, both macros"
awk -v a="$(cat "$out/best_from_include")" -v b="$(cat "$out/best_in_scene")" -v n="$calls" 'BEGIN {
    printf "Mass_In_View from massscene.inc  %7.3f CPU-s  %5.1f us a call\n", a, 1e6 * a / n
    printf "the same macro in the scene      %7.3f CPU-s  %5.1f us a call\n", b, 1e6 * b / n
    printf "ratio %.2f\n", a / b }'
