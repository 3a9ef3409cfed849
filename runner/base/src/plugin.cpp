#include "toyrun/plugin.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>

#ifndef TOYRUN_PLUGIN_INSTALL_DIR
#define TOYRUN_PLUGIN_INSTALL_DIR ""
#endif

namespace toyrun {
namespace {

std::string exe_dir() {
  char buffer[4096];
  ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return "";
  std::string exe(buffer, static_cast<size_t>(n));
  size_t slash = exe.find_last_of('/');
  return slash == std::string::npos ? "" : exe.substr(0, slash);
}

}  // namespace

std::vector<std::string> plugin_candidates(const PluginSpec& spec) {
  if (const char* env = std::getenv(spec.env_var); env != nullptr && *env != '\0') return {env};
  std::vector<std::string> out;
  if (std::string dir = exe_dir(); !dir.empty()) {
    out.push_back(dir + "/" + spec.file_name);
    out.push_back(dir + "/../lib/toyrun/" + spec.file_name);
  }
  if (const std::string installed = TOYRUN_PLUGIN_INSTALL_DIR; !installed.empty()) {
    out.push_back(installed + "/" + spec.file_name);
  }
  return out;
}

void* open_plugin(const PluginSpec& spec, const std::function<std::string(void* handle)>& bind,
                  std::string& error) {
  std::string tried;
  for (const std::string& candidate : plugin_candidates(spec)) {
    void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      tried += "\n  " + candidate + ": " + (why != nullptr ? why : "cannot open");
      continue;
    }
    const std::string problem = bind(handle);
    if (problem.empty()) return handle;
    tried += "\n  " + candidate + ": " + problem;
    dlclose(handle);
  }
  if (tried.empty()) tried = "\n  (no candidate path: /proc/self/exe is unreadable)";
  error = std::string(spec.what) + " " + spec.file_name + " could not be loaded (set " +
          spec.env_var + " to its path); tried:" + tried;
  return nullptr;
}

}  // namespace toyrun
