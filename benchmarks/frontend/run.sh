#!/bin/sh
# Idle time of a povray run (issue 12, part 3): the wall time of an empty
# scene and of a 30-frame animation of it, with our povray and with Debian's
# stock povray in the same run, best of REPEAT runs each. Not a test.
#
#   benchmarks/frontend/run.sh [POVRAY] [REPEAT]
#
# Target: an empty scene in at most 0.15 s of wall time (stock: about 0.65 s,
# nearly all of it fixed waits between threads, not CPU).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
pov=${1:-$root/build/povray}
stock=${STOCK_POVRAY:-/usr/bin/povray}
repeat=${2:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf 'camera { location -z look_at 0 }\n' > "$out/empty.pov"

# wall BINARY [OPTIONS...]: best wall-clock seconds of $repeat runs.
wall() {
    bin=$1; shift
    best=
    i=0
    while [ $i -lt "$repeat" ]; do
        /usr/bin/time -f '%e' -o "$out/t" "$bin" -D -P -V +W8 +H8 +I"$out/empty.pov" +O"$out/o.png" "$@" \
            >/dev/null 2>&1
        t=$(cat "$out/t")
        best=$(awk -v a="$best" -v b="$t" 'BEGIN { print (a == "" || b < a) ? b : a }')
        i=$((i + 1))
    done
    echo "$best"
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

[ -x "$stock" ] || { echo "no stock povray at $stock: only ours is timed" >&2; stock=; }
ours_still=$(wall "$pov"); ours_anim=$(wall "$pov" +KFI1 +KFF30)
printf '%-32s %8s %8s %7s\n' "run" "ours" "stock" "ratio"
if [ -n "$stock" ]; then
    stock_still=$(wall "$stock"); stock_anim=$(wall "$stock" +KFI1 +KFF30)
    printf '%-32s %7ss %7ss %7s\n' "empty scene" "$ours_still" "$stock_still" "$(ratio "$ours_still" "$stock_still")"
    printf '%-32s %7ss %7ss %7s\n' "empty scene, 30 frames" "$ours_anim" "$stock_anim" "$(ratio "$ours_anim" "$stock_anim")"
else
    printf '%-32s %7ss\n' "empty scene" "$ours_still"
    printf '%-32s %7ss\n' "empty scene, 30 frames" "$ours_anim"
fi
awk -v v="$ours_still" 'BEGIN { printf "target: empty scene <= 0.15 s: %s\n", (v <= 0.15) ? "met" : "MISSED" }'
