# Golden-image tests (labels golden and gl).
#
# * One CTest test per manifest case, named golden/<case>, each running
#   `toyrun test <manifests> --case <case>` with its own TIMEOUT, so a hanging case fails alone.
#   The case list comes from `toyrun test --list` when ctest starts (discover_cases.cmake), so a
#   clean clone needs nothing generated and an edited manifest is picked up without re-running
#   CMake.
# * golden/softpipe, golden/softpipe_800x450: the course cases on Mesa's softpipe (GALLIUM_DRIVER=softpipe), an
#   independent rasterizer, against the same goldens: a driver change nobody sees must pass.
# * GoldenMutations (golden_tests): noticeable shader changes must fail.
# * GoldenCli (golden_tests): bad input is reported and the run goes on.
set(golden_manifests ${CMAKE_CURRENT_SOURCE_DIR})
set(golden_case_timeout 60)

file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/discover_cases.cmake CONTENT "
set(toyrun \"$<TARGET_FILE:toyrun>\")
if(NOT EXISTS \"\${toyrun}\")
  add_test(golden/discovery \"${CMAKE_COMMAND}\" -E echo \"build toyrun first\")
  set_tests_properties(golden/discovery PROPERTIES LABELS golden WILL_FAIL TRUE)
  return()
endif()
execute_process(COMMAND \"\${toyrun}\" test \"${golden_manifests}\" --list
                WORKING_DIRECTORY \"${PROJECT_SOURCE_DIR}\"
                OUTPUT_VARIABLE cases RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  add_test(golden/manifest \"\${toyrun}\" test \"${golden_manifests}\" --list)
  set_tests_properties(golden/manifest PROPERTIES LABELS golden
                       WORKING_DIRECTORY \"${PROJECT_SOURCE_DIR}\")
endif()
string(REPLACE \"\\n\" \";\" cases \"\${cases}\")
foreach(case IN LISTS cases)
  if(case STREQUAL \"\")
    continue()
  endif()
  add_test(golden/\${case} \"\${toyrun}\" test \"${golden_manifests}\" --case \${case}
           --artifacts \"${CMAKE_BINARY_DIR}/artifacts/golden\")
  set_tests_properties(golden/\${case} PROPERTIES LABELS \"golden;gl\" TIMEOUT ${golden_case_timeout}
                       WORKING_DIRECTORY \"${PROJECT_SOURCE_DIR}\")
endforeach()
")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/discover_cases.cmake)

add_test(NAME golden/softpipe
         COMMAND toyrun test ${CMAKE_CURRENT_SOURCE_DIR}/course.golden.json
                 --filter "*/160x90/*" --require-renderer softpipe -q
                 --artifacts ${CMAKE_BINARY_DIR}/artifacts/golden-softpipe
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(golden/softpipe PROPERTIES LABELS "golden;gl" TIMEOUT 300
                     ENVIRONMENT "GALLIUM_DRIVER=softpipe")

# softpipe at full size takes about 8 s a frame (more on a loaded machine, past the manifests'
# 10 s limit): one time and one backend of each scene, with a longer limit.
add_test(NAME golden/softpipe_800x450
         COMMAND toyrun test ${CMAKE_CURRENT_SOURCE_DIR}/course.golden.json
                 --filter "*/800x450/t0/egl" --require-renderer softpipe -q --timeout 120
                 --artifacts ${CMAKE_BINARY_DIR}/artifacts/golden-softpipe
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(golden/softpipe_800x450 PROPERTIES LABELS "golden;gl" TIMEOUT 300
                     ENVIRONMENT "GALLIUM_DRIVER=softpipe")

add_executable(golden_tests bad_input_test.cpp baselines_test.cpp chaos_check_test.cpp
                            isolation_test.cpp mutation_test.cpp review_cli_test.cpp
                            select_cli_test.cpp update_lock_test.cpp)
target_link_libraries(golden_tests PRIVATE test_support GTest::gtest_main)
add_dependencies(golden_tests toyrun)
toyrun_discover_tests(golden_tests LABELS golden gl TIMEOUT 300)

# The lecture's scenes (lecture.golden.json, 320x180) on softpipe: the shadow maps on both
# backends, ssao and the reflections on EGL (OSMesa gives the same pixels). baked_light is left
# out: its 64 shadow rays a pixel take softpipe 85 s a frame (it passed once by hand,
# docs/golden-tolerances.md).
add_test(NAME golden/softpipe_lecture
         COMMAND toyrun test ${CMAKE_CURRENT_SOURCE_DIR}/lecture.golden.json
                 --filter "shadow_map/*" --filter "pcf*" --filter "ssao/*/egl"
                 --filter "reflections*/egl"
                 --require-renderer softpipe -q --timeout 120
                 --artifacts ${CMAKE_BINARY_DIR}/artifacts/golden-softpipe
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(golden/softpipe_lecture PROPERTIES LABELS "golden;gl" TIMEOUT 300
                     ENVIRONMENT "GALLIUM_DRIVER=softpipe")
