// toyrun info's description of a loaded scene (describe_loaded), without GL: the compile's
// report is given.
#include "toyrun/shader_info.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace toyrun {
namespace {

namespace fs = std::filesystem;

// An Image pass reading a Cube A pass (iChannel0) and a Buffer A pass (iChannel1): the prelude
// declares samplerCube and sampler2D, and info says the same.
TEST(ShaderInfo, SamplerTypesAreThePreludes) {
  const fs::path dir =
      fs::temp_directory_path() / ("toyrun_shader_info_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "export.json").string();
  const std::string code = R"("void mainImage(out vec4 c, in vec2 f) { c = vec4(0.0); }")";
  const std::string cube = R"(void mainCubemap(out vec4 c, in vec2 f, in vec3 o, in vec3 d) )"
                           R"({ c = vec4(0.0); })";
  std::ofstream(path) << R"({"Shader": {"renderpass": [)"
                      << R"({"type": "cubemap", "name": "Cube A", "code": ")" << cube
                      << R"(", "inputs": [], "outputs": [{"id": 41, "channel": 0}]},)"
                      << R"({"type": "buffer", "name": "Buffer A", "code": )" << code
                      << R"(, "inputs": [], "outputs": [{"id": 257, "channel": 0}]},)"
                      << R"({"type": "image", "name": "Image", "code": )" << code
                      << R"(, "inputs": [{"channel": 0, "ctype": "cubemap", "id": 41},)"
                      << R"({"channel": 1, "ctype": "buffer", "id": 257}], "outputs": []}]}})";
  auto scene = load_shadertoy_json(path);
  fs::remove_all(dir);
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  const ShaderInfo info = describe_loaded(*scene, CompileReport{}, DeviceInfo{});
  EXPECT_EQ(info.channels[0].sampler_type, "samplerCube");
  EXPECT_EQ(info.channels[1].sampler_type, "sampler2D");
  EXPECT_EQ(info.channels[2].sampler_type, "sampler2D");  // not configured
}

}  // namespace
}  // namespace toyrun
