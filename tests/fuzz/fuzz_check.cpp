// The compare-check parser (`toyrun compare --check`, METRIC[.CHANNEL][@THRESHOLD](<=|>=)VALUE).
#include "fuzz_support.hpp"
#include "toyrun/harness/golden_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto check = toyrun::parse_check_spec(toyrun_fuzz::as_text(data, size));
  if (check) {
    // parse_check_spec refuses an unsatisfiable or non-finite bound.
    if (!toyrun::check_bound(*check)) __builtin_trap();
    (void)check->describe();
  } else if (check.error().message.empty()) {
    __builtin_trap();
  }
  return 0;
}
