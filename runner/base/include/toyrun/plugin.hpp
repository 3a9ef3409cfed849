// Loading one of toyrun's plugins (the OpenImageIO and FFmpeg modules, kept out of the process
// until a format needs them: linking them costs start-up time): where each is looked for, and
// one dlopen loop that says what every candidate answered.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace toyrun {

struct PluginSpec {
  const char* what = "";       // "the OpenImageIO plugin", for the message
  const char* file_name = "";  // "libtoyrun_oiio.so"
  const char* env_var = "";    // "TOYRUN_OIIO_PLUGIN": its value, when set, is the only path tried
};

// Where `spec`'s file is looked for, in order: the variable's value alone when set; else beside
// the running executable (the build tree's bin/), in ../lib/toyrun/ from it (an installed
// toyrun), and in the library folder the build was configured to install into (a program that
// links the installed libraries).
std::vector<std::string> plugin_candidates(const PluginSpec& spec);

// Opens the first candidate for which `bind` (given the dlopen handle: it looks up the symbols
// and checks the ABI version) returns an empty string; the handle then stays open for the life
// of the process. Returns that handle, or nullptr with `error` set to a message naming every
// candidate and what it answered.
void* open_plugin(const PluginSpec& spec, const std::function<std::string(void* handle)>& bind,
                  std::string& error);

}  // namespace toyrun
