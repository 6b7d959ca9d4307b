#!/bin/sh
# Download the pinned upstream tarball with apt's own source download into
# the cache (~/.cache/povray-mass), verify it, and print its path.
# Adds a deb-src entry for this Debian release when none exists.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
root=$here; . "$here/tools/lib.sh"
name=$(pin POVRAY_UPSTREAM_TARBALL_NAME)
sha=$(pin POVRAY_UPSTREAM_SHA256)
pkg=$(pin POVRAY_UPSTREAM_DEBIAN_PKG)
cache="${XDG_CACHE_HOME:-$HOME/.cache}/povray-mass"
tarball="$cache/$name"

# A local copy named by POVRAY_TARBALL (as the configure step accepts) wins.
for t in "${POVRAY_TARBALL:-}" "$tarball"; do
  if [ -n "$t" ] && [ -f "$t" ] && echo "$sha  $t" | sha256sum -c --status; then
    echo "$t"; exit 0
  fi
done

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"  # only the deb-src entry needs root

if ! grep -rqs '^Types:.*deb-src\|^deb-src' /etc/apt/sources.list /etc/apt/sources.list.d/; then
  codename=$(. /etc/os-release && echo "$VERSION_CODENAME")
  echo "fetch-upstream: adding a deb-src entry for $codename" >&2
  $sudo tee /etc/apt/sources.list.d/povray-mass-deb-src.sources >/dev/null <<SRC
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: $codename
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  $sudo apt-get update -q >&2
fi

mkdir -p "$cache"
(cd "$cache" && apt-get source --download-only -q "$pkg" >&2)
if ! echo "$sha  $tarball" | sha256sum -c --status; then
  echo "fetch-upstream: $tarball does not have the pinned SHA-256 $sha" >&2
  exit 1
fi
echo "$tarball"
