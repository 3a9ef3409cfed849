// bench and stress --sweep values: parse_sweep over up to four NUL-separated flags, the define
// check every value passes, the configuration count and (when small) the product built from it.
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "toyrun/harness/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = toyrun_fuzz::as_text(data, size);
  std::vector<toyrun::SweepAxis> axes;
  size_t start = 0;
  while (axes.size() < 4 && start <= text.size()) {
    size_t end = text.find('\0', start);
    if (end == std::string::npos) end = text.size();
    auto axis = toyrun::parse_sweep(text.substr(start, end - start));
    if (axis) {
      if (axis->values.empty()) __builtin_trap();
      for (const std::string& v : axis->values) {
        // What parse_sweep accepts becomes a #define line: one line, no final backslash.
        if (!toyrun::check_define({axis->name, v}, "fuzz")) __builtin_trap();
        if (v.find_first_of("\r\n") != std::string::npos) __builtin_trap();
      }
      axes.push_back(std::move(axis).value());
    } else if (axis.error().message.empty()) {
      __builtin_trap();  // an error must say what is wrong
    }
    start = end + 1;
  }
  auto count = toyrun::count_configs(axes, 2, 1);
  if (!count) {
    if (count.error().kind != toyrun::ErrorKind::kUsage) __builtin_trap();
    return 0;
  }
  if (*count > toyrun::kMaxSweepConfigs) __builtin_trap();
  if (*count <= 256) {
    auto configs = toyrun::expand_configs({{"BASE", "1"}}, axes, {{8, 4}, {4, 2}}, {1});
    if (!configs || configs->size() != *count) __builtin_trap();
  }
  if (!toyrun::check_stress_sweeps(axes) && *count <= 256) __builtin_trap();
  return 0;
}
