# The render core: one static library every front end links. Sources are globbed so that each
# module is one .cpp (+ its _test.cpp beside it) with no list to edit.
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER core_sources EXCLUDE REGEX "_test\\.cpp$")

add_library(toyrun_core STATIC ${core_sources})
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

if(TOYRUN_BUILD_TESTS)
  file(GLOB core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*_test.cpp)
  add_executable(core_tests ${core_tests})
  target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(core_tests PRIVATE toyrun_core GTest::gtest GTest::gtest_main
                                           nlohmann_json::nlohmann_json)
  target_compile_definitions(core_tests PRIVATE
    TOYRUN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  toyrun_discover_tests(core_tests LABELS unit TIMEOUT 60)
endif()
