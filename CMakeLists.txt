cmake_minimum_required(VERSION 3.22)
project(toyrun VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Every binary and the OpenImageIO plugin land in one folder, so the plugin is found beside the
# executable that opens it.
# ccache, when installed (scripts/install-deps.sh installs it), caches every compile: a second
# build, the sanitizer copies and a clean clone on the same machine reuse the first's objects
# (paths are hashed relative to the source folder, so another clone's build/ hits too).
find_program(TOYRUN_CCACHE ccache)
if(TOYRUN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(toyrun_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${TOYRUN_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${toyrun_launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${toyrun_launcher})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TOYRUN_BUILD_TESTS "Build the tests" ON)
option(TOYRUN_BUILD_VIEWER "Build the GLFW viewer" ON)
option(TOYRUN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TOYRUN_BUILD_PYTHON "Build the Python module (runner/python) when pybind11 is found" ON)
# The Python module is a shared object linking the core's static libraries: their code is
# position-independent (-fPIC; the default -fPIE code cannot go into a shared object).
if(TOYRUN_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
# Debian's OpenImageIO CMake config names a missing /usr/include/opencv4; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# FFmpeg for video output (runner/media/video_plugin, dlopened like OpenImageIO).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale
                  libswresample)
find_package(glslang CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)
if(TOYRUN_BUILD_VIEWER)
  find_package(glfw3 CONFIG REQUIRED)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# CI builds (the CI variable is set) treat warnings as errors; elsewhere they stay warnings, so a
# newer compiler's new warning does not stop a user's build.
if(DEFINED ENV{CI})
  set(toyrun_werror_default ON)
else()
  set(toyrun_werror_default OFF)
endif()
option(TOYRUN_WERROR "Treat compiler warnings as errors" ${toyrun_werror_default})
# The default build prints no warning. GCC 12 reports a false -Wrestrict (GCC bug 105329) on
# `"literal" + std::string&&` inlined at -O2 (libstdc++ implements it as an insert at 0): append
# to the string instead (`s += ...`, `std::to_string(n).insert(0, 1, 'f')`), as the code does.
if(TOYRUN_WERROR)
  add_compile_options(-Werror)
endif()
include(${PROJECT_SOURCE_DIR}/cmake/ToyrunSanitize.cmake)

if(TOYRUN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
  include(ToyrunTesting)
endif()

add_subdirectory(runner)
if(TOYRUN_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# A measurement aid of docs/compile-time.md, not part of toyrun and not built by default:
# `cmake --build build --target llvm_opts_preload` writes build/llvm_opts_preload.so, which passes
# LLVM command-line options to llvmpipe through LD_PRELOAD (scripts/measure/llvm_opts_preload.c).
add_library(llvm_opts_preload MODULE EXCLUDE_FROM_ALL scripts/measure/llvm_opts_preload.c)
set_target_properties(llvm_opts_preload PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
                                                              ${PROJECT_BINARY_DIR})
target_link_libraries(llvm_opts_preload PRIVATE ${CMAKE_DL_LIBS})
