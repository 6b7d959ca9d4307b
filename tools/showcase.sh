#!/bin/sh
# Set up, build, and render every scenes/*.pov into out/showcase/NAME.png.
# The size is the first +W/+H of a `povray ...` line in the scene's header
# comments, else 320x200; no anti-aliasing, so the whole set renders quickly.
#   tools/showcase.sh [CMAKE_ARGS...]  MASS_BUILD_DIR=dir picks another build dir
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
root=$here; . "$here/tools/lib.sh"
build=${MASS_BUILD_DIR:-$here/build}
out=$here/out/showcase

sh "$here/tools/setup-debian.sh"
cmake -S "$here" -B "$build" -G Ninja "$@"
cmake --build "$build" -j2

upstream_include=$(upstream_include "$build")
mkdir -p "$out"
failed=0
for scene in "$here"/scenes/*.pov; do
  [ -e "$scene" ] || { echo "showcase: no scenes in $here/scenes" >&2; exit 1; }
  name=$(basename "$scene" .pov)
  header=$(sed -n '/^\/\//!q; /povray /p' "$scene" | head -n1)
  width=$(echo "$header" | sed -n 's/.*+W\([0-9]*\).*/\1/p'); width=${width:-320}
  height=$(echo "$header" | sed -n 's/.*+H\([0-9]*\).*/\1/p'); height=${height:-200}
  echo "showcase: $name (${width}x$height)"
  if ! "$build/povray" -D -V -A +W"$width" +H"$height" +FN8 \
        +L"$here/scenes" +L"$here/include" +L"$upstream_include" \
        +I"$scene" +O"$out/$name.png" >"$out/$name.log" 2>&1; then
    echo "showcase: $name failed, see $out/$name.log" >&2
    failed=1
  fi
done
echo "showcase: images in $out"
exit $failed
