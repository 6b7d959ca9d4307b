# The checks upstream's unix/configure.ac makes, as CMake checks, in its order.
# Each result becomes a variable that cmake/config.h.in turns into a define;
# cmake/config-h.md says, define by define, what configure does and what we do.
# Nothing here is a hard-coded answer: a machine that differs gets a different
# config.h, as it would from configure.
include(CheckIncludeFileCXX)
include(CheckIncludeFiles)
include(CheckTypeSize)
include(CheckFunctionExists)
include(CheckLibraryExists)
include(CheckCXXSourceCompiles)
enable_language(C)  # autoconf's AC_CHECK_FUNCS/AC_CHECK_LIB are C link tests

set(CMAKE_REQUIRED_QUIET ON)

# AC_INIT: the package identity.
set(PACKAGE_BUGREPORT "unix-bugreports-2011@povray.org")

# AC_CANONICAL_BUILD / AC_CANONICAL_HOST: config.guess names the platform.
find_program(POVRAY_CONFIG_GUESS config.guess PATHS /usr/share/misc NO_DEFAULT_PATH)
if(POVRAY_CONFIG_GUESS)
  execute_process(COMMAND sh "${POVRAY_CONFIG_GUESS}" OUTPUT_VARIABLE POVRAY_BUILD_TRIPLET
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _guess_result)
endif()
if(NOT POVRAY_CONFIG_GUESS OR NOT _guess_result EQUAL 0 OR POVRAY_BUILD_TRIPLET STREQUAL "")
  # config.guess on Linux says CPU-VENDOR-linux-LIBC, VENDOR "pc" on x86 and
  # "unknown" elsewhere; the compiler's own target gives CPU and LIBC.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -dumpmachine OUTPUT_VARIABLE _machine
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REGEX MATCH "^([^-]+)-(.*-)?(linux-.*)$" _m "${_machine}")
  if(NOT _m)
    message(FATAL_ERROR "Cannot name the platform: install autotools-dev (config.guess) "
                        "or use a compiler whose -dumpmachine says CPU-...-linux-LIBC (got '${_machine}')")
  endif()
  set(_cpu "${CMAKE_MATCH_1}")
  set(_vendor unknown)
  if(_cpu MATCHES "^(x86_64|i[3-6]86)$")
    set(_vendor pc)
  endif()
  set(POVRAY_BUILD_TRIPLET "${_cpu}-${_vendor}-${CMAKE_MATCH_3}")
endif()

# AX_COMPILER_VENDOR / AX_COMPILER_VERSION: "gnu", "clang", ...; basename of
# the compiler and what -dumpversion prints.
string(TOLOWER "${CMAKE_CXX_COMPILER_ID}" POVRAY_COMPILER_VENDOR)
if(POVRAY_COMPILER_VENDOR STREQUAL "appleclang")
  set(POVRAY_COMPILER_VENDOR clang)
endif()
execute_process(COMMAND ${CMAKE_CXX_COMPILER} -dumpversion OUTPUT_VARIABLE _dumpversion
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
get_filename_component(_cxx_name "${CMAKE_CXX_COMPILER}" NAME)
set(POVRAY_COMPILER_VERSION "${_cxx_name}")
if(_dumpversion MATCHES "[0-9]")
  set(POVRAY_COMPILER_VERSION "${_cxx_name} ${_dumpversion}")
endif()

# AC_CHECK_HEADERS([stdlib.h]) pulls in AC_INCLUDES_DEFAULT's header checks.
check_include_files("stdlib.h;stdarg.h;string.h;float.h" STDC_HEADERS)
foreach(_h sys/types.h sys/stat.h stdlib.h string.h memory.h strings.h inttypes.h stdint.h unistd.h dlfcn.h)
  string(TOUPPER "HAVE_${_h}" _var)
  string(REGEX REPLACE "[/.]" "_" _var "${_var}")
  check_include_file_cxx("${_h}" ${_var})
endforeach()

# AC_CHECK_LIB([mkl],[sin]), ([m],[sin]), ([rt],[clock_gettime]); each found
# library joins the link of later checks, as configure's LIBS does.
find_package(Threads REQUIRED)
set(CMAKE_REQUIRED_LIBRARIES Threads::Threads)
check_library_exists(mkl sin "" HAVE_LIBMKL)
check_library_exists(m sin "" HAVE_LIBM)
check_library_exists(rt clock_gettime "" HAVE_LIBRT)
set(HAVE_PTHREAD ${CMAKE_USE_PTHREADS_INIT})
foreach(_lib mkl m rt)
  string(TOUPPER "HAVE_LIB${_lib}" _var)
  if(${_var})
    list(APPEND CMAKE_REQUIRED_LIBRARIES ${_lib})
    list(APPEND POVRAY_PROBED_LIBRARIES ${_lib})
  endif()
endforeach()

# AC_HEADER_TIME, AC_CHECK_HEADERS([time.h limits.h sys/resource.h sys/time.h unistd.h]).
check_include_files("sys/types.h;sys/time.h;time.h" TIME_WITH_SYS_TIME)
foreach(_h time.h limits.h sys/resource.h sys/time.h)
  string(TOUPPER "HAVE_${_h}" _var)
  string(REGEX REPLACE "[/.]" "_" _var "${_var}")
  check_include_file_cxx("${_h}" ${_var})
endforeach()

# AC_TYPE_SIZE_T, AC_STRUCT_TM, AC_CHECK_SIZEOF.
set(CMAKE_EXTRA_INCLUDE_FILES stddef.h)
check_type_size(size_t SIZEOF_SIZE_T LANGUAGE CXX)
unset(CMAKE_EXTRA_INCLUDE_FILES)
if(NOT HAVE_SIZEOF_SIZE_T)
  set(POVRAY_DEFINE_SIZE_T "unsigned int")
endif()
check_cxx_source_compiles("#include <sys/types.h>
#include <time.h>
int main() { struct tm t; int *p = &t.tm_sec; return !p; }" _tm_in_time_h)
if(NOT _tm_in_time_h)
  set(TM_IN_SYS_TIME 1)
endif()
check_type_size(int SIZEOF_INT LANGUAGE CXX)
check_type_size("long int" SIZEOF_LONG_INT LANGUAGE CXX)
check_type_size(float SIZEOF_FLOAT LANGUAGE CXX)

# vsnprintf is required; getcwd and readlink are needed by I/O restrictions.
check_function_exists(vsnprintf HAVE_VSNPRINTF)
if(NOT HAVE_VSNPRINTF)
  message(FATAL_ERROR "This system does not provide the C99 vsnprintf() function, which POV-Ray needs")
endif()
option(POVRAY_IO_RESTRICTIONS "POV-Ray's control of file I/O (configure's --disable-io-restrictions turns it off)" ON)
set(_io_restrictions ${POVRAY_IO_RESTRICTIONS})
check_function_exists(getcwd HAVE_GETCWD)
if(NOT HAVE_GETCWD)
  # configure then tries getenv("PWD") at run time; we do not run test programs.
  message(STATUS "getcwd missing: I/O restriction code will be disabled")
  set(_io_restrictions OFF)
endif()
if(_io_restrictions)
  check_function_exists(readlink HAVE_READLINK)
  if(NOT HAVE_READLINK)
    message(STATUS "readlink missing: I/O restriction code will be disabled")
    set(_io_restrictions OFF)
  endif()
endif()
if(_io_restrictions)
  set(IO_RESTRICTIONS_DISABLED 0)
  set(POVRAY_IO_MESSAGE enabled)
else()
  set(IO_RESTRICTIONS_DISABLED 1)
  set(POVRAY_IO_MESSAGE disabled)
endif()

foreach(_f nanosleep clock_gettime getrusage gettimeofday asinh)
  string(TOUPPER "HAVE_${_f}" _var)
  check_function_exists(${_f} ${_var})
endforeach()
if(NOT HAVE_ASINH)
  set(NEED_INVHYP 1)
endif()

# The radiosity octree's float tricks need 32-bit int and IEEE float; only
# where they are missing (or the mode is forced, as configure's environment
# variable does) does configure pick a C99 function and a mode for it.
set(POVRAY_FORCE_C99_RADIOSITY "" CACHE STRING
    "Force octree.cpp's C99_COMPATIBLE_RADIOSITY mode 1-4 (empty: as configure decides)")
unset(C99_COMPATIBLE_RADIOSITY)
if(NOT POVRAY_FORCE_C99_RADIOSITY STREQUAL "" OR NOT SIZEOF_INT EQUAL 4 OR NOT SIZEOF_FLOAT EQUAL 4)
  check_function_exists(copysign HAVE_COPYSIGN)
  if(NOT HAVE_COPYSIGN)
    message(FATAL_ERROR "Cannot find the 'copysign' function required for non-IEEE platforms")
  endif()
  set(_modes 2 ilogbf 4 ilogb 1 logbf 3 logb)
  while(_modes AND NOT DEFINED C99_COMPATIBLE_RADIOSITY)
    list(POP_FRONT _modes _mode _function)
    if(POVRAY_FORCE_C99_RADIOSITY STREQUAL "" OR POVRAY_FORCE_C99_RADIOSITY STREQUAL _mode)
      string(TOUPPER "HAVE_${_function}" _var)
      check_function_exists(${_function} ${_var})
      if(${_var})
        set(C99_COMPATIBLE_RADIOSITY ${_mode})
      elseif(NOT POVRAY_FORCE_C99_RADIOSITY STREQUAL "")
        message(FATAL_ERROR "${_function} not found (POVRAY_FORCE_C99_RADIOSITY=${_mode})")
      endif()
    endif()
  endwhile()
  if(NOT DEFINED C99_COMPATIBLE_RADIOSITY)
    message(FATAL_ERROR "Cannot find a 'logb' or equivalent function required for non-IEEE platforms "
                        "(or POVRAY_FORCE_C99_RADIOSITY='${POVRAY_FORCE_C99_RADIOSITY}' is not 1-4)")
  endif()
endif()

# Built-in features: image formats (all four libraries are required here).
set(POVRAY_IMG_FORMATS "gif tga iff ppm pgm hdr png jpeg tiff openexr")
set(POVRAY_MISSING_IMG_FORMATS "-")

unset(CMAKE_REQUIRED_LIBRARIES)
unset(CMAKE_REQUIRED_QUIET)
