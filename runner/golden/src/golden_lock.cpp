// lock_golden_folders (golden.hpp): `toyrun test --update` serialised per golden folder.
#include <filesystem>
#include <set>

#include "toyrun/harness/golden.hpp"

namespace toyrun {

Result<std::vector<FolderLock>> lock_golden_folders(
    const std::vector<GoldenCase>& cases,
    const std::function<void(const std::string& folder)>& on_wait) {
  std::set<std::string> folders;  // sorted: every process takes them in the same order
  for (const GoldenCase& c : cases) folders.insert(c.golden_dir);
  std::vector<FolderLock> locks;
  for (const std::string& folder : folders) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    auto lock = FolderLock::acquire(folder, [&] {
      if (on_wait) on_wait(folder);
    });
    if (!lock) return std::move(lock).error();
    locks.push_back(std::move(*lock));
  }
  return locks;
}

}  // namespace toyrun
