#include "toyrun/harness/golden_baselines.hpp"

#include <algorithm>
#include <cctype>
#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "toyrun/input_file.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>

#include <cstring>
#endif

namespace toyrun {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::set<std::string> kIndexFields = {"baselines", "comment"};
const std::set<std::string> kEntryFields = {"file",     "renderer", "cpu_vendor",
                                            "accepted", "backend",  "comment"};

Error index_error(const std::string& path, const std::string& field, const std::string& message) {
  return make_error(ErrorKind::kInput, path + ": " + (field.empty() ? "" : field + ": ") + message);
}

bool is_date(const std::string& s) {
  if (s.size() != 10 || s[4] != '-' || s[7] != '-') return false;
  for (size_t i : {0, 1, 2, 3, 5, 6, 8, 9}) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  }
  const int month = std::stoi(s.substr(5, 2)), day = std::stoi(s.substr(8, 2));
  return month >= 1 && month <= 12 && day >= 1 && day <= 31;
}

std::string slug(const std::string& text) {
  std::string out;
  bool dash = false;
  for (unsigned char ch : text) {
    if (std::isalnum(ch)) {
      if (dash && !out.empty()) out += '-';
      dash = false;
      out += static_cast<char>(std::tolower(ch));
    } else {
      dash = true;
    }
    if (out.size() >= 40) break;
  }
  return out.empty() ? "unknown" : out;
}

}  // namespace

std::string Baseline::describe() const {
  return file + " (" + renderer + " on " + cpu_vendor + ", accepted " + accepted + ")";
}

std::string baseline_index_path(const std::string& golden_path) {
  return fs::path(golden_path).replace_extension(".baselines.json").string();
}

Result<BaselineIndex> parse_baseline_index(const std::string& text, const std::string& path,
                                           const std::string& golden_path) {
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) return index_error(path, "", "JSON syntax error");
  if (!doc.is_object()) return index_error(path, "", "expected an object with \"baselines\"");
  for (const auto& [key, v] : doc.items()) {
    if (!kIndexFields.count(key)) {
      return index_error(path, key, "unknown field (expected baselines or comment)");
    }
  }
  if (!doc.contains("baselines") || !doc["baselines"].is_array()) {
    return index_error(path, "baselines", "missing or not an array");
  }
  const fs::path golden(golden_path);
  const std::string stem = golden.stem().string() + ".", ext = golden.extension().string();
  BaselineIndex index;
  std::set<std::string> files;
  for (size_t i = 0; i < doc["baselines"].size(); ++i) {
    const json& e = doc["baselines"][i];
    const std::string field = "baselines[" + std::to_string(i) + "]";
    if (!e.is_object()) return index_error(path, field, "expected an object");
    for (const auto& [key, v] : e.items()) {
      if (!kEntryFields.count(key)) {
        return index_error(path, field + "." + key,
                           "unknown field (expected file, renderer, cpu_vendor, accepted, "
                           "backend or comment)");
      }
    }
    Baseline b;
    for (const auto& [key, out] :
         std::vector<std::pair<const char*, std::string*>>{{"file", &b.file},
                                                           {"renderer", &b.renderer},
                                                           {"cpu_vendor", &b.cpu_vendor},
                                                           {"accepted", &b.accepted}}) {
      if (!e.contains(key) || !e[key].is_string() || e[key].get<std::string>().empty()) {
        return index_error(path, field + "." + key, "missing or not a non-empty string");
      }
      *out = e[key].get<std::string>();
    }
    if (e.contains("backend")) {
      if (!e["backend"].is_string()) {
        return index_error(path, field + ".backend", "expected a string");
      }
      b.backend = e["backend"].get<std::string>();
    }
    const bool plain = std::all_of(b.file.begin(), b.file.end(), [](unsigned char ch) {
      return std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.';
    });
    if (!plain || b.file.size() <= stem.size() + ext.size() ||
        b.file.compare(0, stem.size(), stem) != 0 ||
        b.file.compare(b.file.size() - ext.size(), ext.size(), ext) != 0) {
      return index_error(path, field + ".file",
                         "'" + b.file + "' is not a file name " + stem + "<tag>" + ext +
                             " beside the golden (letters, digits, _ - .)");
    }
    if (!files.insert(b.file).second) {
      return index_error(path, field + ".file", "'" + b.file + "' is listed twice");
    }
    if (!is_date(b.accepted)) {
      return index_error(path, field + ".accepted",
                         "'" + b.accepted + "' is not a date YYYY-MM-DD");
    }
    index.baselines.push_back(std::move(b));
  }
  return index;
}

Result<BaselineIndex> load_baseline_index(const std::string& golden_path) {
  const std::string path = baseline_index_path(golden_path);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return BaselineIndex{};
  auto text = read_input_file(path, kMaxManifestBytes);
  if (!text) {
    return index_error(path, "", "cannot read the baseline index: " + text.error().message);
  }
  return parse_baseline_index(*text, path, golden_path);
}

std::string baseline_index_json(const BaselineIndex& index) {
  json list = json::array();
  for (const Baseline& b : index.baselines) {
    json e = {{"file", b.file},
              {"renderer", b.renderer},
              {"cpu_vendor", b.cpu_vendor},
              {"accepted", b.accepted}};
    if (!b.backend.empty()) e["backend"] = b.backend;
    list.push_back(std::move(e));
  }
  const json doc = {{"comment",
                     "Accepted baselines of this golden besides the primary "
                     "(toyrun test --update --add-baseline); docs/golden.md"},
                    {"baselines", list}};
  return doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string baseline_tag(const std::string& renderer, const std::string& cpu_vendor) {
  return slug(renderer) + "." + slug(cpu_vendor);
}

std::string baseline_file_name(const std::string& golden_path, const std::string& tag) {
  const fs::path golden(golden_path);
  return golden.stem().string() + "." + tag + golden.extension().string();
}

int find_machine_baseline(const BaselineIndex& index, const std::string& renderer,
                          const std::string& cpu_vendor) {
  for (size_t i = 0; i < index.baselines.size(); ++i) {
    const Baseline& b = index.baselines[i];
    if (b.renderer == renderer && b.cpu_vendor == cpu_vendor) return static_cast<int>(i);
  }
  return -1;
}

std::string cpu_vendor_from_cpuinfo(const std::string& text) {
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.rfind("vendor_id", 0) != 0) continue;
    const size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    size_t a = colon + 1, b = line.size();
    while (a < b && std::isspace(static_cast<unsigned char>(line[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(line[b - 1]))) --b;
    if (a < b) return line.substr(a, b - a);
  }
  return "";
}

std::string cpu_vendor() {
  // /proc/cpuinfo is a regular file of size 0 whose reads give text: read a bounded prefix.
  if (auto text = read_input_file("/proc/cpuinfo", 4 * kMiB)) {
    std::string v = cpu_vendor_from_cpuinfo(*text);
    if (!v.empty()) return v;
  }
#if defined(__x86_64__) || defined(__i386__)
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (__get_cpuid(0, &eax, &ebx, &ecx, &edx)) {
    char name[13] = {};
    std::memcpy(name, &ebx, 4);
    std::memcpy(name + 4, &edx, 4);
    std::memcpy(name + 8, &ecx, 4);
    return name;
  }
#endif
  return "unknown";
}

std::string utc_date_today() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[16];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
  return buf;
}

}  // namespace toyrun
