# The povray executable, built from the patched upstream tree in
# POVRAY_UPSTREAM_DIR with Debian's libraries instead of upstream's libraries/.
find_package(Boost 1.74 REQUIRED COMPONENTS thread date_time system)
# pkg-config, not OpenEXR's CMake config: Debian's Imath config names a
# Python module that is not installed and warns about it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(TIFF REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

set(_up "${POVRAY_UPSTREAM_DIR}")
file(GLOB_RECURSE POVRAY_CORE_SOURCES CONFIGURE_DEPENDS "${_up}/source/*.cpp")
list(FILTER POVRAY_CORE_SOURCES EXCLUDE REGEX "/precomp\\.cpp$")
file(GLOB POVRAY_VFE_SOURCES CONFIGURE_DEPENDS "${_up}/vfe/*.cpp" "${_up}/vfe/unix/*.cpp")
set(POVRAY_UNIX_SOURCES "${_up}/unix/disp_text.cpp")
if(POVRAY_WITH_SDL)
  find_package(SDL REQUIRED)
  list(APPEND POVRAY_UNIX_SOURCES "${_up}/unix/disp_sdl.cpp")
  set(HAVE_LIBSDL 1)
  set(POVRAY_XWIN_DISPLAY "enabled (using SDL)")
else()
  set(POVRAY_XWIN_DISPLAY "disabled")
endif()

# config.h: what upstream's configure would have found on Debian 12.
cmake_host_system_information(RESULT _arch QUERY OS_PLATFORM)
set(POVRAY_BUILD_ARCH "${_arch}-pc-linux-gnu")
set(POVRAY_COMPILER_VENDOR "${CMAKE_CXX_COMPILER_ID}")
set(POVRAY_COMPILER_VERSION "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
set(POVRAY_COMPILED_BY "the mass-scene POV-Ray project (patched ${POVRAY_UPSTREAM_VERSION})" CACHE STRING
    "Who compiled this binary (shown by povray --version)")
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(POVRAY_CXXFLAGS_STRING "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}")
string(STRIP "${POVRAY_CXXFLAGS_STRING}" POVRAY_CXXFLAGS_STRING)
configure_file("${CMAKE_CURRENT_LIST_DIR}/config.h.in" "${CMAKE_BINARY_DIR}/generated/config.h")
# configure also writes jversion.h, the one libjpeg header Debian does not ship.
file(CONFIGURE OUTPUT "${CMAKE_BINARY_DIR}/generated/jversion.h"
     CONTENT "#define JVERSION \"${JPEG_VERSION}\"\n")

set(POVRAY_LIBDIR "${CMAKE_INSTALL_FULL_DATADIR}/povray-3.7")
set(POVRAY_CONFDIR "${CMAKE_INSTALL_FULL_SYSCONFDIR}/povray/3.7")

# Upstream's own sources, compiled as upstream expects them: its include paths,
# its warnings silenced (not our code to fix).
add_library(povray_upstream OBJECT ${POVRAY_CORE_SOURCES} ${POVRAY_VFE_SOURCES} ${POVRAY_UNIX_SOURCES})
set(POVRAY_UPSTREAM_INCLUDE_DIRS
  "${CMAKE_BINARY_DIR}/generated"
  "${_up}/source" "${_up}/source/backend" "${_up}/source/base" "${_up}/source/frontend"
  "${_up}/vfe" "${_up}/vfe/unix" "${_up}/unix"
  "${PROJECT_SOURCE_DIR}/source")  # the patches include massscene/ headers
target_include_directories(povray_upstream PUBLIC ${POVRAY_UPSTREAM_INCLUDE_DIRS})
target_compile_definitions(povray_upstream PUBLIC
  HAVE_CONFIG_H
  POVLIBDIR="${POVRAY_LIBDIR}"
  POVCONFDIR="${POVRAY_CONFDIR}"
  POVCONFDIR_BACKWARD="${CMAKE_INSTALL_FULL_SYSCONFDIR}")
target_compile_options(povray_upstream PUBLIC -pipe -fno-enforce-eh-specs)
target_compile_options(povray_upstream PRIVATE -w)
target_link_libraries(povray_upstream PUBLIC
  Boost::thread Boost::date_time Boost::system
  PkgConfig::OPENEXR PNG::PNG JPEG::JPEG TIFF::TIFF ZLIB::ZLIB Threads::Threads)
if(POVRAY_WITH_SDL)
  target_include_directories(povray_upstream PUBLIC ${SDL_INCLUDE_DIR})
  target_link_libraries(povray_upstream PUBLIC ${SDL_LIBRARY})
endif()

# Linking an OBJECT library links its objects.
add_executable(povray)
target_link_libraries(povray PRIVATE povray_upstream)

# Installed in the usual Unix layout under CMAKE_INSTALL_PREFIX.
install(TARGETS povray RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY "${_up}/distribution/include/" DESTINATION "${CMAKE_INSTALL_DATADIR}/povray-3.7/include")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/" DESTINATION "${CMAKE_INSTALL_DATADIR}/povray-3.7/include")
install(FILES "${_up}/distribution/ini/povray.ini" "${_up}/unix/povray.conf"
        DESTINATION "${CMAKE_INSTALL_SYSCONFDIR}/povray/3.7")
install(FILES "${_up}/unix/povray.1" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
