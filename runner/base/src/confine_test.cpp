// Confinement rules without GL: what lies inside a folder (.. and symbolic links resolved), and
// the loader's #include / #iChannel checks with and without media_dirs.
#include "toyrun/confine.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "toyrun/scene.hpp"
#include "toyrun/source.hpp"

namespace toyrun {
namespace {

namespace fs = std::filesystem;

class Confine : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("toyrun_confine_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "shader" / "lib");
    fs::create_directories(root_ / "other");
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string at(const std::string& rel) const { return (root_ / rel).string(); }
  void write(const std::string& rel, const std::string& text) const {
    std::ofstream(root_ / rel) << text;
  }
  fs::path root_;
};

TEST_F(Confine, InsideFollowsDotDotAndLinks) {
  EXPECT_TRUE(path_is_inside(at("shader/lib/a.glsl"), at("shader")));
  EXPECT_TRUE(path_is_inside(at("shader/lib/../a.glsl"), at("shader")));
  EXPECT_TRUE(path_is_inside(at("shader"), at("shader/")));
  EXPECT_FALSE(path_is_inside(at("shader/../other/a.glsl"), at("shader")));
  EXPECT_FALSE(path_is_inside(at("shaderX/a.glsl"), at("shader")));  // a prefix is not a folder
  fs::create_directory_symlink(root_ / "other", root_ / "shader" / "link");
  EXPECT_FALSE(path_is_inside(at("shader/link/a.glsl"), at("shader")));  // leads outside
}

TEST_F(Confine, MessageNamesThePathAndTheFlag) {
  Status s = check_confined(at("shader/../other/x.png"), at("shader"), {}, "iChannel0 \"x\":");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().kind, ErrorKind::kInput);
  const std::string& m = s.error().message;
  EXPECT_EQ(m, "iChannel0 \"x\": " + at("shader/../other/x.png") + " is outside " + at("shader") +
                   " (the shader's or export's folder, symbolic links followed); allow its folder with "
                   "SceneOptions.media_dirs DIR");
  EXPECT_TRUE(check_confined(at("shader/../other/x.png"), at("shader"), {at("other")}, "x"));
}

TEST_F(Confine, LoaderRefusesIncludesAndChannelsOutsideUnlessAllowed) {
  const std::string main = "void mainImage(out vec4 c, in vec2 f) { c = vec4(1); }\n";
  write("other/common.glsl", "float k() { return 1.0; }\n");
  write("shader/lib/inner.glsl", "float j() { return 1.0; }\n");
  write("shader/ok.glsl", "#include \"lib/inner.glsl\"\n" + main);
  write("shader/inc.glsl", "#include \"../other/common.glsl\"\n" + main);
  write("shader/chan.glsl", "#iChannel0 \"file://../other/tex.png\"\n" + main);
  EXPECT_TRUE(load_source(at("shader/ok.glsl")));

  auto inc = load_source(at("shader/inc.glsl"));
  ASSERT_FALSE(inc);
  EXPECT_EQ(inc.error().kind, ErrorKind::kInput);
  ASSERT_EQ(inc.error().diagnostics.size(), 1u);
  EXPECT_EQ(inc.error().diagnostics[0].line, 1);
  EXPECT_NE(inc.error().diagnostics[0].message.find("#include \"../other/common.glsl\": "),
            std::string::npos);
  EXPECT_NE(inc.error().diagnostics[0].message.find("SceneOptions.media_dirs"), std::string::npos);

  auto chan = load_source(at("shader/chan.glsl"));
  ASSERT_FALSE(chan);
  EXPECT_NE(chan.error().message.find("iChannel0 \"file://../other/tex.png\": "), std::string::npos)
      << chan.error().message;

  LoadOptions allowed;
  allowed.media_dirs = {at("other")};
  EXPECT_TRUE(load_source(at("shader/inc.glsl"), allowed));
  EXPECT_TRUE(load_source(at("shader/chan.glsl"), allowed));
}

// Every face of a cube map is checked as a 2D texture is: a "{}" pattern's faces, a face folder's
// files and an export's _1.._5 faces that are symbolic links out of the folder are refused.
TEST_F(Confine, CubeMapFacesLinkedOutsideAreRefusedLikeATexture) {
  const std::string main = "void mainImage(out vec4 c, in vec2 f) { c = vec4(1); }\n";
  write("other/secret.png", "not read");
  fs::create_directories(root_ / "shader" / "faces");
  for (const char* face : {"px", "nx", "py", "ny", "pz", "nz"}) {
    write(std::string("shader/sky_") + face + ".png", "x");
    write(std::string("shader/faces/") + face + ".png", "x");
  }
  write("shader/pattern.glsl", "#iChannel0 \"file://sky_{}.png\"\n" + main);
  write("shader/folder.glsl", "#iChannel0 \"file://faces\"\n" + main);
  EXPECT_TRUE(load_source(at("shader/pattern.glsl")));  // faces inside: fine
  EXPECT_TRUE(load_source(at("shader/folder.glsl")));

  fs::remove(root_ / "shader" / "sky_ny.png");
  fs::create_symlink(root_ / "other" / "secret.png", root_ / "shader" / "sky_ny.png");
  auto pattern = load_source(at("shader/pattern.glsl"));
  ASSERT_FALSE(pattern);
  EXPECT_EQ(pattern.error().kind, ErrorKind::kInput);
  EXPECT_EQ(pattern.error().message,
            "iChannel0 \"file://sky_{}.png\": " + at("shader/sky_ny.png") + " is outside " +
                at("shader") +
                " (the shader's or export's folder, symbolic links followed); allow its folder "
                "with SceneOptions.media_dirs DIR");
  ASSERT_EQ(pattern.error().diagnostics.size(), 1u);
  EXPECT_EQ(pattern.error().diagnostics[0].line, 1);

  fs::remove(root_ / "shader" / "faces" / "pz.png");
  fs::create_symlink(root_ / "other" / "secret.png", root_ / "shader" / "faces" / "pz.png");
  auto folder = load_source(at("shader/folder.glsl"));
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().message,
            "iChannel0 \"file://faces\": " + at("shader/faces/pz.png") + " is outside " +
                at("shader") +
                " (the shader's or export's folder, symbolic links followed); allow its folder "
                "with SceneOptions.media_dirs DIR");
  LoadOptions allowed;
  allowed.media_dirs = {at("other")};
  EXPECT_TRUE(load_source(at("shader/pattern.glsl"), allowed));
  EXPECT_TRUE(load_source(at("shader/folder.glsl"), allowed));

  // An export's cube map: <hash>.png beside it and its faces <hash>_1.._5.png.
  for (const char* face : {"", "_1", "_2", "_3", "_4", "_5"}) {
    write(std::string("shader/cube") + face + ".png", "x");
  }
  write("shader/export.json",
        R"({"Shader": {"renderpass": [{"name": "Image", "type": "image", "code": )"
        R"("void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, vec3(1)); }", )"
        R"("inputs": [{"channel": 0, "ctype": "cubemap", "id": 1, "src": "/media/a/cube.png"}], )"
        R"("outputs": [{"id": 37, "channel": 0}]}]}})");
  EXPECT_TRUE(load_shadertoy_json(at("shader/export.json")));
  fs::remove(root_ / "shader" / "cube_3.png");
  fs::create_symlink(root_ / "other" / "secret.png", root_ / "shader" / "cube_3.png");
  auto json = load_shadertoy_json(at("shader/export.json"));
  ASSERT_FALSE(json);
  EXPECT_EQ(json.error().kind, ErrorKind::kInput);
  EXPECT_NE(json.error().message.find("media input '/media/a/cube.png': " +
                                      at("shader/cube_3.png") + " is outside " + at("shader")),
            std::string::npos)
      << json.error().message;
}

}  // namespace
}  // namespace toyrun
