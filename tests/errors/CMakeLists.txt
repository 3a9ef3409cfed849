# Exact-text error tests (labels errors, cli): each case of cases.json runs toyrun on a bad input
# and must print exactly cases/NAME.expect on stderr and exit with its code.
set(error_cases ${CMAKE_CURRENT_SOURCE_DIR}/cases.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${error_cases})
file(READ ${error_cases} error_doc)
string(JSON error_count LENGTH "${error_doc}" cases)
math(EXPR error_last "${error_count} - 1")
foreach(i RANGE ${error_last})
  string(JSON name GET "${error_doc}" cases ${i} name)
  add_test(NAME errors/${name}
           COMMAND ${CMAKE_COMMAND} -DTOYRUN=$<TARGET_FILE:toyrun>
                   -DCASES=${CMAKE_CURRENT_SOURCE_DIR} -DNAME=${name}
                   -DWORK=${CMAKE_BINARY_DIR}/artifacts/errors
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_error_case.cmake)
  set_tests_properties(errors/${name} PROPERTIES LABELS "errors;cli;gl" TIMEOUT 60)
endforeach()
