// shadertoy.com's JSON export (API v1: {"Shader": {"renderpass": [...]}}) and its save format (a
// top-level array of passes whose inputs say "type"/"filepath" instead of "ctype"/"src").
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "toyrun/scene.hpp"

namespace toyrun {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Output ids of Buffers A-D: numbers 257-260 in current exports, strings in older ones.
int buffer_index(const json& id) {
  if (id.is_number_integer()) {
    int v = id.get<int>();
    return v >= 257 && v <= 260 ? v - 257 : -1;
  }
  if (id.is_string()) {
    static constexpr const char* kIds[] = {"4dXGR8", "XsXGR8", "4sXGR8", "XdfGR8"};
    for (int i = 0; i < 4; ++i) {
      if (id.get<std::string>() == kIds[i]) return i;
    }
  }
  return -1;
}

std::string str(const json& j, const char* key) {
  auto it = j.find(key);
  if (it == j.end()) return {};
  if (it->is_string()) return it->get<std::string>();
  if (it->is_boolean()) return it->get<bool>() ? "true" : "false";
  return it->dump();
}

class JsonLoader {
 public:
  JsonLoader(std::string path, const SceneOptions& options)
      : path_(std::move(path)), dir_(fs::path(path_).parent_path()), options_(options) {}

  Result<Scene> load() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) return fail("cannot open the file");
    json doc = json::parse(in, nullptr, false);
    if (doc.is_discarded()) return fail("not valid JSON");
    const json* passes = nullptr;
    if (doc.is_array()) {
      passes = &doc;
    } else if (doc.contains("Shader") && doc["Shader"].contains("renderpass")) {
      passes = &doc["Shader"]["renderpass"];
    } else if (doc.contains("renderpass")) {
      passes = &doc["renderpass"];
    }
    if (passes == nullptr || !passes->is_array()) {
      return fail("no \"Shader\": {\"renderpass\": [...]} (a shadertoy.com export)");
    }
    // Buffers are named by their output id; collect them first so inputs can refer to them.
    std::array<int, 4> buffer_pass{-1, -1, -1, -1};
    cube_id_ = json();  // the Cube A pass's output id, which its readers name
    for (size_t i = 0; i < passes->size(); ++i) {
      const json& p = (*passes)[i];
      if (str(p, "type") == "buffer" && p.contains("outputs") && !p["outputs"].empty()) {
        int b = buffer_index(p["outputs"][0].value("id", json()));
        if (b >= 0) buffer_pass[b] = static_cast<int>(i);
      }
      if (str(p, "type") == "cubemap" && p.contains("outputs") && !p["outputs"].empty()) {
        cube_id_ = p["outputs"][0].value("id", json());
      }
    }
    Scene scene;
    std::optional<PassDesc> image;
    std::array<std::optional<PassDesc>, 4> buffers;
    std::optional<PassDesc> cube;
    for (size_t i = 0; i < passes->size(); ++i) {
      const json& p = (*passes)[i];
      std::string type = str(p, "type");
      std::string name = str(p, "name");
      if (name.empty()) name = type;
      auto loaded = load_source_from_string(str(p, "code"), path_ + "#" + name);
      if (!loaded) return std::move(loaded).error();
      if (type == "common") {
        scene.common = std::move(loaded).value();
        continue;
      }
      if (type == "sound") {
        scene.warnings.push_back({Severity::kWarning, path_, 0, 0,
                                  "the Sound pass is not run (toyrun renders images)", "toyrun"});
        continue;
      }
      if (type != "image" && type != "buffer" && type != "cubemap") {
        return fail("unknown pass type '" + type + "'");
      }
      PassDesc pass;
      pass.kind = type == "image"     ? PassKind::kImage
                  : type == "cubemap" ? PassKind::kCubeMap
                                      : PassKind::kBuffer;
      pass.source = std::move(loaded).value();
      int b = -1;
      if (pass.kind == PassKind::kBuffer) {
        for (int k = 0; k < 4; ++k) b = buffer_pass[k] == static_cast<int>(i) ? k : b;
        if (b < 0) return fail("buffer pass '" + name + "' has no output id 257-260");
        pass.name = std::string("Buffer ") + static_cast<char>('A' + b);
      } else {
        pass.name = pass.kind == PassKind::kImage ? "Image" : "Cube A";
      }
      if (p.contains("inputs")) {
        for (const json& input : p["inputs"]) {
          if (Status s = add_input(input, pass); !s) return std::move(s).error();
        }
      }
      if (pass.kind == PassKind::kImage) {
        image = std::move(pass);
      } else if (pass.kind == PassKind::kCubeMap) {
        cube = std::move(pass);
      } else {
        buffers[b] = std::move(pass);
      }
    }
    if (!image) return fail("no image pass");
    for (int i = 0; i < kChannelCount; ++i) {
      if (options_.channel_overrides[i]) image->channels[i] = *options_.channel_overrides[i];
    }
    for (auto& b : buffers) {  // the site's order: A, B, C, D, Cube A, Image
      if (b) scene.passes.push_back(std::move(*b));
    }
    if (cube) scene.passes.push_back(std::move(*cube));
    scene.passes.push_back(std::move(*image));
    scene.defines = options_.defines;
    scene.webgl = options_.webgl;
    scene.no_unroll = options_.no_unroll;
    scene.perturb = options_.perturb;
    return scene;
  }

 private:
  Error fail(const std::string& why) const {
    return make_error(ErrorKind::kInput, path_ + ": " + why);
  }

  Status add_input(const json& input, PassDesc& pass) {
    int channel = input.value("channel", -1);
    if (channel < 0 || channel >= kChannelCount) return fail("an input without channel 0-3");
    std::string ctype = str(input, "ctype");
    if (ctype.empty()) ctype = str(input, "type");
    std::string src = str(input, "src");
    if (src.empty()) src = str(input, "filepath");
    ChannelSpec spec;
    spec.origin = path_ + "#" + pass.name + " iChannel" + std::to_string(channel);
    if (ctype == "buffer") {
      int b = buffer_index(input.value("id", json()));
      if (b < 0) return fail(spec.origin + ": a buffer input with an unknown id");
      spec.type = ChannelType::kBuffer;
      spec.source = std::string("Buffer ") + static_cast<char>('A' + b);
    } else if (ctype == "keyboard") {
      spec.type = ChannelType::kKeyboard;
      spec.source = "keyboard";
    } else if (ctype == "cubemap" && !cube_id_.is_null() && input.value("id", json()) == cube_id_) {
      spec.type = ChannelType::kBuffer;  // the Cube A pass
      spec.source = "Cube A";
    } else if (ctype == "texture" || ctype == "cubemap") {
      spec.type = ctype == "cubemap" ? ChannelType::kCubeMap : ChannelType::kTexture2D;
      auto found = find_media(src, spec.type);
      if (!found) return std::move(found).error();
      spec.source = *found;
    } else {
      pass.source.warnings.push_back(
          {Severity::kWarning, path_, 0, 0,
           spec.origin + ": '" + ctype + "' inputs are not supported; the channel is empty",
           "toyrun"});
      return {};
    }
    if (input.contains("sampler")) {
      const json& s = input["sampler"];
      std::string filter = str(s, "filter"), wrap = str(s, "wrap"), vflip = str(s, "vflip");
      // Unknown values are reported, not ignored; the channel keeps the type's default.
      auto unknown = [&](const char* field, const std::string& value, const char* expected) {
        pass.source.warnings.push_back({Severity::kWarning, path_, 0, 0,
                                        spec.origin + ": sampler " + field + " '" + value +
                                            "' is not " + expected + "; the default is used",
                                        "toyrun"});
      };
      if (!filter.empty()) {
        if (auto f = parse_filter(filter)) {
          spec.filter = *f;
        } else {
          unknown("filter", filter, "nearest, linear or mipmap");
        }
      }
      if (!wrap.empty()) {
        if (auto w = parse_wrap(wrap)) {
          spec.wrap = *w;
        } else {
          unknown("wrap", wrap, "clamp or repeat");
        }
      }
      if (!vflip.empty()) {
        if (auto v = parse_bool(vflip)) {
          spec.vflip = *v;
        } else {
          unknown("vflip", vflip, "true or false");
        }
      }
    }
    pass.channels[channel] = spec;
    return {};
  }

  // "/media/a/<hash>.png" beside the JSON: media/a/<hash>.png or <hash>.png. A cube map's other
  // faces are <name>_1 .. <name>_5, so the spec becomes a "{}" pattern.
  Result<std::string> find_media(const std::string& src, ChannelType type) {
    std::string rel = src;
    while (!rel.empty() && rel[0] == '/') rel.erase(0, 1);
    for (const fs::path& candidate : {dir_ / rel, dir_ / fs::path(rel).filename()}) {
      std::error_code ec;
      if (!fs::is_regular_file(candidate, ec)) continue;
      std::string found = candidate.string();
      if (type == ChannelType::kCubeMap) {
        fs::path p(found);
        return (p.parent_path() / (p.stem().string() + "{}" + p.extension().string())).string();
      }
      return found;
    }
    return fail("input '" + src + "' not found; put it beside the JSON as " + rel + " or " +
                fs::path(rel).filename().string() + ", or give --channelN");
  }

  std::string path_;
  fs::path dir_;
  json cube_id_;
  const SceneOptions& options_;
};

}  // namespace

Result<Scene> load_shadertoy_json(const std::string& path, const SceneOptions& options) {
  return JsonLoader(path, options).load();
}

}  // namespace toyrun
