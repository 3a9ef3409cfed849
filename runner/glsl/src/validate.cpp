// glslang front end: parses and links an ES 3.00 fragment shader (the WebGL2 dialect) and
// reflects the uniforms it really uses. No GL context is involved.
//
// Each call owns its TShader and TProgram; glslang's own state is thread-local apart from the
// process initialisation, which is done once and never undone (FinalizeProcess is not called).
#include "toyrun/validate.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <mutex>
#include <string_view>

#include "toyrun/glslang_parse.hpp"

namespace toyrun {
namespace {

constexpr int kEsVersion = 300;

// Records a reflected uniform name: the name without array subscripts
// ("iChannelResolution[0]" -> "iChannelResolution"), and for members of a
// struct or named block ("s.a", "Block.member") also the leading name ("s", "Block").
void record_uniform(std::string_view name, Reflection& reflection) {
  std::string full;
  for (size_t pos = 0; pos < name.size();) {
    size_t open = name.find('[', pos);
    if (open == std::string_view::npos) {
      full.append(name.substr(pos));
      break;
    }
    full.append(name.substr(pos, open - pos));
    size_t close = name.find(']', open);
    pos = close == std::string_view::npos ? name.size() : close + 1;
  }
  if (full.empty()) return;
  size_t dot = full.find('.');
  if (dot != std::string::npos && dot > 0) reflection.uniforms.insert(full.substr(0, dot));
  reflection.uniforms.insert(std::move(full));
}

void append_log(std::string& log, const char* part) {
  if (part == nullptr || *part == '\0') return;
  if (!log.empty() && log.back() != '\n') log += '\n';
  log += part;
}

}  // namespace

void ensure_glslang_initialised() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

bool parse_fragment(glslang::TShader& shader, const std::string& wrapped) {
  ensure_glslang_initialised();
  const char* text = wrapped.c_str();
  const int length = static_cast<int>(wrapped.size());
  shader.setStringsWithLengths(&text, &length, 1);
  // No setEnvInput(..., EShClientOpenGL, ...): that selects SPIR-V-for-OpenGL rules, which
  // demand layout(location=...) on every uniform. Plain ES 300 matches WebGL2.
  return shader.parse(GetDefaultResources(), kEsVersion, EEsProfile,
                      /*forceDefaultVersionAndProfile=*/false,
                      /*forwardCompatible=*/false, EShMsgDefault);
}

ValidationResult validate_fragment(const std::string& wrapped) {
  return validate_fragment(wrapped, {});
}

ValidationResult validate_fragment(const std::string& wrapped, const ParseHook& after_parse) {
  ensure_glslang_initialised();
  ValidationResult result;
  glslang::TShader shader(EShLangFragment);
  const bool parsed = parse_fragment(shader, wrapped);
  append_log(result.info_log, shader.getInfoLog());
  if (after_parse) after_parse(shader, parsed);

  bool linked = false;
  glslang::TProgram program;
  if (parsed) {
    program.addShader(&shader);
    linked = program.link(EShMsgDefault);
    append_log(result.info_log, program.getInfoLog());
  }

  result.raw = parse_glslang_log(result.info_log);
  result.ok = parsed && linked;
  if (!result.ok) return result;

  if (!program.buildReflection()) {
    // Reflection is only a convenience; a shader that linked is still valid without it.
    result.raw.push_back(
        RawDiagnostic{Severity::kWarning, -1, 0, 0, "glslang could not build reflection"});
    return result;
  }
  for (int i = 0; i < program.getNumUniformVariables(); ++i) {
    record_uniform(program.getUniformName(i), result.reflection);
  }
  for (int i = 0; i < program.getNumUniformBlocks(); ++i) {
    record_uniform(program.getUniformBlockName(i), result.reflection);
  }
  return result;
}

void warm_up_validator() {
  (void)validate_fragment(
      "#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n");
}

}  // namespace toyrun
