# toyrun_discover_tests(TARGET LABELS l1 l2 ... [TIMEOUT seconds])
# Registers a GoogleTest executable's tests with CTest, each with every label given.
# gtest_discover_tests flattens a list-valued LABELS property (only the first label would
# survive), so the labels are set by a script CTest runs after the discovered tests are included.
include(GoogleTest)

function(toyrun_discover_tests target)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  gtest_discover_tests(${target} TEST_LIST ${target}_tests
                       PROPERTIES TIMEOUT ${ARG_TIMEOUT} DISCOVERY_TIMEOUT 30)
  list(JOIN ARG_LABELS ";" labels)
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
  file(WRITE ${script}
       "if(${target}_tests)\n"
       "  set_tests_properties(\${${target}_tests} PROPERTIES LABELS \"${labels}\")\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()
