// shadertoy.com's JSON export (API v1: {"Shader": {"renderpass": [...]}}) and its save format (a
// top-level array of passes whose inputs say "type"/"filepath" instead of "ctype"/"src").
//
// The site's own rules, reproduced here (docs/webgl-semantics.md, "Multipass"):
// * buffers run in the order the export lists them (then Cube A, then Image), not A..D;
// * a buffer's wrap mode belongs to its texture: the last input (in load order: passes in list
//   order, inputs in list order) that reads the buffer sets it for every reader; the filter is
//   each reader's own;
// * an input naming a buffer that no pass writes reads zeros (the site's buffer exists, cleared).
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "toyrun/builtin_assets.hpp"
#include "toyrun/builtin_names.hpp"
#include "toyrun/confine.hpp"
#include "toyrun/input_file.hpp"
#include "toyrun/json_type.hpp"
#include "toyrun/media_lookup.hpp"
#include "toyrun/scene.hpp"

namespace toyrun {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Output ids of Buffers A-D: numbers 257-260 in current exports, strings in older ones.
int buffer_index(const json& id) {
  if (id.is_number_integer()) {
    const int64_t v = id.get<int64_t>();
    return v >= 257 && v <= 260 ? static_cast<int>(v - 257) : -1;
  }
  if (id.is_string()) {
    static constexpr const char* kIds[] = {"4dXGR8", "XsXGR8", "4sXGR8", "XdfGR8"};
    for (int i = 0; i < 4; ++i) {
      if (id.get<std::string>() == kIds[i]) return i;
    }
  }
  return -1;
}

std::string buffer_name(int b) { return std::string("Buffer ") + static_cast<char>('A' + b); }

std::string str(const json& j, const char* key) {
  auto it = j.find(key);
  if (it == j.end() || it->is_null()) return {};
  if (it->is_string()) return it->get<std::string>();
  if (it->is_boolean()) return it->get<bool>() ? "true" : "false";
  return it->dump();
}

const char* json_type(const json& j) { return json_type_name(j); }

// A pass of the export, as read: where it is in the list and what it is.
struct RawPass {
  size_t index = 0;
  const json* doc = nullptr;
  std::string type, label;  // label: "renderpass[2] (Buffer A)" for messages
  int buffer = -1;          // Buffers A-D: 0-3
};

// Which input of which pass sets a buffer's wrap, for the "last loaded wins" rule.
struct WrapUse {
  size_t pass = 0;  // index into Scene::passes
  int channel = 0;
  Wrap wrap = Wrap::kClamp;
};

class JsonLoader {
 public:
  JsonLoader(std::string path, const SceneOptions& options)
      : path_(std::move(path)), dir_(fs::path(path_).parent_path()), options_(options) {}

  Result<Scene> load() {
    auto text = read_input_file(path_, input_limits().manifest);
    if (!text) return fail(text.error().message);
    return load_text(*text);
  }

  Result<Scene> load_text(const std::string& text) {
    json doc;
    try {
      // nlohmann throws on a number past double's range (1e999) even without exceptions.
      doc = json::parse(text, nullptr, false);
    } catch (const json::exception& e) {
      return fail(std::string("not valid JSON (") + e.what() + ")");
    }
    if (doc.is_discarded()) return fail("not valid JSON");
    auto list = pass_list(doc);
    if (!list) return std::move(list).error();
    auto raw = read_passes(**list);
    if (!raw) return std::move(raw).error();
    return assemble(*raw);
  }

 private:
  Error fail(const std::string& why) const {
    return make_error(ErrorKind::kInput, path_ + ": " + why);
  }

  static Result<const json*> find_list(const json& doc) {
    if (doc.is_array()) return &doc;
    if (doc.is_object()) {
      auto shader = doc.find("Shader");
      if (shader != doc.end() && shader->is_object() && shader->contains("renderpass")) {
        return &(*shader)["renderpass"];
      }
      if (doc.contains("renderpass")) return &doc["renderpass"];
    }
    return make_error(ErrorKind::kInput, "");
  }

  Result<const json*> pass_list(const json& doc) const {
    auto list = find_list(doc);
    if (!list || !(*list)->is_array()) {
      return fail("no \"Shader\": {\"renderpass\": [...]} (a shadertoy.com export)");
    }
    return *list;
  }

  // Every pass's type and output, checked before any is loaded: inputs name buffers by the
  // output ids collected here.
  Result<std::vector<RawPass>> read_passes(const json& list) {
    std::vector<RawPass> raw;
    std::array<int, 4> writer{-1, -1, -1, -1};
    int image = -1;
    std::map<std::string, size_t> single;  // the Common and Sound passes: one of each
    for (size_t i = 0; i < list.size(); ++i) {
      RawPass p;
      p.index = i;
      p.doc = &list[i];
      p.label = "renderpass[" + std::to_string(i) + "]";
      if (!p.doc->is_object()) return fail(p.label + " is " + json_type(*p.doc) + ", not a pass");
      for (const char* key : {"inputs", "outputs"}) {
        auto it = p.doc->find(key);
        if (it != p.doc->end() && !it->is_null() && !it->is_array()) {
          return fail(p.label + ": \"" + key + "\" is " + json_type(*it) + ", not an array");
        }
      }
      p.type = str(*p.doc, "type");
      const json* output = first_output(*p.doc);
      if (output != nullptr && !output->is_object()) {
        return fail(p.label + ": outputs[0] is " + json_type(*output) + ", not an object");
      }
      if (p.type == "buffer") {
        p.buffer = output ? buffer_index(output->value("id", json())) : -1;
        if (p.buffer < 0) {
          return fail(p.label + ": buffer pass '" + str(*p.doc, "name") +
                      "' has no output id 257-260");
        }
        if (writer[p.buffer] >= 0) {
          return fail(p.label + " and renderpass[" + std::to_string(writer[p.buffer]) +
                      "] both write " + buffer_name(p.buffer) + " (output id " +
                      std::to_string(257 + p.buffer) + ")");
        }
        writer[p.buffer] = static_cast<int>(i);
        p.label += " (" + buffer_name(p.buffer) + ")";
      } else if (p.type == "cubemap") {
        if (cube_seen_) return fail(p.label + ": a second Cube A pass");
        cube_seen_ = true;
        cube_id_ = output ? output->value("id", json()) : json();
        p.label += " (Cube A)";
      } else if (p.type == "image") {
        if (image >= 0) {
          return fail(p.label + ": a second image pass (renderpass[" + std::to_string(image) +
                      "] is the first)");
        }
        image = static_cast<int>(i);
        p.label += " (Image)";
      } else if (p.type == "common" || p.type == "sound") {
        if (auto [first, fresh] = single.emplace(p.type, i); !fresh) {
          return fail(p.label + ": a second " + p.type + " pass (renderpass[" +
                      std::to_string(first->second) + "] is the first)");
        }
      } else {
        return fail(p.label + ": unknown pass type '" + p.type + "'");
      }
      for (const char* key : {"code", "name"}) {
        auto it = p.doc->find(key);
        if (it != p.doc->end() && !it->is_null() && !it->is_string()) {
          return fail(p.label + ": \"" + key + "\" is " + json_type(*it) + ", not a string");
        }
      }
      raw.push_back(std::move(p));
    }
    if (image < 0) return fail("no image pass");
    has_pass_ = writer;
    return raw;
  }

  static const json* first_output(const json& pass) {
    auto it = pass.find("outputs");
    if (it == pass.end() || !it->is_array() || it->empty()) return nullptr;
    return &(*it)[0];
  }

  // Buffers in list order, then Cube A, then Image: the order the site draws them.
  Result<Scene> assemble(const std::vector<RawPass>& raw) {
    Scene scene;
    std::vector<const RawPass*> order;
    for (const char* type : {"buffer", "cubemap", "image"}) {
      for (const RawPass& p : raw) {
        if (p.type == type) order.push_back(&p);
      }
    }
    for (const RawPass& p : raw) {
      if (p.type == "common") {
        auto loaded = load_source_from_string(str(*p.doc, "code"), path_ + "#Common");
        if (!loaded) return std::move(loaded).error();
        scene.common = std::move(loaded).value();
      } else if (p.type == "sound") {
        auto loaded = load_source_from_string(str(*p.doc, "code"), path_ + "#Sound");
        if (!loaded) return std::move(loaded).error();
        scene.sound = std::move(loaded).value();
        // Its inputs load like any pass's (sound.hpp binds them when it renders mainSound).
        PassDesc sound;
        sound.name = "Sound";
        if (Status s = load_inputs(p, sound, kSoundPass); !s) return std::move(s).error();
        scene.sound_channels = sound.channels;
        for (Diagnostic& d : sound.source.warnings) scene.warnings.push_back(std::move(d));
        scene.warnings.push_back(
            {Severity::kWarning, path_, 0, 0,
             "the Sound pass is not run by an image render (render_sound runs it)", "toyrun"});
      }
    }
    // Inputs load in the export's list order, which decides whose wrap a buffer keeps.
    std::vector<size_t> scene_index(raw.size());
    for (size_t k = 0; k < order.size(); ++k) scene_index[order[k]->index] = k;
    scene.passes.resize(order.size());
    for (const RawPass& p : raw) {
      if (p.type != "buffer" && p.type != "cubemap" && p.type != "image") continue;
      auto pass = load_pass(p, scene_index[p.index]);
      if (!pass) return std::move(pass).error();
      // What loading the pass's inputs found (unsupported inputs, sampler values, a buffer no
      // pass writes, media not found) is the scene's to report, as a .glsl scene's is.
      for (const Diagnostic& w : pass->source.warnings) scene.warnings.push_back(w);
      scene.passes[scene_index[p.index]] = std::move(pass).value();
    }
    scene.inputs = std::move(inputs_);
    PassDesc& image = scene.passes.back();
    for (int i = 0; i < kChannelCount; ++i) {
      if (options_.channel_overrides[i]) image.channels[i] = *options_.channel_overrides[i];
    }
    for (const Diagnostic& w : media_warnings_) {
      // A channel the flags replaced reads its own file: its warning no longer holds.
      const std::string image_channel = path_ + "#" + image.name + " iChannel";
      bool overridden = false;
      for (int i = 0; i < kChannelCount; ++i) {
        overridden |= options_.channel_overrides[i] &&
                      w.message.rfind(image_channel + std::to_string(i) + ":", 0) == 0;
      }
      if (!overridden) scene.warnings.push_back(w);
    }
    apply_buffer_wraps(scene);
    scene.defines = options_.defines;
    scene.webgl = options_.webgl;
    scene.no_unroll = options_.no_unroll;
    scene.perturb = options_.perturb;
    return scene;
  }

  Result<PassDesc> load_pass(const RawPass& p, size_t scene_index) {
    std::string name = str(*p.doc, "name");
    PassDesc pass;
    pass.kind = p.type == "image"     ? PassKind::kImage
                : p.type == "cubemap" ? PassKind::kCubeMap
                                      : PassKind::kBuffer;
    pass.name = pass.kind == PassKind::kBuffer  ? buffer_name(p.buffer)
                : pass.kind == PassKind::kImage ? "Image"
                                                : "Cube A";
    auto loaded =
        load_source_from_string(str(*p.doc, "code"), path_ + "#" + (name.empty() ? p.type : name));
    if (!loaded) return std::move(loaded).error();
    pass.source = std::move(loaded).value();
    if (Status s = load_inputs(p, pass, scene_index); !s) return std::move(s).error();
    return pass;
  }

  // The pass's "inputs" into pass.channels; `scene_index` is its place in Scene::passes, or
  // kSoundPass for the Sound pass (not one of them).
  Status load_inputs(const RawPass& p, PassDesc& pass, size_t scene_index) {
    auto inputs = p.doc->find("inputs");
    if (inputs != p.doc->end() && inputs->is_array()) {
      std::array<int, kChannelCount> first{-1, -1, -1, -1};  // the input of each channel
      for (size_t k = 0; k < inputs->size(); ++k) {
        const std::string where = p.label + ": inputs[" + std::to_string(k) + "]";
        if (Status s = add_input((*inputs)[k], where, pass, scene_index); !s) return s;
        const int channel = (*inputs)[k]["channel"].get<int>();  // add_input checked it
        if (first[channel] >= 0) {
          return fail(where + ": a second input on channel " + std::to_string(channel) +
                      " (inputs[" + std::to_string(first[channel]) + "] is the first)");
        }
        first[channel] = static_cast<int>(k);
      }
    }
    return {};
  }

  Status add_input(const json& input, const std::string& where, PassDesc& pass,
                   size_t scene_index) {
    if (!input.is_object()) return fail(where + " is " + json_type(input) + ", not an object");
    auto ch = input.find("channel");
    if (ch == input.end() || !ch->is_number_integer() || ch->get<int64_t>() < 0 ||
        ch->get<int64_t>() >= kChannelCount) {
      return fail(
          where + ": \"channel\" must be a number 0-3" +
          (ch == input.end() ? std::string(" (missing)") : std::string(", not ") + ch->dump()));
    }
    const int channel = static_cast<int>(ch->get<int64_t>());
    std::string ctype = str(input, "ctype");
    if (ctype.empty()) ctype = str(input, "type");
    std::string src = str(input, "src");
    if (src.empty()) src = str(input, "filepath");
    ChannelSpec spec;
    spec.origin = path_ + "#" + pass.name + " iChannel" + std::to_string(channel);
    SceneInput rec;
    rec.pass = pass.name;
    rec.channel = channel;
    rec.type = ctype;
    rec.id = str(input, "id");
    rec.src = src;
    if (ctype == "buffer") {
      int b = buffer_index(input.value("id", json()));
      if (b < 0) return fail(spec.origin + ": a buffer input with an unknown id");
      spec.type = ChannelType::kBuffer;
      spec.source = buffer_name(b);
      if (has_pass_[b] < 0) {
        pass.source.warnings.push_back(
            {Severity::kWarning, path_, 0, 0,
             spec.origin + ": reads " + spec.source +
                 ", which no pass of the export writes; it reads zeros, as on shadertoy.com",
             "toyrun"});
      }
    } else if (ctype == "keyboard") {
      spec.type = ChannelType::kKeyboard;
      spec.source = "keyboard";
    } else if (ctype == "cubemap" && !cube_id_.is_null() && input.value("id", json()) == cube_id_) {
      spec.type = ChannelType::kBuffer;  // the Cube A pass
      spec.source = "Cube A";
    } else if (ctype == "texture" || ctype == "cubemap" || ctype == "volume") {
      if (Status st = texture_input(input, ctype, spec, pass, rec); !st) return st;
    } else if (ctype == "video" || ctype == "music" || ctype == "musicstream" ||
               ctype == "webcam" || ctype == "mic") {
      if (Status st = time_based_input(input, ctype, spec, pass, rec); !st) return st;
    } else {
      rec.supported = false;
      inputs_.push_back(rec);
      pass.source.warnings.push_back(
          {Severity::kWarning, path_, 0, 0,
           spec.origin + ": '" + ctype + "' inputs are not supported; the channel is empty",
           "toyrun"});
      return {};
    }
    if (rec.path.empty() && !rec.missing) rec.source = spec.source;
    inputs_.push_back(rec);
    if (Status s = read_sampler(input, spec, pass); !s) return s;
    if (spec.type == ChannelType::kBuffer && scene_index == kSoundPass) {
      // toyrun renders the Sound pass alone (sound.hpp): no buffer is drawn for it to read.
      pass.source.warnings.push_back(
          {Severity::kWarning, path_, 0, 0,
           spec.origin + ": the Sound pass reads " + spec.source +
               "; toyrun draws no buffers for a Sound pass, so the channel is empty",
           "toyrun"});
      return {};
    }
    if (spec.type == ChannelType::kBuffer && spec.source != "Cube A") {
      wraps_[spec.source].push_back({scene_index, channel, spec.sampler().wrap});
    }
    pass.channels[channel] = spec;
    return {};
  }

  // A 'texture', 'cubemap' or 'volume' input: toyrun's own built-in, or a medium (find_media).
  Status texture_input(const json& input, const std::string& ctype, ChannelSpec& spec,
                       PassDesc& pass, SceneInput& rec) {
    const std::string& src = rec.src;
    const bool cube = ctype == "cubemap", volume = ctype == "volume";
    spec.type = cube     ? ChannelType::kCubeMap
                : volume ? ChannelType::kVolume  // a .bin, a sampler3D
                         : ChannelType::kTexture2D;
    if (!is_builtin_source(src)) {
      if (src.empty() && !find_media_preset(rec.id, "")) {
        return fail(spec.origin + ": " + no_source(ctype, input));
      }
      return find_media(cube     ? MediaKind::kCubeMap
                        : volume ? MediaKind::kVolume
                                 : MediaKind::kTexture,
                        spec, pass, rec);
    }
    // toyrun's own inputs, as `toyrun export` names them (scene_export.hpp).
    auto type = builtin_channel_type(src);
    if (!type) {
      return fail(spec.origin + ": unknown built-in '" + src +
                  "' (known: " + known_builtin_names() + ")");
    }
    if (*type != spec.type) {
      return fail(spec.origin + ": " + src + " is a " +
                  (*type == ChannelType::kCubeMap ? "cube map" : "2D texture") + ", not a '" +
                  ctype + "' input");
    }
    spec.source = src;
    return {};
  }

  // Video, music (musicstream: a SoundCloud URL), webcam and microphone inputs: the file the
  // media map names for the src, else a video or music src found as textures are; the webcam
  // and the microphone read the scene's webcam and mic files. Without one a webcam is black, a
  // microphone or a stream silent, with a warning.
  Status time_based_input(const json& input, const std::string& ctype, ChannelSpec& spec,
                          PassDesc& pass, SceneInput& rec) {
    const std::string& src = rec.src;
    spec.type = ctype == "video"    ? ChannelType::kVideo
                : ctype == "webcam" ? ChannelType::kWebcam
                : ctype == "mic"    ? ChannelType::kMicrophone
                                    : ChannelType::kMusic;
    // Scene-level, so that the render prints them and --json lists them.
    auto warn = [&](const std::string& message) {
      media_warnings_.push_back(
          {Severity::kWarning, path_, 0, 0, spec.origin + ": " + message, "toyrun"});
    };
    if (auto mapped = options_.media_map.find(src);
        !src.empty() && mapped != options_.media_map.end()) {
      spec.source = mapped->second;
    } else if (ctype == "webcam" || ctype == "mic") {
      spec.source = ctype == "webcam" ? options_.webcam : options_.mic;
      if (spec.source.empty()) {
        warn(ctype == "webcam" ? "no webcam file is given; the channel is black"
                               : "no microphone file is given; the channel is silent");
      }
    } else if (ctype == "musicstream") {
      warn("the stream '" + src + "' has no file in the media map; the channel is silent");
    } else if (src.empty()) {
      return fail(spec.origin + ": " + no_source(ctype, input));
    } else {
      return find_media(ctype == "video" ? MediaKind::kVideo : MediaKind::kMusic, spec, pass, rec);
    }
    return {};
  }

  // A 'texture', 'cubemap' or 'volume' input without the file it reads: what is wrong with it.
  std::string no_source(const std::string& ctype, const json& input) const {
    std::string why = "a '" + ctype + "' input without a \"src\" (the file it reads)";
    if (ctype == "cubemap") why += cube_seen_ ? ", and not the Cube A pass's id" : "";
    const int b = buffer_index(input.value("id", json()));
    if (b < 0) return why;
    why.append("; its id ").append(std::to_string(257 + b)).append(" is ");
    return why.append(buffer_name(b)).append("'s output, which a 'buffer' input reads");
  }

  Status read_sampler(const json& input, ChannelSpec& spec, PassDesc& pass) {
    auto it = input.find("sampler");
    if (it == input.end() || it->is_null()) return {};
    if (!it->is_object()) {
      return fail(spec.origin + ": \"sampler\" is " + json_type(*it) + ", not an object");
    }
    const json& s = *it;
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
    return {};
  }

  // The site sets a buffer's wrap on the buffer's texture as each input is loaded, so the last
  // one loaded holds for every reader. Readers that asked for another wrap are told.
  void apply_buffer_wraps(Scene& scene) const {
    for (const auto& [buffer, all_uses] : wraps_) {
      std::vector<WrapUse> uses;  // without the Image channels a --channelN flag replaced
      for (const WrapUse& u : all_uses) {
        const ChannelSpec& spec = scene.passes[u.pass].channels[u.channel];
        if (spec.type == ChannelType::kBuffer && spec.source == buffer) uses.push_back(u);
      }
      if (uses.empty()) continue;
      const Wrap final_wrap = uses.back().wrap;
      std::vector<std::string> overridden;
      for (const WrapUse& u : uses) {
        ChannelSpec& spec = scene.passes[u.pass].channels[u.channel];
        if (u.wrap != final_wrap) overridden.push_back(spec.origin);
        spec.wrap = final_wrap;
      }
      if (overridden.empty()) continue;
      std::string list;
      for (const std::string& o : overridden) list += (list.empty() ? "" : ", ") + o;
      const ChannelSpec& last = scene.passes[uses.back().pass].channels[uses.back().channel];
      scene.warnings.push_back(
          {Severity::kWarning, path_, 0, 0,
           buffer +
               " is read with different wrap modes; as on shadertoy.com the last input "
               "loaded (" +
               last.origin + ", " + to_string(final_wrap) + ") sets it for every reader (" + list +
               " asked for " +
               to_string(final_wrap == Wrap::kClamp ? Wrap::kRepeat : Wrap::kClamp) + ")",
           "toyrun"});
    }
  }

  // The input's medium (find_medium: the export's path, its hash name or the preset's name,
  // beside the JSON and in media_dirs) as the channel's source. A cube map's other faces are
  // <name>_1 .. <name>_5, so the spec becomes a "{}" pattern. A medium found nowhere is an
  // error, or with missing_media black an empty channel and a warning.
  Status find_media(MediaKind kind, ChannelSpec& spec, PassDesc& pass, SceneInput& rec) {
    auto lookup = find_medium({rec.src, rec.id, kind, dir_.string(), options_.media_dirs});
    if (!lookup) return fail(lookup.error().message);
    rec.preset = lookup->preset_label();
    const std::string what =
        "media input '" + rec.src + "'" + (rec.preset.empty() ? "" : " (" + rec.preset + ")");
    if (!lookup->found()) {
      rec.missing = true;
      rec.tried = lookup->tried();
      if (options_.missing_media == MissingMedia::kError) {
        return fail(spec.origin + ": " + what + " not found; tried " + rec.tried +
                    "; point SceneOptions.media_dirs at a folder holding it, or set "
                    "SceneOptions.missing_media to black");
      }
      pass.source.warnings.push_back(
          {Severity::kWarning, path_, 0, 0,
           spec.origin + ": " + what + " not found (tried " + rec.tried +
               "); the channel is empty (black), as on shadertoy.com while a medium loads "
               "(SceneOptions.missing_media black)",
           "toyrun"});
      // Declared as the input's type, so that the shader compiles as it does on the site.
      spec.source = kind == MediaKind::kCubeMap ? std::string(kEmptyCubeSource) : "";
      if (kind != MediaKind::kCubeMap) spec.type = ChannelType::kNone;
      return {};
    }
    rec.path = lookup->path;
    rec.found_by = lookup->found_by;
    std::string found = lookup->path;
    if (kind == MediaKind::kCubeMap) {
      // The cube map's _1.._5 faces must not read outside the folders either (confine.hpp).
      fs::path p(found);
      found = (p.parent_path() / (p.stem().string() + "{}" + p.extension().string())).string();
      if (Status s = check_channel_confined(found, spec.type, dir_.string(), options_.media_dirs,
                                            "media input '" + rec.src + "':");
          !s) {
        return fail(s.error().message);
      }
    }
    spec.source = found;
    return {};
  }

  static constexpr size_t kSoundPass = static_cast<size_t>(-1);  // load_inputs' scene_index

  std::string path_;
  fs::path dir_;
  std::vector<Diagnostic> media_warnings_;  // webcam, microphone, stream without a file
  json cube_id_;                            // the Cube A pass's output id, which its readers name
  bool cube_seen_ = false;
  std::array<int, 4> has_pass_{-1, -1, -1, -1};
  std::map<std::string, std::vector<WrapUse>> wraps_;  // by buffer name, in load order
  std::vector<SceneInput> inputs_;                     // every input, in the export's order
  const SceneOptions& options_;
};

}  // namespace

Result<Scene> load_shadertoy_json(const std::string& path, const SceneOptions& options) {
  return JsonLoader(path, options).load();
}

Result<Scene> shadertoy_json_from_string(const std::string& text, const std::string& virtual_path,
                                         const SceneOptions& options) {
  return JsonLoader(virtual_path, options).load_text(text);
}

}  // namespace toyrun
