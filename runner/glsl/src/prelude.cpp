#include "toyrun/prelude.hpp"

#include <cctype>
#include <cstdio>

namespace toyrun {

const char* to_string(PassKind kind) {
  switch (kind) {
    case PassKind::kImage:
      return "image";
    case PassKind::kBuffer:
      return "buffer";
    case PassKind::kCubeMap:
      return "cubemap";
  }
  return "image";
}

namespace {

// The site's header, in its order. Samplers are declared highp: WebGL2 implementations on desktop
// GPUs (ANGLE) ignore sampler precision, and llvmpipe honours the ES default lowp (cube lookups
// then differ by up to 1/255); highp matches what WebGL2 users see and makes the ES (EGL) and
// desktop (OSMesa) contexts agree.
constexpr const char* kHeader =
    "#version 300 es\n"
    "#ifdef GL_ES\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "precision mediump sampler3D;\n"
    "#endif\n";

constexpr const char* kUniforms =
    "uniform vec3 iResolution;\n"
    "uniform float iTime;\n"
    "uniform float iChannelTime[4];\n"
    "uniform vec4 iMouse;\n"
    "uniform vec4 iDate;\n"
    "uniform float iSampleRate;\n"
    "uniform vec3 iChannelResolution[4];\n"
    "uniform int iFrame;\n"
    "uniform float iTimeDelta;\n"
    "uniform float iFrameRate;\n";

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// Whether `code` has a `#define NAME` or `#undef NAME` line (spaces allowed around the '#').
bool defines_macro(const std::string& code, const std::string& name) {
  size_t pos = 0;
  while (pos < code.size()) {
    size_t end = code.find('\n', pos);
    if (end == std::string::npos) end = code.size();
    size_t i = code.find_first_not_of(" \t", pos);
    if (i < end && code[i] == '#') {
      i = code.find_first_not_of(" \t", i + 1);
      for (const char* word : {"define", "undef"}) {
        const std::string w = word;
        if (i < end && code.compare(i, w.size(), w) == 0) {
          size_t n = code.find_first_not_of(" \t", i + w.size());
          size_t after = n + name.size();
          if (n < end && n > i + w.size() && code.compare(n, name.size(), name) == 0 &&
              (after >= code.size() ||
               !(std::isalnum(static_cast<unsigned char>(code[after])) || code[after] == '_'))) {
            return true;
          }
        }
      }
    }
    pos = end + 1;
  }
  return false;
}

}  // namespace

const std::array<PerturbedBuiltin, 10> kPerturbedBuiltins = {{{"sin", 1},
                                                              {"cos", 1},
                                                              {"tan", 1},
                                                              {"exp", 1},
                                                              {"log", 1},
                                                              {"exp2", 1},
                                                              {"log2", 1},
                                                              {"pow", 2},
                                                              {"sqrt", 1},
                                                              {"inversesqrt", 1}}};

std::string perturbation_macros(double perturb, const std::string& user_code) {
  if (perturb == 0) return {};
  char scale[64];
  std::snprintf(scale, sizeof scale, "%.9g", 1.0 + perturb);
  std::string literal = scale;
  if (literal.find_first_of(".e") == std::string::npos) literal += ".0";
  std::string t = "#define TOYRUN_PERTURB_SCALE " + literal + "\n";
  for (const PerturbedBuiltin& b : kPerturbedBuiltins) {
    if (defines_macro(user_code, b.name)) continue;
    const std::string params = b.args == 2 ? "(x, y)" : "(x)";
    t += "#define " + std::string(b.name) + params + " (" + b.name + params +
         " * TOYRUN_PERTURB_SCALE)\n";
  }
  return t;
}

WrappedSource wrap_source(const LoadedSource& code, const LoadedSource* common,
                          const PreludeOptions& options) {
  std::string t = kHeader;
  t += "#define HW_PERFORMANCE 1\n";
  for (const Define& d : options.defines) {
    t += "#define " + d.name;
    if (!d.value.empty()) t += " " + d.value;
    t += "\n";
  }
  t += kUniforms;
  for (int i = 0; i < kChannelCount; ++i) {
    const char* type = sampler_type_name(options.channel_types[i]);
    t += "uniform highp " + std::string(type) + " iChannel" + std::to_string(i) + ";\n";
  }
  if (options.pass == PassKind::kCubeMap) {
    t += "void mainCubemap(out vec4 c, in vec2 f, in vec3 ro, in vec3 rd);\n";
    t += "uniform vec3 toyrun_CubeFace[3];\n";  // forward, right, up of the face being drawn
  } else {
    t += "void mainImage(out vec4 c, in vec2 f);\n";
  }
  t += "out vec4 toyrun_FragColor;\n";
  t += "uniform vec2 toyrun_FragOffset;\n";  // zero unless a stability test jitters fragCoord
  switch (options.pass) {
    case PassKind::kImage:
      t += "void main() {\n"
           "  vec4 color = vec4(0.0, 0.0, 0.0, 1.0);\n"
           "  mainImage(color, gl_FragCoord.xy + toyrun_FragOffset);\n"
           "  toyrun_FragColor = vec4(color.rgb, 1.0);\n"
           "}\n";
      break;
    case PassKind::kBuffer:
      t += "void main() {\n"
           "  vec4 color = vec4(0.0, 0.0, 0.0, 1.0);\n"
           "  mainImage(color, gl_FragCoord.xy + toyrun_FragOffset);\n"
           "  toyrun_FragColor = color;\n"
           "}\n";
      break;
    case PassKind::kCubeMap:
      t += "void main() {\n"
           "  vec4 color = vec4(0.0, 0.0, 0.0, 1.0);\n"
           "  vec2 uv = gl_FragCoord.xy / iResolution.xy * 2.0 - 1.0;\n"
           "  vec3 rd = normalize(toyrun_CubeFace[0] + uv.x * toyrun_CubeFace[1] +"
           " uv.y * toyrun_CubeFace[2]);\n"
           "  mainCubemap(color, gl_FragCoord.xy + toyrun_FragOffset, vec3(0.0), rd);\n"
           "  toyrun_FragColor = color;\n"
           "}\n";
      break;
  }
  t += kUserLineDirective;
  WrappedSource out;
  out.user_first_line = count_lines(t) + 1;
  out.user_offset = t.size();
  if (common != nullptr) {
    t += common->code;
    out.line_map.append(common->line_map);
  }
  t += code.code;
  out.line_map.append(code.line_map);
  out.text = std::move(t);
  return out;
}

const char* fullscreen_vertex_shader() {
  return "#version 300 es\n"
         "void main() {\n"
         "  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n"
         "  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);\n"
         "}\n";
}

namespace {

bool is_macro_name(const std::string& name) {
  bool valid = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0]));
  for (char c : name) valid = valid && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  return valid;
}

}  // namespace

Result<Define> parse_define(const std::string& flag) {
  Define d;
  auto eq = flag.find('=');
  d.name = flag.substr(0, eq);
  if (eq != std::string::npos) d.value = flag.substr(eq + 1);
  if (!is_macro_name(d.name)) {
    return make_error(ErrorKind::kUsage,
                      "SceneOptions.defines " + flag + ": '" + d.name +
                          "' is not a macro name (expected SceneOptions.defines NAME or "
                          "SceneOptions.defines NAME=VALUE)");
  }
  if (Status s = check_define(d, "SceneOptions.defines " + d.name); !s) return std::move(s).error();
  return d;
}

Status check_define(const Define& d, const std::string& what) {
  if (!is_macro_name(d.name)) {
    return make_error(ErrorKind::kUsage, what + ": '" + d.name + "' is not a macro name");
  }
  if (d.value.find_first_of("\n\r") != std::string::npos) {
    return make_error(ErrorKind::kUsage,
                      what + ": the value may not contain a line break (CR or LF)");
  }
  const size_t last = d.value.find_last_not_of(" \t\f\v");
  if (last != std::string::npos && d.value[last] == '\\') {
    return make_error(
        ErrorKind::kUsage,
        what + ": the value may not end in a backslash (it would join the next line)");
  }
  return Status::success();
}

}  // namespace toyrun
