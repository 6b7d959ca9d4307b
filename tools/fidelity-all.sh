#!/bin/sh
# Every stock scene (upstream's distribution/scenes, 396 of them), rendered by
# our povray and by Debian's and compared, images and statistics; CTest's
# fidelity label runs only the CI sample.  About 8 minutes on 2 cores.
#   tools/fidelity-all.sh [BUILD_DIR] [stock_scenes.py options, e.g. -j 4 --timeout 120]
# Report: BUILD_DIR/fidelity-all/report.txt, and failures.png when any fail.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/tools/lib.sh"
build=$root/build
case "${1:-}" in -*|"") ;; *) build=$(cd "$1" && pwd); shift ;; esac
exec /usr/bin/python3 "$root/tests/fidelity/stock_scenes.py" run \
  "$build/povray" /usr/bin/povray "$(upstream_scenes "$build")" "$build/fidelity-all" --all -j 2 "$@"
