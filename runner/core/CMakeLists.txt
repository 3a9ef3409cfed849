# The render core: sources and directives, prelude, validation and diagnostics, scenes and passes,
# inputs, contexts, the renderer, image I/O and metrics. It knows no command line, manifest or
# report. Every module is one .cpp (+ its _test.cpp beside it when it needs no GL).
add_library(toyrun_core STATIC
  src/builtin_assets.cpp
  src/channel.cpp
  src/channel_loader.cpp
  src/compile_pipeline.cpp
  src/contact_sheet.cpp
  src/compile_policy.cpp
  src/context.cpp
  src/diagnostics.cpp
  src/egl_context.cpp
  src/flip.cpp
  src/frame_memory.cpp
  src/gl_api.cpp
  src/glsl_scan.cpp
  src/image.cpp
  src/image_io.cpp
  src/input_file.cpp
  src/input_timeline.cpp
  src/knobs.cpp
  src/metrics.cpp
  src/mipmap.cpp
  src/osmesa_context.cpp
  src/pass_output.cpp
  src/point_cloud.cpp
  src/prelude.cpp
  src/render_job.cpp
  src/renderer.cpp
  src/renderer_compile.cpp
  src/renderer_textures.cpp
  src/result.cpp
  src/confine.cpp
  src/scene.cpp
  src/scene_json.cpp
  src/scene_export.cpp
  src/session.cpp
  src/sound.cpp
  src/shader_info.cpp
  src/source.cpp
  src/strict_number.cpp
  src/terminal_text.cpp
  src/uniforms.cpp
  src/validate.cpp
  src/video.cpp
  src/watchdog.cpp
  src/webgl_semantics.cpp)
target_include_directories(toyrun_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(toyrun_core PRIVATE TOYRUN_VERSION="${PROJECT_VERSION}")
target_link_libraries(toyrun_core
  PRIVATE PkgConfig::SPNG
          glslang::glslang glslang::glslang-default-resource-limits
          nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
  PUBLIC Threads::Threads)

# OpenImageIO is loaded only when a format other than PNG needs it: linking it costs 0.3 s of
# process start-up (it pulls in ~260 libraries), so it lives in a module the core dlopens.
add_library(toyrun_oiio MODULE oiio_plugin/oiio_plugin.cpp)
target_include_directories(toyrun_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(toyrun_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(toyrun_oiio PROPERTIES PREFIX "lib" OUTPUT_NAME toyrun_oiio)
add_dependencies(toyrun_core toyrun_oiio)

# FFmpeg likewise: loaded only when a video is written or read (render -o out.mp4).
add_library(toyrun_video MODULE video_plugin/video_plugin.cpp)
target_include_directories(toyrun_video PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(toyrun_video PRIVATE PkgConfig::FFMPEG)
set_target_properties(toyrun_video PROPERTIES PREFIX "lib" OUTPUT_NAME toyrun_video)
add_dependencies(toyrun_core toyrun_video)

if(TOYRUN_BUILD_TESTS)
  add_executable(core_tests
    src/channel_test.cpp
    src/compile_policy_test.cpp
    src/contact_sheet_test.cpp
    src/diagnostics_test.cpp
    src/flip_test.cpp
    src/frame_memory_test.cpp
    src/glsl_scan_test.cpp
    src/image_io_test.cpp
    src/image_test.cpp
    src/input_file_test.cpp
    src/input_timeline_test.cpp
    src/knobs_test.cpp
    src/metrics_test.cpp
    src/mipmap_test.cpp
    src/pass_output_test.cpp
    src/perturb_test.cpp
    src/point_cloud_test.cpp
    src/prelude_test.cpp
    src/render_job_test.cpp
    src/result_test.cpp
    src/scene_export_test.cpp
    src/scene_json_test.cpp
    src/scene_test.cpp
    src/confine_test.cpp
    src/sound_test.cpp
    src/source_test.cpp
    src/strict_number_test.cpp
    src/terminal_text_test.cpp
    src/uniforms_test.cpp
    src/validate_test.cpp
    src/webgl_semantics_test.cpp)
  target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(core_tests PRIVATE toyrun_core GTest::gtest GTest::gtest_main
                                           nlohmann_json::nlohmann_json)
  target_compile_definitions(core_tests PRIVATE
    TOYRUN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  toyrun_discover_tests(core_tests LABELS unit TIMEOUT 60)
endif()
