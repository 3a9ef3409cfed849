# install/consumer (label install): the build installed into a folder, and a small project
# built against it with find_package(toyrun) (run.cmake). Needs the toyrun binary and every
# library built (the default target).
add_test(NAME install/consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWORK=${CMAKE_BINARY_DIR}/artifacts/install -DSOURCE=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
set_tests_properties(install/consumer PROPERTIES LABELS "install;gl" TIMEOUT 300)
