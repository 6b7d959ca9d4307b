#!/bin/sh
# The showcase list, scenes/showcase.txt, is the one list of showcase scenes:
# each NAME has scenes/NAME.pov, its regression scene and reference, its
# figure docs/figures/showcase-NAME.png, a gallery section linking the scene,
# and a picture in the README; and nothing else calls itself a showcase scene.
#   showcase_list.sh REPO
set -eu
root=$1; . "$root/tools/lib.sh"
names=$(showcase_names)
[ -n "$names" ] || { echo "scenes/showcase.txt lists no scene" >&2; exit 1; }
bad=0
need() { [ -e "$root/$1" ] || { echo "$2: missing $1" >&2; bad=1; }; }
for n in $names; do
  need "scenes/$n.pov" "$n"
  need "tests/regression/showcase/$n.pov" "$n"
  need "tests/regression/showcase/reference/$n.png" "$n"
  need "docs/figures/showcase-$n.png" "$n"
  grep -q "(figures/showcase-$n.png)" "$root/docs/gallery.md" || { echo "$n: no figure in docs/gallery.md" >&2; bad=1; }
  grep -q "(\.\./scenes/$n.pov)" "$root/docs/gallery.md" || { echo "$n: docs/gallery.md does not link scenes/$n.pov" >&2; bad=1; }
  grep -q "(docs/figures/showcase-$n.png)" "$root/README.md" || { echo "$n: not in the README's pictures" >&2; bad=1; }
done
# The other direction: no showcase file without its line in the list.
for f in "$root"/tests/regression/showcase/*.pov "$root"/docs/figures/showcase-*.png; do
  n=$(basename "$f" | sed 's/^showcase-//; s/\.[a-z]*$//')
  echo "$names" | grep -qx "$n" || { echo "$f: $n is not in scenes/showcase.txt" >&2; bad=1; }
done
[ $bad -eq 0 ] && echo "showcase list: $(echo $names | wc -w) scenes, all present"
exit $bad
