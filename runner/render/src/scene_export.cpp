#include "toyrun/scene_export.hpp"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "toyrun/builtin_names.hpp"
#include "toyrun/compile_pipeline.hpp"

namespace toyrun {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // the site's key order

constexpr int kImageId = 37;
constexpr int kFirstBufferId = 257;
constexpr const char* kCubeId = "4dX3Rr";
constexpr int kKeyboardId = 33;
constexpr const char* kKeyboardSrc = "/presets/tex00.jpg";

Error usage(const std::string& message) { return make_error(ErrorKind::kUsage, message); }

// What the site has no switch for: every one names the scene's field and the flag that set it.
Status check_site_options(const Scene& scene) {
  const WebglOptions site;
  if (scene.webgl.zero_init != site.zero_init || scene.webgl.clamp_indices != site.clamp_indices ||
      scene.webgl.implicit_return != site.implicit_return) {
    return usage(
        "webgl semantics off (WebglOptions.zero_init/clamp_indices/implicit_return): shadertoy.com "
        "always runs WebGL2's "
        "zero-initialisation, index clamping and implicit returns; export without it");
  }
  if (scene.webgl.precision != site.precision) {
    return usage(
        std::string("precision ") + to_string(scene.webgl.precision) +
        " (WebglOptions.precision): shadertoy.com computes mediump at 32 bits on desktop GPUs; "
        "export with WebglOptions.precision webgl");
  }
  if (scene.no_unroll) {
    return usage(
        "no_unroll (OptRequest nounroll): the site has no option for loops that do not unroll; "
        "export without it");
  }
  if (scene.perturb != 0) {
    return usage("perturb (toyrun stress's perturbed builtins): not part of a scene the site runs");
  }
  return {};
}

std::string define_lines(const std::vector<Define>& defines) {
  std::string out;
  for (const Define& d : defines) {
    out += "#define " + d.name + (d.value.empty() ? "" : " " + d.value) + "\n";
  }
  return out;
}

// The exported code of one pass and where its lines came from (for glslang's messages): the
// define lines, then the pass's own expanded code.
LoadedSource exported_source(const LoadedSource& original, const std::vector<Define>& defines) {
  LoadedSource out = original;
  out.code = define_lines(defines) + original.code;
  LineMap map;
  for (const Define& d : defines) map.push({"SceneOptions.defines " + d.name, 0});
  map.append(original.line_map);
  out.line_map = std::move(map);
  return out;
}

class Exporter {
 public:
  Exporter(const Scene& scene, const ExportOptions& options) : scene_(scene), options_(options) {}

  Result<ShadertoyExport> run() {
    if (Status s = check_site_options(scene_); !s) return std::move(s).error();
    if (scene_.passes.empty() || scene_.passes.back().kind != PassKind::kImage) {
      return make_error(ErrorKind::kInput, "the scene has no Image pass");
    }
    if (Status s = number_buffers(); !s) return std::move(s).error();
    image_dir_ = scene_.passes.back().source.files.empty()
                     ? fs::path()
                     : fs::path(scene_.passes.back().source.files[0]).parent_path();
    // -D defines go where the site pastes them before every pass: Common, else each pass.
    const std::vector<Define> none;
    const std::vector<Define>& pass_defines = scene_.common ? none : scene_.defines;
    Scene check = scene_;
    check.defines.clear();
    Json passes = Json::array();
    if (scene_.common) {
      check.common = exported_source(*scene_.common, scene_.defines);
      passes.push_back(pass_json("Common", "common", check.common->code, Json::array(), nullptr));
    }
    for (size_t i = 0; i < scene_.passes.size(); ++i) {
      const PassDesc& pass = scene_.passes[i];
      check.passes[i].source = exported_source(pass.source, pass_defines);
      auto inputs = inputs_json(i);
      if (!inputs) return std::move(inputs).error();
      Json output = {{"id", output_id(i)}, {"channel", 0}};
      passes.push_back(pass_json(pass_label(i), pass_type(pass.kind), check.passes[i].source.code,
                                 std::move(inputs).value(), &output));
    }
    if (scene_.sound) {
      LoadedSource sound = exported_source(*scene_.sound, pass_defines);
      passes.push_back(pass_json("Sound", "sound", sound.code, Json::array(), nullptr));
    }
    if (options_.validate) {
      if (Status s = validate(check); !s) return std::move(s).error();
    }
    warn_buffer_wraps();
    Json doc = {{"Shader", {{"ver", "0.1"}, {"info", info_json()}, {"renderpass", passes}}}};
    return ShadertoyExport{doc.dump(1) + "\n", std::move(warnings_)};
  }

 private:
  // Buffers A-D: a scene from an export keeps its letters; a .glsl scene's buffers (named by
  // their files) are A, B, C, D in the order the scene runs them.
  Status number_buffers() {
    std::vector<size_t> buffers;
    for (size_t i = 0; i < scene_.passes.size(); ++i) {
      if (scene_.passes[i].kind == PassKind::kBuffer) buffers.push_back(i);
    }
    if (buffers.size() > 4) {
      return make_error(ErrorKind::kInput, "more than four buffer passes (the site has A-D)");
    }
    bool lettered = true;
    std::map<int, size_t> seen;
    for (size_t i : buffers) {
      const std::string& n = scene_.passes[i].name;
      const bool is_letter = n.size() == 8 && n.rfind("Buffer ", 0) == 0 && n[7] >= 'A' &&
                             n[7] <= 'D' && !seen.count(n[7] - 'A');
      if (!is_letter) lettered = false;
      if (is_letter) seen[n[7] - 'A'] = i;
    }
    for (size_t k = 0; k < buffers.size(); ++k) {
      letter_[buffers[k]] =
          lettered ? scene_.passes[buffers[k]].name[7] - 'A' : static_cast<int>(k);
    }
    return {};
  }

  Json output_id(size_t pass) const {
    switch (scene_.passes[pass].kind) {
      case PassKind::kBuffer:
        return kFirstBufferId + letter_.at(pass);
      case PassKind::kCubeMap:
        return kCubeId;
      case PassKind::kImage:
        break;
    }
    return kImageId;
  }

  std::string pass_label(size_t pass) const {
    switch (scene_.passes[pass].kind) {
      case PassKind::kBuffer:
        return std::string("Buffer ") + static_cast<char>('A' + letter_.at(pass));
      case PassKind::kCubeMap:
        return "Cube A";
      case PassKind::kImage:
        break;
    }
    return "Image";
  }

  static const char* pass_type(PassKind kind) {
    switch (kind) {
      case PassKind::kBuffer:
        return "buffer";
      case PassKind::kCubeMap:
        return "cubemap";
      case PassKind::kImage:
        break;
    }
    return "image";
  }

  static Json pass_json(const std::string& name, const char* type, const std::string& code,
                        Json inputs, const Json* output) {
    Json outputs = Json::array();
    if (output != nullptr) outputs.push_back(*output);
    return {{"inputs", std::move(inputs)},
            {"outputs", std::move(outputs)},
            {"code", code},
            {"name", name},
            {"description", ""},
            {"type", type}};
  }

  static Json sampler_json(const Sampler& s) {
    return {{"filter", to_string(s.filter)},
            {"wrap", to_string(s.wrap)},
            {"vflip", s.vflip ? "true" : "false"},
            {"srgb", "false"},
            {"internal", "byte"}};
  }

  void warn(const std::string& message) {
    const LoadedSource& image = scene_.passes.back().source;
    warnings_.push_back(
        {Severity::kWarning, image.files.empty() ? "" : image.files[0], 0, 0, message, "toyrun"});
  }

  // A file's path as the export names it: relative to the Image pass's folder, else its name.
  std::string media_src(const std::string& source) const {
    fs::path rel = fs::path(source).lexically_relative(image_dir_);
    std::string r = rel.generic_string();
    if (r.empty() || r.rfind("..", 0) == 0) return fs::path(source).filename().generic_string();
    return r;
  }

  // A buffer (or Cube A) input; a buffer no pass writes reads zeros, as on the site.
  Result<Json> buffer_input(const std::string& where, const ChannelSpec& spec) {
    const int b = scene_.pass_index(spec.source);
    if (b < 0) {
      const std::string& n = spec.source;
      if (n.size() == 8 && n.rfind("Buffer ", 0) == 0 && n[7] >= 'A' && n[7] <= 'D') {
        warn(where + ": reads " + n + ", which no pass writes; it reads zeros, as on the site");
        return Json{{"id", kFirstBufferId + (n[7] - 'A')}, {"src", ""}, {"ctype", "buffer"}};
      }
      return make_error(ErrorKind::kInput,
                        where + ": reads '" + spec.source + "', which is no pass of the scene");
    }
    const bool cube = scene_.passes[b].kind == PassKind::kCubeMap;
    if (scene_.passes[b].kind == PassKind::kImage) {
      return make_error(ErrorKind::kInput, where + ": reads the Image pass (the site cannot)");
    }
    if (!cube) wraps_[b].push_back({where, spec.sampler().wrap});
    return Json{{"id", output_id(static_cast<size_t>(b))},
                {"src", ""},
                {"ctype", cube ? "cubemap" : "buffer"}};
  }

  // A texture or cube map: toyrun's builtin or a file, named as the src to be picked again.
  Json image_input(const std::string& where, int c, const ChannelSpec& spec) {
    const bool cube = spec.type == ChannelType::kCubeMap;
    std::string src;
    if (is_builtin_source(spec.source)) {
      src = spec.source;
      warn(where + ": " + src +
           " is toyrun's own input and shadertoy.com has none like it; the "
           "export names it as the src: after pasting, pick a " +
           (cube ? "cube map" : "texture") + " for iChannel" + std::to_string(c) +
           " on the site (the scene will look different)" +
           (src == "builtin://noise" ? "; the nearest is the site's RGBA Noise Medium "
                                       "(256x256 RGBA noise, other values)"
                                     : ""));
    } else {
      src = media_src(spec.source);
      warn(where + ": the file " + src +
           " is not one of shadertoy.com's media; the export names it as the src: after "
           "pasting, pick or upload a " +
           (cube ? "cube map" : "texture") + " for iChannel" + std::to_string(c) + " on the site");
    }
    return Json{{"id", 0}, {"src", src}, {"ctype", cube ? "cubemap" : "texture"}};
  }

  // A volume, video, webcam, music or microphone input: the site's own ctype; a file is named
  // as the src, to be picked again on the site.
  Json media_input(const std::string& where, int c, const ChannelSpec& spec) {
    if (spec.type == ChannelType::kVolume) {
      const std::string src = media_src(spec.source);
      warn(where + ": the file " + src +
           " is not one of shadertoy.com's media; the export names it as the src: after "
           "pasting, pick a volume for iChannel" +
           std::to_string(c) + " on the site");
      return Json{{"id", 0}, {"src", src}, {"ctype", "volume"}};
    }
    const std::string src = spec.source.empty() ? "" : media_src(spec.source);
    if (!src.empty()) {
      warn(where + ": the file " + src +
           " is not one of shadertoy.com's media; the export names it as the src");
    }
    return Json{{"id", 0}, {"src", src}, {"ctype", to_string(spec.type)}};
  }

  Result<Json> inputs_json(size_t pass) {
    Json inputs = Json::array();
    for (int c = 0; c < kChannelCount; ++c) {
      const ChannelSpec& spec = scene_.passes[pass].channels[c];
      const std::string where = pass_label(pass) + " iChannel" + std::to_string(c);
      Json input;
      switch (spec.type) {
        case ChannelType::kNone:
          continue;
        case ChannelType::kBuffer: {
          auto buffer = buffer_input(where, spec);
          if (!buffer) return std::move(buffer).error();
          input = std::move(buffer).value();
          break;
        }
        case ChannelType::kKeyboard:
          input = {{"id", kKeyboardId}, {"src", kKeyboardSrc}, {"ctype", "keyboard"}};
          break;
        case ChannelType::kTexture2D:
        case ChannelType::kCubeMap:
          input = image_input(where, c, spec);
          break;
        case ChannelType::kVolume:
        case ChannelType::kVideo:
        case ChannelType::kWebcam:
        case ChannelType::kMusic:
        case ChannelType::kMicrophone:
          input = media_input(where, c, spec);
          break;
      }
      input["channel"] = c;
      input["sampler"] = sampler_json(spec.sampler());
      input["published"] = 1;
      inputs.push_back(std::move(input));
    }
    return inputs;
  }

  // The site keeps one wrap per buffer, set by the last input loaded; toyrun gives each reader
  // its own. Readers that disagree would render differently there.
  void warn_buffer_wraps() {
    for (const auto& [b, uses] : wraps_) {
      std::string list;
      bool differ = false;
      for (const auto& [where, wrap] : uses) {
        differ = differ || wrap != uses.front().second;
        list += (list.empty() ? "" : ", ") + where + " " + to_string(wrap);
      }
      if (!differ) continue;
      warn(pass_label(static_cast<size_t>(b)) + " is read with different wraps (" + list +
           "); on shadertoy.com the last input loaded (" + uses.back().first + ", " +
           to_string(uses.back().second) + ") sets it for every reader");
    }
  }

  // glslang on each pass's exported code after the site's prelude (toyrun validate's check).
  static Status validate(const Scene& check) {
    std::vector<Diagnostic> errors;
    for (const PassDesc& pass : check.passes) {
      PassValidation v = validate_pass(check, pass);
      if (v.ok) continue;
      for (const Diagnostic& d : v.diagnostics) {
        if (d.severity == Severity::kError) errors.push_back(d);
      }
    }
    if (errors.empty()) return {};
    Error e = make_error(ErrorKind::kCompile,
                         "the exported code does not compile (glslang, ES 3.00 after the site's "
                         "prelude); nothing was written");
    e.diagnostics = std::move(errors);
    return e;
  }

  Json info_json() const {
    std::string name = options_.name;
    if (name.empty()) {
      const LoadedSource& image = scene_.passes.back().source;
      name = image.files.empty() ? "Image" : fs::path(image.files[0]).stem().string();
    }
    return {{"id", ""},        {"date", "0"},           {"viewed", 0},
            {"name", name},    {"username", ""},        {"description", options_.description},
            {"likes", 0},      {"published", 0},        {"flags", 0},
            {"usePreview", 0}, {"tags", Json::array()}, {"hasliked", 0}};
  }

  const Scene& scene_;
  const ExportOptions& options_;
  fs::path image_dir_;
  std::map<size_t, int> letter_;                                    // buffer pass index -> 0..3
  std::map<int, std::vector<std::pair<std::string, Wrap>>> wraps_;  // buffer pass -> readers
  std::vector<Diagnostic> warnings_;
};

}  // namespace

Result<ShadertoyExport> export_shadertoy_json(const Scene& scene, const ExportOptions& options) {
  return Exporter(scene, options).run();
}

}  // namespace toyrun
