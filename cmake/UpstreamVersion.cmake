# The one place that pins upstream POV-Ray.
# The tarball is Debian's pristine upstream source of povray 1:3.7.0.10-2.
set(POVRAY_UPSTREAM_VERSION      "3.7.0.10")
set(POVRAY_UPSTREAM_DEBIAN_PKG   "povray=1:3.7.0.10-2")
set(POVRAY_UPSTREAM_TARBALL_NAME "povray_3.7.0.10.orig.tar.gz")
set(POVRAY_UPSTREAM_SHA256       "7bee83d9296b98b7956eb94210cf30aa5c1bbeada8ef6b93bb52228bbc83abff")
set(POVRAY_UPSTREAM_TOPDIR       "povray-3.7.0.10")
# Version of the fork itself: shown by `povray --version` as 3.7.0.10+mass.N.
set(MASS_SCENE_REVISION "1")
