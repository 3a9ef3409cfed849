// Scenes from .glsl files: which file becomes which pass.
#include "toyrun/scene.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace toyrun {
namespace {

namespace fs = std::filesystem;

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("toyrun_scene_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

constexpr const char* kCube =
    "void mainCubemap(out vec4 c, in vec2 f, in vec3 ro, in vec3 rd) { c = vec4(rd, 1); }\n";
constexpr const char* kBuffer = "void mainImage(out vec4 c, in vec2 f) { c = vec4(1); }\n";

// A channel file that declares mainCubemap is Cube A: after the buffers whatever the order the
// channels name them, read as a cube map; a plain buffer file stays a 2D buffer.
TEST_F(SceneFiles, AFileDeclaringMainCubemapIsCubeAAfterTheBuffers) {
  write("cube.glsl", kCube);
  write("buf.glsl", kBuffer);
  const std::string image =
      write("image.glsl",
            "#iChannel0 \"file://cube.glsl\"\n#iChannel1 \"file://buf.glsl\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, vec3(1, 0, 0)); }\n");
  auto scene = load_scene(image);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene.value().passes.size(), 3u);
  const auto& passes = scene.value().passes;
  EXPECT_EQ(passes[0].kind, PassKind::kBuffer);
  EXPECT_EQ(fs::path(passes[0].name).filename(), "buf.glsl");
  EXPECT_EQ(passes[1].kind, PassKind::kCubeMap);
  EXPECT_EQ(fs::path(passes[1].name).filename(), "cube.glsl");
  EXPECT_EQ(passes[2].kind, PassKind::kImage);
  const auto types = scene.value().sampler_types(passes[2]);
  EXPECT_EQ(types[0], ChannelType::kCubeMap);
  EXPECT_EQ(types[1], ChannelType::kBuffer);
}

// mainCubemap in a comment or an inactive branch does not make a cube pass.
TEST_F(SceneFiles, MainCubemapInACommentIsStillABuffer) {
  write("buf.glsl", std::string("// void mainCubemap(\n#if 0\n") + kCube + "#endif\n" + kBuffer);
  const std::string image = write("image.glsl",
                                  "#iChannel0 \"file://buf.glsl\"\n"
                                  "void mainImage(out vec4 c, in vec2 f) { c = vec4(0); }\n");
  auto scene = load_scene(image);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene.value().passes[0].kind, PassKind::kBuffer);
}

TEST_F(SceneFiles, ASecondCubeFileIsAnInputError) {
  write("cube1.glsl", kCube);
  write("cube2.glsl", kCube);
  const std::string image =
      write("image.glsl",
            "#iChannel0 \"file://cube1.glsl\"\n#iChannel2 \"file://cube2.glsl\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(0); }\n");
  auto scene = load_scene(image);
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().kind, ErrorKind::kInput);
  EXPECT_EQ(scene.error().message, (dir_ / "image.glsl").string() +
                                       ":2: a second Cube A pass (a file that declares "
                                       "mainCubemap; Shadertoy has one)");
}

// Four buffers and a cube: the cube does not count against Shadertoy's four buffers.
TEST_F(SceneFiles, CubeADoesNotCountAsABuffer) {
  write("cube.glsl", kCube);
  std::string image_text = "#iChannel0 \"file://cube.glsl\"\n";
  for (char b = 'a'; b <= 'd'; ++b) {
    write(std::string("b") + b + ".glsl", kBuffer);
  }
  write("chain.glsl",
        "#iChannel0 \"file://ba.glsl\"\n#iChannel1 \"file://bb.glsl\"\n"
        "#iChannel2 \"file://bc.glsl\"\n" +
            std::string(kBuffer));
  image_text += "#iChannel1 \"file://chain.glsl\"\n";
  image_text += "void mainImage(out vec4 c, in vec2 f) { c = vec4(0); }\n";
  auto scene = load_scene(write("image.glsl", image_text));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene.value().passes.size(), 6u);  // chain, ba, bb, bc, Cube A, Image
  EXPECT_EQ(scene.value().passes[4].kind, PassKind::kCubeMap);
}

}  // namespace
}  // namespace toyrun
