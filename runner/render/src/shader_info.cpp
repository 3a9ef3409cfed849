#include "toyrun/shader_info.hpp"

#include "toyrun/pass_output.hpp"
#include "toyrun/session.hpp"

namespace toyrun {

ShaderInfo describe_loaded(const Scene& scene, const CompileReport& report,
                           const DeviceInfo& device) {
  ShaderInfo info;
  const PassDesc& image = scene.passes.back();
  info.shader = image.source.files.empty() ? image.name : image.source.files[0];
  info.usage = report.usage;
  info.device = device;
  info.warnings = scene.warnings;
  for (const Diagnostic& d : report.warnings) info.warnings.push_back(d);
  info.compile_ms = report.compile_ms;
  // The samplers the prelude declares (a Cube A pass's output is a samplerCube).
  const std::array<ChannelType, kChannelCount> declared = scene.sampler_types(image);
  for (int i = 0; i < kChannelCount; ++i) {
    const ChannelSpec& spec = image.channels[i];
    ChannelInfo& c = info.channels[i];
    c.configured = !spec.empty();
    c.read = info.usage.channels[i];
    c.type = spec.type;
    c.sampler_type = sampler_type_name(declared[i]);
    c.source = spec.source;
    c.origin = spec.origin;
    c.sampler = spec.sampler();
    // The renderer's rule (renderer.cpp, Renderer::load): a configured channel is loaded when the
    // program samples it or reads iChannelResolution.
    c.loaded = c.configured && (c.read || info.usage.channel_resolution);
    c.mipmapped = c.loaded && spec.type != ChannelType::kKeyboard &&
                  spec.type != ChannelType::kBuffer && c.sampler.filter == Filter::kMipmap;
  }
  info.knobs = find_knobs(image.source);
  // glslang's view from the load's own parse: no second compile of the pass.
  info.reflection_ok = report.reflection_ok;
  info.reflection = report.reflection;
  return info;
}

Result<ShaderInfo> inspect_shader(Session& session, const Scene& scene) {
  auto report = session.renderer().load(scene);
  if (!report) return std::move(report).error();
  ShaderInfo info = describe_loaded(scene, *report, session.device());
  info.passes = session.renderer().pass_schedule();
  for (size_t i = 0; i < info.passes.size() && i < scene.passes.size(); ++i) {
    PassSchedule& p = info.passes[i];
    const std::string shadertoy = shadertoy_pass_name(scene, static_cast<int>(i));
    if (p.name != shadertoy) p.file = p.name;
    p.name = shadertoy;
  }
  return info;
}

}  // namespace toyrun
