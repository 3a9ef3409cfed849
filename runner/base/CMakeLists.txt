# base: what every library uses and that knows no GLSL, image or GL.
toyrun_library(base
  SOURCES src/confine.cpp src/input_file.cpp src/result.cpp src/strict_number.cpp
          src/terminal_text.cpp src/watchdog.cpp
  PUBLIC Threads::Threads
  TESTS src/confine_test.cpp src/input_file_test.cpp src/result_test.cpp
        src/strict_number_test.cpp src/terminal_text_test.cpp)
