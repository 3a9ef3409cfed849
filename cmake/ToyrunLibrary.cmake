# toyrun_library(NAME SOURCES src/a.cpp ... [PUBLIC deps...] [PRIVATE deps...]
#                [TESTS src/a_test.cpp ...] [TEST_TARGET core_tests|harness_tests])
# One of toyrun's libraries: target toyrun_NAME (alias toyrun::NAME) from the folder's
# src/, public headers in include/toyrun/, private ones in src/. PUBLIC names the libraries
# below it that its headers use: a source that includes a header of a library it does not
# link does not compile, so the dependency direction is the linker's and the compiler's.
# TESTS (GL-free unit tests beside their sources) join one test executable (TEST_TARGET:
# core_tests for the core, harness_tests for the harness), which also sees the private headers.
# `cmake --install` installs the library and its public headers, exported as toyrun::NAME
# (cmake/toyrunConfig.cmake.in).
function(toyrun_library name)
  cmake_parse_arguments(ARG "" "TEST_TARGET" "SOURCES;PUBLIC;PRIVATE;TESTS" ${ARGN})
  if(NOT ARG_TEST_TARGET)
    set(ARG_TEST_TARGET core_tests)
  endif()
  add_library(toyrun_${name} STATIC ${ARG_SOURCES})
  add_library(toyrun::${name} ALIAS toyrun_${name})
  target_include_directories(toyrun_${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  set_target_properties(toyrun_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS toyrun_${name} EXPORT toyrunTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
  target_compile_definitions(toyrun_${name} PRIVATE TOYRUN_VERSION="${PROJECT_VERSION}")
  target_link_libraries(toyrun_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  if(TOYRUN_BUILD_TESTS)
    target_sources(${ARG_TEST_TARGET} PRIVATE ${ARG_TESTS})
    target_include_directories(${ARG_TEST_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  endif()
endfunction()
