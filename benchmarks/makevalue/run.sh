#!/bin/sh
# makevalue() speed: parse time of an SDL loop of 1 000 000 calls of
#   rand(), makevalue() with the paper's 9-ordinate gaussian, and
#   makevalue() with a 10 000-ordinate density,
# all with one binary, timed by povray's own "Parse Time" statistics: the
# CPU-seconds of the parser thread (the second line of that entry), which a
# busy machine disturbs far less than the wall-clock seconds printed beside
# it (both are shown). Best of REPEATS runs each, the three loops
# interleaved so that load changes hit all of them.
# Targets (issue 3): makevalue9 / rand <= 1.5, makevalue10k / rand <= 3.
#
#   benchmarks/makevalue/run.sh [POVRAY_BINARY]    (REPEATS=3 by default)
#
# Exits 1 when a target is missed.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
povray=${1:-${POVRAY:-$repo/build/povray}}
repeats=${REPEATS:-3}
[ -x "$povray" ] || { echo "no povray binary at $povray (pass it as the first argument)" >&2; exit 2; }
povray=$(cd "$(dirname "$povray")" && pwd)/$(basename "$povray")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Wall seconds from "Parse Time: ... (12.345 seconds)" and CPU seconds from
# the line after it, "using 1 thread(s) with 1.234 CPU-seconds total".
parse_wall() {
    sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$1" | head -n 1
}
parse_cpu() {
    sed -n '/Parse Time:/{n;s/.* with \([0-9.]*\) CPU-seconds.*/\1/p;}' "$1" | head -n 1
}

echo "binary: $povray"
echo "calls per loop: 1000000, best of $repeats runs"
for kind in rand makevalue9 makevalue10k; do echo 999999 > "$out/best_$kind"; done
r=1
while [ "$r" -le "$repeats" ]; do
    for kind in rand makevalue9 makevalue10k; do
        log="$out/$kind.$r.log"
        ( cd "$here" && "$povray" "+Iloop_$kind.pov" -D -P -V -A -F +W8 +H8 "+L$here" ) > "$log" 2>&1 || {
            echo "povray failed on loop_$kind.pov:" >&2; tail -n 5 "$log" >&2; exit 2; }
        t=$(parse_cpu "$log")
        [ -n "$t" ] || { echo "no Parse Time line for loop_$kind.pov" >&2; exit 2; }
        printf '  run %d  %-13s parse %7.3f CPU-s  (%s s wall)\n' "$r" "$kind" "$t" "$(parse_wall "$log")"
        awk -v t="$t" -v b="$(cat "$out/best_$kind")" 'BEGIN { print (t < b ? t : b) }' > "$out/best_$kind.new"
        mv "$out/best_$kind.new" "$out/best_$kind"
    done
    r=$((r + 1))
done
rand=$(cat "$out/best_rand")
mv9=$(cat "$out/best_makevalue9")
mv10k=$(cat "$out/best_makevalue10k")
awk -v r="$rand" -v a="$mv9" -v b="$mv10k" 'BEGIN {
    ra = a / r; rb = b / r
    printf "rand()                       %8.3f CPU-s\n", r
    printf "makevalue, 9 ordinates       %8.3f CPU-s   ratio %.2f (target <= 1.5) %s\n", a, ra, (ra <= 1.5 ? "ok" : "MISSED")
    printf "makevalue, 10 000 ordinates  %8.3f CPU-s   ratio %.2f (target <= 3)   %s\n", b, rb, (rb <= 3 ? "ok" : "MISSED")
    exit (ra <= 1.5 && rb <= 3) ? 0 : 1 }'
