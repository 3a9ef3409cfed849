# Viewer tests. viewer_unit_tests (label viewer;unit): controls, keyboard texture, cursor mapping
# and the inotify watcher, no window. viewer_tests (label viewer;gl): `toyrun view` for real,
# each test under its own Xvfb (started by the test on a free display number).
if(TOYRUN_BUILD_VIEWER)
  add_executable(viewer_unit_tests viewer_unit_test.cpp)
  target_link_libraries(viewer_unit_tests PRIVATE toyrun_viewer test_support GTest::gtest_main)
  toyrun_discover_tests(viewer_unit_tests LABELS viewer unit TIMEOUT 60)

  add_executable(viewer_tests live_reload_test.cpp controls_test.cpp record_test.cpp viewer_process.cpp viewer_run.cpp)
  target_link_libraries(viewer_tests PRIVATE test_support GTest::gtest_main)
  add_dependencies(viewer_tests toyrun)
  toyrun_discover_tests(viewer_tests LABELS viewer gl TIMEOUT 180)
endif()
