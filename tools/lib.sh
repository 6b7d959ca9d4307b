# Shared by the shell scripts: facts read from their one source.
#   root=REPO; . "$root/tools/lib.sh"   (scripts)   . tools/lib.sh   (from the root, by hand)
#
#   pin NAME                one value of cmake/UpstreamVersion.cmake, e.g.
#                           pin POVRAY_UPSTREAM_TOPDIR
#   upstream_dir BUILD      BUILD/upstream/<topdir>: the patched upstream tree
#   upstream_include BUILD  its distribution/include (stock include files)
#   upstream_scenes BUILD   its distribution/scenes (stock scenes)
#   showcase_names          the showcase scenes, one name a line (scenes/showcase.txt)
#   showcase_title NAME     that scene's title
if [ -z "${root:-}" ]; then
  # Sourced from the repository's root directory (as in the docs), or by a tools/ script.
  if [ -f cmake/UpstreamVersion.cmake ]; then root=$PWD; else root=$(cd "$(dirname "$0")/.." && pwd); fi
fi

pin() {
  v=$(sed -n "s/^set($1 *\"\(.*\)\")/\1/p" "$root/cmake/UpstreamVersion.cmake")
  [ -n "$v" ] || { echo "lib.sh: $1 is not set in cmake/UpstreamVersion.cmake" >&2; return 1; }
  echo "$v"
}
upstream_dir() { echo "$1/upstream/$(pin POVRAY_UPSTREAM_TOPDIR)"; }
upstream_include() { echo "$(upstream_dir "$1")/distribution/include"; }
upstream_scenes() { echo "$(upstream_dir "$1")/distribution/scenes"; }
showcase_names() { sed -n 's/^\([a-z_0-9]*\)\t.*/\1/p' "$root/scenes/showcase.txt"; }
showcase_title() { sed -n "s/^$1\t//p" "$root/scenes/showcase.txt"; }
