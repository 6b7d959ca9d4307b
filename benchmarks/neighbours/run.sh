#!/bin/sh
# nearest() speed: parse time of an SDL loop of 1 000 000 calls of
# nearest(P, P[I], 2) on 1 000 000 points against the same loop calling a
# stock float function, vlength(P[I]) -- the floor of any function call in an
# SDL loop -- and the set-up alone (filling the array), all with one binary,
# timed by povray's own "Parse Time" CPU-seconds. Best of REPEATS runs each,
# interleaved so that load changes hit all of them.
#   ratio = (nearest loop - set-up) / (stock loop - set-up)
# For the split, not the ratio: the same nearest loop on a 2-point array
# (loop_glue.pov: parsing and glue, almost no index work); the nearest loop's
# excess over it is the index (its table, lookups and cache).
# Target (issue 11): ratio <= 2.
#
#   benchmarks/neighbours/run.sh [POVRAY_BINARY]    (REPEATS=3 by default)
#
# Exits 1 when the target is missed.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
povray=${1:-${POVRAY:-$repo/build/povray}}
repeats=${REPEATS:-3}
[ -x "$povray" ] || { echo "no povray binary at $povray (pass it as the first argument)" >&2; exit 2; }
povray=$(cd "$(dirname "$povray")" && pwd)/$(basename "$povray")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

parse_cpu() {
    sed -n '/Parse Time:/{n;s/.* with \([0-9.]*\) CPU-seconds.*/\1/p;}' "$1" | head -n 1
}

echo "binary: $povray"
echo "1000000 points, 1000000 calls per loop, best of $repeats runs"
kinds="setup stock glue nearest"
for kind in $kinds; do echo 999999 > "$out/best_$kind"; done
r=1
while [ "$r" -le "$repeats" ]; do
    for kind in $kinds; do
        log="$out/$kind.$r.log"
        ( cd "$here" && "$povray" "+Iloop_$kind.pov" -D -P -V -A -F +W8 +H8 "+L$here" ) > "$log" 2>&1 || {
            echo "povray failed on loop_$kind.pov:" >&2; tail -n 5 "$log" >&2; exit 2; }
        t=$(parse_cpu "$log")
        [ -n "$t" ] || { echo "no Parse Time line for loop_$kind.pov" >&2; exit 2; }
        printf '  run %d  %-8s parse %7.3f CPU-s\n' "$r" "$kind" "$t"
        awk -v t="$t" -v b="$(cat "$out/best_$kind")" 'BEGIN { print (t < b ? t : b) }' > "$out/best_$kind.new"
        mv "$out/best_$kind.new" "$out/best_$kind"
    done
    r=$((r + 1))
done
awk -v s="$(cat "$out/best_setup")" -v f="$(cat "$out/best_stock")" -v g="$(cat "$out/best_glue")" -v q="$(cat "$out/best_nearest")" 'BEGIN {
    floor = f - s; glue = g - s; query = q - s; ratio = query / floor
    printf "set-up (1 000 000 points)         %8.3f CPU-s\n", s
    printf "loop of vlength(P[I])             %8.3f CPU-s  (%.0f ns a call)\n", floor, floor * 1000
    printf "loop of nearest(P, P[I], 2)       %8.3f CPU-s  (%.0f ns a call)\n", query, query * 1000
    printf "  of which parsing and glue       %8.3f CPU-s  (%.0f ns a call: nearest on a 2-point array)\n", glue, glue * 1000
    printf "  of which the index              %8.3f CPU-s  (%.0f ns a call)\n", query - glue, (query - glue) * 1000
    printf "ratio %.2f (target <= 2) %s\n", ratio, (ratio <= 2 ? "ok" : "MISSED")
    exit (ratio <= 2) ? 0 : 1 }'
