# Sanitizer and fuzzing builds (scripts/ci/sanitize.sh and scripts/ci/fuzz-smoke.sh use them).
#
# TOYRUN_SANITIZE=ON: everything is compiled and linked with AddressSanitizer and
#   UndefinedBehaviorSanitizer. UBSan's vptr check needs RTTI in every class it sees, and Debian's
#   glslang is built without it (the link fails on its typeinfo), so vptr is off.
# TOYRUN_FUZZ=ON (clang only; implies TOYRUN_SANITIZE): every object also gets libFuzzer's
#   coverage instrumentation (-fsanitize=fuzzer-no-link, harmless in the other binaries, whose
#   sanitizer runtime provides the hooks), and tests/fuzz builds the libFuzzer targets.
# TOYRUN_TSAN=ON: ThreadSanitizer instead (scripts/ci/tsan.sh; not with the two above).
# With all off (the default) nothing here changes the build.
option(TOYRUN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOYRUN_TSAN "Build with ThreadSanitizer" OFF)
if(TOYRUN_TSAN)
  if(TOYRUN_SANITIZE OR TOYRUN_FUZZ)
    message(FATAL_ERROR "TOYRUN_TSAN does not combine with TOYRUN_SANITIZE or TOYRUN_FUZZ")
  endif()
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()
option(TOYRUN_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies TOYRUN_SANITIZE)" OFF)

if(TOYRUN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TOYRUN_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(TOYRUN_SANITIZE ON CACHE BOOL "" FORCE)
endif()

if(TOYRUN_SANITIZE)
  set(toyrun_sanitizers -fsanitize=address,undefined -fno-sanitize=vptr)
  add_compile_options(${toyrun_sanitizers} -fno-omit-frame-pointer)
  add_link_options(${toyrun_sanitizers})
endif()
if(TOYRUN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
