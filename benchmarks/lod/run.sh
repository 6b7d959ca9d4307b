#!/bin/sh
# The cost of a level-of-detail macro living in massscene.inc: parse time of
# an SDL loop of CALLS (default 50 000) calls of Mass_In_View, called from
# massscene.inc, and of the same macro copied into the scene file itself
# (taken from include/massscene.inc and renamed, so both run the same text).
# Upstream POV-Ray re-opens a macro's file and seeks to it at every call from
# another file (Parser::Invoke_Macro), so the first costs more per call.
# One binary, povray's own parse CPU-seconds, best of REPEATS runs each,
# interleaved. Prints the ratio; no target (it is upstream's cost, shown so
# scene writers know it).
#
#   benchmarks/lod/run.sh [POVRAY_BINARY]    (REPEATS=3, CALLS=50000 by default)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
povray=${1:-${POVRAY:-$repo/build/povray}}
repeats=${REPEATS:-3}
calls=${CALLS:-50000}
[ -x "$povray" ] || { echo "no povray binary at $povray (pass it as the first argument)" >&2; exit 2; }
povray=$(cd "$(dirname "$povray")" && pwd)/$(basename "$povray")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

parse_wall() {
    sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$1" | head -n 1
}
parse_cpu() {
    sed -n '/Parse Time:/{n;s/.* with \([0-9.]*\) CPU-seconds.*/\1/p;}' "$1" | head -n 1
}

# loop MACRO_NAME: the benchmark loop, points half in view and half out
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
  sed -n '/^#macro Mass_In_View(/,/^#end/p' "$repo/include/massscene.inc" | sed 's/Mass_In_View/Here_In_View/g'
  loop Here_In_View; } > "$out/in_scene.pov"
grep -q '^#macro Here_In_View(' "$out/in_scene.pov" || { echo "no Mass_In_View macro in include/massscene.inc" >&2; exit 2; }

echo "binary: $povray"
echo "calls per loop: $calls, best of $repeats runs"
for kind in from_include in_scene; do echo 999999 > "$out/best_$kind"; done
r=1
while [ "$r" -le "$repeats" ]; do
    for kind in from_include in_scene; do
        log="$out/$kind.$r.log"
        ( cd "$out" && "$povray" "+I$kind.pov" -D -P -V -A -F +W8 +H8 "+L$repo/include" ) > "$log" 2>&1 || {
            echo "povray failed on $kind.pov:" >&2; tail -n 5 "$log" >&2; exit 2; }
        t=$(parse_cpu "$log")
        [ -n "$t" ] || { echo "no Parse Time line for $kind.pov" >&2; exit 2; }
        printf '  run %d  %-13s parse %7.3f CPU-s  (%s s wall)  %s\n' "$r" "$kind" "$t" "$(parse_wall "$log")" \
            "$(grep -o 'in view: .*' "$log")"
        awk -v t="$t" -v b="$(cat "$out/best_$kind")" 'BEGIN { print (t < b ? t : b) }' > "$out/best_$kind.new"
        mv "$out/best_$kind.new" "$out/best_$kind"
    done
    r=$((r + 1))
done
awk -v a="$(cat "$out/best_from_include")" -v b="$(cat "$out/best_in_scene")" -v n="$calls" 'BEGIN {
    printf "Mass_In_View from massscene.inc  %7.3f CPU-s  %5.1f us a call\n", a, 1e6 * a / n
    printf "the same macro in the scene      %7.3f CPU-s  %5.1f us a call\n", b, 1e6 * b / n
    printf "ratio %.2f\n", a / b }'
