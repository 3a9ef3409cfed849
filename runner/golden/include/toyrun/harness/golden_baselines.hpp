// Accepted baselines of a golden (docs/golden.md, "Accepted baselines"): renders of other
// machines (llvmpipe on another CPU vendor, a GPU) that were accepted for a case besides its
// primary golden. They lie beside the primary golden, `t0.<tag>.png` next to `t0.png`, listed
// with the machine that drew each in the index `t0.baselines.json`. A render passes when it
// passes the case's checks against the primary or any accepted baseline.
#pragma once

#include <string>
#include <vector>

#include "toyrun/result.hpp"

namespace toyrun {

struct Baseline {
  std::string file;        // the file's name, in the primary golden's folder
  std::string renderer;    // GL_RENDERER of the context that drew it
  std::string cpu_vendor;  // /proc/cpuinfo vendor_id (CPUID) of the machine: GenuineIntel...
  std::string accepted;    // the UTC date it was accepted, YYYY-MM-DD
  std::string backend;     // egl / osmesa; may be empty

  // "t0.llvmpipe-llvm-15-0-6-256-bits.authenticamd.png (llvmpipe (LLVM 15.0.6, 256 bits) on
  // AuthenticAMD, accepted 2026-12-18)"
  std::string describe() const;
};

struct BaselineIndex {
  std::vector<Baseline> baselines;
};

// golden/x/64x64/t0.png -> golden/x/64x64/t0.baselines.json
std::string baseline_index_path(const std::string& golden_path);

// Strict: unknown fields, a missing or mistyped field, a date that is not YYYY-MM-DD, a file that
// is not `<golden stem>.<tag><golden extension>` in the golden's folder, or a file listed twice
// are errors (ErrorKind::kInput) naming `path` and the field: "PATH: baselines[0].file: ...".
Result<BaselineIndex> parse_baseline_index(const std::string& text, const std::string& path,
                                           const std::string& golden_path);
// The index of a golden; an empty index when the golden has none.
Result<BaselineIndex> load_baseline_index(const std::string& golden_path);
std::string baseline_index_json(const BaselineIndex& index);

// A file-name part for a machine: the renderer and CPU vendor lowercased, every run of other
// characters than letters and digits one '-', each part at most 40 characters:
// "llvmpipe-llvm-15-0-6-256-bits.authenticamd".
std::string baseline_tag(const std::string& renderer, const std::string& cpu_vendor);
// The file of an accepted baseline with `tag` for the golden: t0.png -> t0.<tag>.png.
std::string baseline_file_name(const std::string& golden_path, const std::string& tag);
// The entry accepted for this machine (same renderer and CPU vendor), or -1.
int find_machine_baseline(const BaselineIndex& index, const std::string& renderer,
                          const std::string& cpu_vendor);

// The vendor_id line of /proc/cpuinfo text; empty when there is none.
std::string cpu_vendor_from_cpuinfo(const std::string& text);
// This machine's CPU vendor: /proc/cpuinfo, else CPUID (x86), else "unknown".
std::string cpu_vendor();
// Today's date in UTC, YYYY-MM-DD.
std::string utc_date_today();

}  // namespace toyrun
