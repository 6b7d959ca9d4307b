#!/bin/sh
# povray's exit status under load: a parse-error scene, a good scene and
# their animated and late-failing kinds, each RUNS times (default 200)
# beside another povray rendering; prints the wrong runs, fails unless 0.
#   tools/exit-status-stress.sh [BUILD_DIR] [RUNS]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
exec /usr/bin/python3 "$root/tests/frontend/exit_status_stress.py" "$build/povray" \
  "$build/tests/frontend-stress-out" --runs "${2:-200}"
