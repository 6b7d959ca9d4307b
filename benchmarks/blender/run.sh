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
# time.perf_counter, wall time, on every core it wants, and its CPU time
# (time.process_time, all threads). Ours is povray's own "Parse Time" (wall,
# and CPU) of sphere_layout.pov, one thread, with an empty macro,
# asked for as many points as Blender made. Each time is the best of REPEAT
# runs (default 3). Without Blender, our side runs at the point counts the
# issue recorded and the ratios are left out. Not a test.
set -eu
. "$(dirname "$0")/../lib.sh"
bench_start 3 "$@"

# ours N D: "WALL CPU", the best parse wall time of sphere_layout.pov at N points,
# min_distance D, and that run's parse CPU time.
ours() {
    b=
    cpu=
    i=0
    while [ $i -lt "$repeat" ]; do
        # N goes in a header file: povray rounds a Declare= value to 6 digits (1000101 becomes 1000100).
        printf '#declare N = %s;\n#declare D = %s;\n' "$1" "$2" > "$out/counts.inc"
        "$pov" -D -V -A -F +W8 +H8 +I"$here/sphere_layout.pov" +HI"$out/counts.inc" > "$out/pov.log" 2>&1 ||
            { echo "povray failed:" >&2; tail -5 "$out/pov.log" >&2; exit 2; }
        t=$(parse_wall "$out/pov.log")
        tr -d '\n' < "$out/pov.log" | grep -q "placed $1 of $1 points" ||
            { echo "our layout did not place $1 points:" >&2; grep "#layout" "$out/pov.log" >&2; exit 2; }
        if [ "$(smaller "$b" "$t")" != "$b" ]; then
            b=$t
            cpu=$(parse_cpu "$out/pov.log")
        fi
        i=$((i + 1))
    done
    echo "$b $cpu"
}

# blender MODE DENSITY DMIN: "POINTS WALL CPU" of the best (wall) of $repeat evaluations.
blender_run() {
    b=
    n=
    cpu=
    i=0
    while [ $i -lt "$repeat" ]; do
        line=$(blender -b --factory-startup --python "$here/blender_gn_bench.py" -- "$1" "$2" "$3" 2>&1 | grep '^GN mode=') ||
            { echo "blender failed on $*" >&2; exit 2; }
        t=$(echo "$line" | sed 's/.* eval=\([0-9.]*\)s.*/\1/')
        if [ "$(smaller "$b" "$t")" != "$b" ]; then  # the best run's time and count
            b=$t
            n=$(echo "$line" | sed 's/.* points=\([0-9]*\).*/\1/')
            cpu=$(echo "$line" | sed -n 's/.* cpu=\([0-9.]*\)s.*/\1/p')
        fi
        i=$((i + 1))
    done
    echo "$n $b $cpu"
}

have_blender=0
command -v blender > /dev/null && have_blender=1
echo "binary: $pov (best of $repeat runs each)"
[ $have_blender = 1 ] && echo "blender: $(blender --version 2>/dev/null | head -n1)" ||
    echo "blender: not installed (MASS_SETUP_BLENDER=1 tools/setup-debian.sh installs it); our side only"
echo "wall: the target's measure. cpu: every thread's CPU time over the same run (ours has one thread)."
printf '%-30s %8s %8s %8s %6s %-11s %8s %8s %6s\n' case points blender ours ratio target "cpu: bl." ours ratio
# case: name, Blender mode, Density (Max), Distance Min, the issue's point count, target ratio
while read -r name mode density dmin recorded target; do
    if [ $have_blender = 1 ]; then
        set -- $(blender_run "$mode" "$density" "$dmin")
        n=$1; theirs=$2; theirs_cpu=$3
    else
        n=$recorded; theirs=
    fi
    set -- $(ours "$n" "$dmin")
    mine=$1; mine_cpu=$2
    name=$(echo "$name" | tr _ ' ')
    if [ -n "$theirs" ]; then
        r=$(ratio "$mine" "$theirs")
        v=$(verdict "$r" "<=" "$target")
        printf '%-30s %8s %7.3fs %7.3fs %6s %-11s %7.3fs %7.3fs %6s\n' "$name" "$n" "$theirs" "$mine" "$r" "<= $target $v" \
            "$theirs_cpu" "$mine_cpu" "$(ratio "$mine_cpu" "$theirs_cpu")"
    else
        printf '%-30s %8s %8s %7.3fs %6s %-11s %8s %7.3fs\n' "$name" "$n" - "$mine" - "<= $target" - "$mine_cpu"
    fi
done <<EOF
Poisson,_Distance_Min_0.01 POISSON 1590 0.01 40365 1
Poisson,_Distance_Min_0.004 POISSON 60000 0.004 673593 1
random,_1M RANDOM 35368 0 1000000 2
EOF
