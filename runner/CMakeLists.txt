# The render core, as libraries lowest first; each links only the ones below it:
#
#   base      results, strict numbers, file reads, confinement, terminal text, time limits
#   glsl      GLSL text: sources and directives, scanning, prelude, diagnostics, glslang
#             validation, macro expansion, knobs, the compile policy            (base)
#   webgl     WebGL's limits and the WebGL2 rewrites on GLSL text               (glsl)
#   image     images, PNG/OpenImageIO I/O, point clouds, .bin volumes           (base)
#   compare   image metrics and FLIP                                            (image)
#   scene     scenes and passes, JSON exports, uniforms, pass names, frame
#             memory, built-in assets, the compile pipeline                     (webgl, image)
#   media     video and audio through FFmpeg, the audio texture's analyser      (image)
#   gl        contexts (EGL, OSMesa), the renderer (video and audio channels
#             through media), sessions                                         (scene, media)
#   render    render specs and jobs, input timelines, info, contact sheets,
#             sound, scene export: the use cases the front ends call            (gl, media)
#
# then the harness, which judges renders through a caller-owned Session and never creates a
# context:
#
#   workers   worker processes (crash and hang isolation), batches, diagnostics as JSON (core)
#   golden    golden manifests, checks, baselines, the suite runner, reports, shards, report
#             merge, the review page                                            (workers)
#   bench     bench, sweeps, stress, bench reports and plots                    (golden)
#
# and the front ends, cli and viewer. toyrun_core is all of the core and toyrun_harness all of
# the harness, for the front ends and the tests.
include(${PROJECT_SOURCE_DIR}/cmake/ToyrunLibrary.cmake)
if(TOYRUN_BUILD_TESTS)
  add_executable(core_tests)
  add_executable(harness_tests)
endif()

add_subdirectory(base)
add_subdirectory(glsl)
add_subdirectory(webgl)
add_subdirectory(image)
add_subdirectory(compare)
add_subdirectory(scene)
add_subdirectory(media)
add_subdirectory(gl)
add_subdirectory(render)

add_library(toyrun_core INTERFACE)
add_library(toyrun::core ALIAS toyrun_core)
target_link_libraries(toyrun_core INTERFACE toyrun_render toyrun_compare)
set_target_properties(toyrun_core PROPERTIES EXPORT_NAME core)
install(TARGETS toyrun_core EXPORT toyrunTargets)

if(TOYRUN_BUILD_TESTS)
  target_link_libraries(core_tests PRIVATE toyrun_core PkgConfig::SPNG GTest::gtest
                                           GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(core_tests PRIVATE
    TOYRUN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  toyrun_discover_tests(core_tests LABELS unit TIMEOUT 60)
endif()

add_subdirectory(workers)
add_subdirectory(golden)
add_subdirectory(bench)

add_library(toyrun_harness INTERFACE)
add_library(toyrun::harness ALIAS toyrun_harness)
target_link_libraries(toyrun_harness INTERFACE toyrun_bench)
set_target_properties(toyrun_harness PROPERTIES EXPORT_NAME harness)
install(TARGETS toyrun_harness EXPORT toyrunTargets)

if(TOYRUN_BUILD_TESTS)
  target_link_libraries(harness_tests PRIVATE toyrun_harness GTest::gtest GTest::gtest_main
                                              nlohmann_json::nlohmann_json)
  target_compile_definitions(harness_tests PRIVATE
    TOYRUN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  toyrun_discover_tests(harness_tests LABELS unit TIMEOUT 60)
endif()

add_subdirectory(cli)
add_subdirectory(python)
if(TOYRUN_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()

# The CMake package (find_package(toyrun): toyrun::core, toyrun::harness and each library) and
# the pkg-config file (toyrun.pc: the core), for programs that link an installed toyrun.
include(CMakePackageConfigHelpers)
set(toyrun_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/toyrun)
install(EXPORT toyrunTargets NAMESPACE toyrun:: DESTINATION ${toyrun_cmake_dir} COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/toyrunConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/toyrunConfig.cmake INSTALL_DESTINATION ${toyrun_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/toyrunConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/toyrunConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/toyrunConfigVersion.cmake
        DESTINATION ${toyrun_cmake_dir} COMPONENT dev)
configure_file(${PROJECT_SOURCE_DIR}/cmake/toyrun.pc.in ${CMAKE_CURRENT_BINARY_DIR}/toyrun.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/toyrun.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)
