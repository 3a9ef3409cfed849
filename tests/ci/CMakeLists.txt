# The CI examples of docs/ci.md (docs/ci/*.yml) and the shard and merge commands they run, as far
# as a machine without those CIs can check them (labels ci, cli; nothing renders but
# ci/real_shards, label gl): check_ci.py.
# Needs python3 with PyYAML (Debian python3-yaml, in scripts/install-deps.sh).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "tests/ci: no python3, the CI example tests are not registered")
  return()
endif()
foreach(mode yaml auto merge)
  add_test(NAME ci/${mode}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ci.py ${mode}
                   $<TARGET_FILE:toyrun> ${PROJECT_SOURCE_DIR})
  set_tests_properties(ci/${mode} PROPERTIES LABELS "ci;cli" TIMEOUT 120)
endforeach()
# The same with real renders: the semantics manifest in 3 shards, then merged.
add_test(NAME ci/real_shards
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ci.py real
                 $<TARGET_FILE:toyrun> ${PROJECT_SOURCE_DIR})
set_tests_properties(ci/real_shards PROPERTIES LABELS "ci;cli;gl" TIMEOUT 300)
# The batch examples of docs/scale.md (docs/scale/: a Kubernetes Indexed Job, a Slurm array):
# check_scale.py, a dry run of each (--list) and a real 3-task run merged (label gl).
add_test(NAME ci/scale_examples
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_scale.py examples
                 $<TARGET_FILE:toyrun> ${PROJECT_SOURCE_DIR})
set_tests_properties(ci/scale_examples PROPERTIES LABELS "ci;cli" TIMEOUT 120)
add_test(NAME ci/scale_real
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_scale.py real
                 $<TARGET_FILE:toyrun> ${PROJECT_SOURCE_DIR})
set_tests_properties(ci/scale_real PROPERTIES LABELS "ci;cli;gl" TIMEOUT 300)
# The shape of runner/: file and folder sizes, no flag below the CLI (check_layout.py); and that
# the check refuses a fixture whose library names a flag.
add_test(NAME ci/layout COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py
                                ${PROJECT_SOURCE_DIR})
add_test(NAME ci/layout_detects_a_flag
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/layout_fixture)
set_tests_properties(ci/layout ci/layout_detects_a_flag PROPERTIES LABELS "ci;unit" TIMEOUT 60)
set_tests_properties(ci/layout_detects_a_flag PROPERTIES PASS_REGULAR_EXPRESSION
                     "names_a_flag.cpp:3: the flag --pass in a library below the CLI")
