cmake_minimum_required(VERSION 3.20)
project(povray_mass LANGUAGES CXX)

# Mass-scene POV-Ray: pinned upstream POV-Ray 3.7.0.10 + patches/ + our code.
#   cmake -S . -B build -G Ninja && cmake --build build && ctest --test-dir build

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Same optimisation as Debian's povray package, so renders match it: -O3,
# asserts kept, and neither -ffast-math nor -march=native.
set(CMAKE_CXX_FLAGS_RELEASE "-O3" CACHE STRING "Release flags" FORCE)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # base_dir makes paths relative, so every build directory shares one cache.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${CCACHE_PROGRAM})
endif()

option(POVRAY_WITH_SDL "Build the SDL preview display (needs libsdl1.2-dev)" OFF)

include(GNUInstallDirs)
include(CTest)
include(cmake/Upstream.cmake)
include(cmake/PovrayTarget.cmake)

# The engine, independent of POV-Ray, and its binding to POV-Ray's parser.
add_subdirectory(source/massscene)
add_subdirectory(source/backend)
target_link_libraries(povray PRIVATE massscene_pov massscene)

if(BUILD_TESTING AND EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
