# What the install adds beside povray (PovrayTarget.cmake): povray-farm, the
# editor files, and with -DPOVRAY_PACKAGE_DEB=ON the Debian package's
# documentation; and CPack's DEB settings.  packaging/build-deb.sh builds
# povray-mass_VERSION_ARCH.deb, which coexists with Debian's povray.

option(POVRAY_PACKAGE_DEB "Install the Debian package's copyright and changelog (packaging/build-deb.sh)" OFF)
set(MASS_PACKAGE_VERSION "${POVRAY_UPSTREAM_VERSION}+mass.${MASS_SCENE_REVISION}")

# povray-farm: split, submit, stitch (docs/render-farm.md).
install(PROGRAMS "${PROJECT_SOURCE_DIR}/tools/povray-farm" DESTINATION ${CMAKE_INSTALL_BINDIR})
set(_farm_man "${CMAKE_BINARY_DIR}/install-man/povray-farm.1.gz")
add_custom_command(OUTPUT "${_farm_man}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_BINARY_DIR}/install-man"
  COMMAND sh -c "gzip -9n -c \"$1\" > \"$2\"" sh "${CMAKE_CURRENT_LIST_DIR}/povray-farm.1" "${_farm_man}"
  DEPENDS "${CMAKE_CURRENT_LIST_DIR}/povray-farm.1" VERBATIM)
add_custom_target(povray_farm_man ALL DEPENDS "${_farm_man}")
install(FILES "${_farm_man}" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")

# The example and showcase scenes (scenes/), e.g. for docs/render-farm.md.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/scenes/" DESTINATION "${CMAKE_INSTALL_DATADIR}/povray-mass/scenes")

# Editors (editors/README.md): Vim's after/syntax addition to its pov.vim,
# found on Debian's runtimepath in /usr/share/vim/vimfiles; a VS Code
# extension folder (a TextMate injection into source.pov) to link or copy
# into ~/.vscode/extensions.
install(FILES "${PROJECT_SOURCE_DIR}/editors/vim/after/syntax/pov.vim"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/vim/vimfiles/after/syntax")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/editors/vscode/"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/povray-mass/vscode/povray-mass-scenes")

if(POVRAY_PACKAGE_DEB)
  set(_doc "${CMAKE_INSTALL_DATADIR}/doc/povray-mass")
  string(TIMESTAMP _date "%a, %d %b %Y %H:%M:%S +0000" UTC)
  set(_changelog "${CMAKE_BINARY_DIR}/packaging/changelog")
  file(WRITE "${_changelog}" "povray-mass (${MASS_PACKAGE_VERSION}) unstable; urgency=medium\n\n"
       "  * POV-Ray ${POVRAY_UPSTREAM_VERSION} with the mass-scene directives (makevalue(),\n"
       "    #alternative, #layout), beside Debian's povray.  See\n"
       "    /usr/share/doc/povray-mass/README.md.\n\n"
       " -- Mass-scene POV-Ray developers <povray-mass@lists.example.org>  ${_date}\n")
  add_custom_command(OUTPUT "${_changelog}.gz"
    COMMAND sh -c "gzip -9n -c \"$1\" > \"$2\"" sh "${_changelog}" "${_changelog}.gz" DEPENDS "${_changelog}" VERBATIM)
  add_custom_target(povray_changelog ALL DEPENDS "${_changelog}.gz")
  install(FILES "${_changelog}.gz" DESTINATION "${_doc}")
  install(FILES "${CMAKE_CURRENT_LIST_DIR}/copyright" DESTINATION "${_doc}")
  install(FILES "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/docs/render-farm.md"
          "${PROJECT_SOURCE_DIR}/editors/README.md" DESTINATION "${_doc}")
  # /etc files are conffiles.
  file(WRITE "${CMAKE_BINARY_DIR}/packaging/conffiles" "${POVRAY_CONFDIR}/povray.ini\n${POVRAY_CONFDIR}/povray.conf\n")
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME povray-mass)
set(CPACK_PACKAGE_VERSION "${MASS_PACKAGE_VERSION}")
set(CPACK_PACKAGE_CONTACT "Mass-scene POV-Ray developers <povray-mass@lists.example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "POV-Ray 3.7 with mass-scene directives, beside Debian's povray")
# CPack puts the summary first and indents these lines; an empty line becomes " .".
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "POV-Ray ${POVRAY_UPSTREAM_VERSION}, the ray tracer, with three additions to its scene
language for mass scenes: makevalue() draws a value from a density,
#alternative picks a branch by probability, and #layout places many
instances of an object inside, on the surface of or on top of another.

The binary is povray-mass, with its own configuration in
${POVRAY_CONFDIR} and include files in ${POVRAY_LIBDIR}, so this
package can be installed together with Debian's povray.  povray-farm
renders a scene on a Slurm cluster or with GNU parallel and stitches
the strips with OpenImageIO.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://www.povray.org/")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "openimageio-tools, parallel")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "slurm-client, povray-examples")
if(POVRAY_PACKAGE_DEB)
  set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${CMAKE_BINARY_DIR}/packaging/conffiles")
endif()
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
# /etc is outside the /usr prefix: stage the install with DESTDIR.
set(CPACK_SET_DESTDIR ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
