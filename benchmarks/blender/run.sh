#!/bin/sh
# #layout against Blender's Geometry Nodes "Distribute Points on Faces", on a
# sphere of radius 1.5 (issue 12): Poisson with Distance Min 0.01 and 0.004,
# and random at 1 000 000 points. Prints both times and their ratio against
# the targets (Poisson: ours <= Blender's; random: ours <= 2x Blender's).
#
#   benchmarks/blender/run.sh [POVRAY] [REPEAT]
#
# Blender (Debian's, `MASS_SETUP_BLENDER=1 tools/setup-debian.sh`) runs
# blender_gn_bench.py headless and times the node tree's evaluation with
# time.perf_counter, wall time, on every core it wants. Ours is povray's own
# "Parse Time" (wall) of sphere_layout.pov, one thread, with an empty macro,
# asked for as many points as Blender made. Each time is the best of REPEAT
# runs (default 3). Without Blender, our side runs at the point counts the
# issue recorded and the ratios are left out. Not a test.
set -eu
. "$(dirname "$0")/../lib.sh"
bench_start 3 "$@"

# ours N D: best parse wall time of sphere_layout.pov at N points, min_distance D.
ours() {
    b=
    i=0
    while [ $i -lt "$repeat" ]; do
        # N goes in a header file: povray rounds a Declare= value to 6 digits (1000101 becomes 1000100).
        printf '#declare N = %s;\n#declare D = %s;\n' "$1" "$2" > "$out/counts.inc"
        "$pov" -D -V -A -F +W8 +H8 +I"$here/sphere_layout.pov" +HI"$out/counts.inc" > "$out/pov.log" 2>&1 ||
            { echo "povray failed:" >&2; tail -5 "$out/pov.log" >&2; exit 2; }
        t=$(parse_wall "$out/pov.log")
        tr -d '\n' < "$out/pov.log" | grep -q "placed $1 of $1 points" ||
            { echo "our layout did not place $1 points:" >&2; grep "#layout" "$out/pov.log" >&2; exit 2; }
        b=$(smaller "$b" "$t")
        i=$((i + 1))
    done
    echo "$b"
}

# blender MODE DENSITY DMIN: "points seconds" of the best of $repeat evaluations.
blender_run() {
    b=
    n=
    i=0
    while [ $i -lt "$repeat" ]; do
        line=$(blender -b --factory-startup --python "$here/blender_gn_bench.py" -- "$1" "$2" "$3" 2>&1 | grep '^GN mode=') ||
            { echo "blender failed on $*" >&2; exit 2; }
        t=$(echo "$line" | sed 's/.* eval=\([0-9.]*\)s.*/\1/')
        if [ "$(smaller "$b" "$t")" != "$b" ]; then  # the best run's time and count
            b=$t
            n=$(echo "$line" | sed 's/.* points=\([0-9]*\).*/\1/')
        fi
        i=$((i + 1))
    done
    echo "$n $b"
}

have_blender=0
command -v blender > /dev/null && have_blender=1
echo "binary: $pov (best of $repeat runs each)"
[ $have_blender = 1 ] && echo "blender: $(blender --version 2>/dev/null | head -n1)" ||
    echo "blender: not installed (MASS_SETUP_BLENDER=1 tools/setup-debian.sh installs it); our side only"
printf '%-34s %9s %10s %10s %7s  %s\n' case points blender ours ratio target
# case: name, Blender mode, Density (Max), Distance Min, the issue's point count, target ratio
while read -r name mode density dmin recorded target; do
    if [ $have_blender = 1 ]; then
        set -- $(blender_run "$mode" "$density" "$dmin")
        n=$1; theirs=$2
    else
        n=$recorded; theirs=
    fi
    mine=$(ours "$n" "$dmin")
    name=$(echo "$name" | tr _ ' ')
    if [ -n "$theirs" ]; then
        r=$(ratio "$mine" "$theirs")
        v=$(verdict "$r" "<=" "$target")
        printf '%-34s %9s %9.3fs %9.3fs %7s  <= %s %s\n' "$name" "$n" "$theirs" "$mine" "$r" "$target" "$v"
    else
        printf '%-34s %9s %10s %9.3fs %7s  <= %s\n' "$name" "$n" - "$mine" - "$target"
    fi
done <<EOF
Poisson,_Distance_Min_0.01 POISSON 1590 0.01 40365 1
Poisson,_Distance_Min_0.004 POISSON 60000 0.004 673593 1
random,_1M RANDOM 35368 0 1000000 2
EOF
