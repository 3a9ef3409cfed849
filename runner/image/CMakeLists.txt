# image: images in memory, PNG (libspng) and, through a plugin, OpenImageIO I/O, PLY point
# clouds, the site's .bin volumes.
toyrun_library(image
  SOURCES src/image.cpp src/image_io.cpp src/point_cloud.cpp src/temp_file.cpp
          src/volume.cpp
  PUBLIC toyrun_base
  PRIVATE PkgConfig::SPNG ${CMAKE_DL_LIBS}
  TESTS src/image_io_test.cpp src/image_test.cpp src/point_cloud_test.cpp
        src/volume_test.cpp)

# OpenImageIO is loaded only when a format other than PNG needs it: linking it costs 0.3 s of
# process start-up (it pulls in ~260 libraries), so it lives in a module image_io dlopens.
add_library(toyrun_oiio MODULE oiio_plugin/oiio_plugin.cpp)
target_include_directories(toyrun_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(toyrun_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(toyrun_oiio PROPERTIES PREFIX "lib" OUTPUT_NAME toyrun_oiio)
add_dependencies(toyrun_image toyrun_oiio)
install(TARGETS toyrun_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/toyrun)
