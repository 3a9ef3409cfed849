# media: video through FFmpeg's libraries, in a plugin loaded only when a video is written.
toyrun_library(media
  SOURCES src/video.cpp src/audio_texture.cpp
  TESTS src/audio_texture_test.cpp src/video_test.cpp
  PUBLIC toyrun_image
  PRIVATE ${CMAKE_DL_LIBS})

add_library(toyrun_video MODULE video_plugin/video_plugin.cpp video_plugin/media_read.cpp)
target_include_directories(toyrun_video PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(toyrun_video PRIVATE PkgConfig::FFMPEG)
set_target_properties(toyrun_video PROPERTIES PREFIX "lib" OUTPUT_NAME toyrun_video)
add_dependencies(toyrun_media toyrun_video)
install(TARGETS toyrun_video LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/toyrun)
# video_test reads a committed stream (tests/webgl/probes/media/a/testcard_bt709.webm).
set_source_files_properties(src/video_test.cpp TARGET_DIRECTORY core_tests PROPERTIES COMPILE_DEFINITIONS
                            TOYRUN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
