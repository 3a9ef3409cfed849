# base: what every library uses and that knows no GLSL, image or GL.
toyrun_library(base
  SOURCES src/confine.cpp src/folder_lock.cpp src/input_file.cpp src/plugin.cpp src/result.cpp
          src/strict_number.cpp src/terminal_text.cpp src/watchdog.cpp
  PUBLIC Threads::Threads
  PRIVATE ${CMAKE_DL_LIBS}
  TESTS src/confine_test.cpp src/folder_lock_test.cpp src/input_file_test.cpp src/result_test.cpp
        src/strict_number_test.cpp src/terminal_text_test.cpp src/watchdog_test.cpp)
# Where an installed toyrun keeps its plugins, for programs that link the installed libraries.
target_compile_definitions(toyrun_base PRIVATE
  TOYRUN_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/toyrun")
