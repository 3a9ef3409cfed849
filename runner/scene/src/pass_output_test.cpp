// pass_output.hpp: the names --pass takes (those toyrun info shows) and Cube A's face files.
#include "toyrun/pass_output.hpp"

#include <gtest/gtest.h>

namespace toyrun {
namespace {

PassDesc pass(PassKind kind, const std::string& name) {
  PassDesc p;
  p.kind = kind;
  p.name = name;
  return p;
}

// A .glsl scene: buffers named by their files, in the order first met; the Image pass by its.
Scene glsl_scene() {
  Scene s;
  s.passes = {pass(PassKind::kBuffer, "dir/light.glsl"), pass(PassKind::kBuffer, "blur.glsl"),
              pass(PassKind::kImage, "dir/main.glsl")};
  return s;
}

// An export: its own names, which may skip letters.
Scene export_scene() {
  Scene s;
  s.passes = {pass(PassKind::kBuffer, "Buffer B"), pass(PassKind::kCubeMap, "Cube A"),
              pass(PassKind::kImage, "Image")};
  return s;
}

TEST(PassOutput, ShadertoyNamesOfGlslAndExportScenes) {
  const Scene g = glsl_scene();
  EXPECT_EQ(shadertoy_pass_name(g, 0), "Buffer A");
  EXPECT_EQ(shadertoy_pass_name(g, 1), "Buffer B");
  EXPECT_EQ(shadertoy_pass_name(g, 2), "Image");
  const Scene e = export_scene();
  EXPECT_EQ(shadertoy_pass_name(e, 0), "Buffer B");  // the export's, not its position's
  EXPECT_EQ(shadertoy_pass_name(e, 1), "Cube A");
  EXPECT_EQ(shadertoy_pass_name(e, 2), "Image");
}

TEST(PassOutput, SpellingsOfOneName) {
  const Scene g = glsl_scene();
  for (const char* name : {"Buffer A", "buffer a", "bufferA", "BUFFERA", "buffer_a", "buffer-A",
                           "A", "a", "dir/light.glsl"}) {
    auto r = find_pass(g, name, "--pass");
    ASSERT_TRUE(r.ok()) << name;
    EXPECT_EQ(*r, 0) << name;
  }
  EXPECT_EQ(*find_pass(g, "b", "--pass"), 1);
  EXPECT_EQ(*find_pass(g, "image", "--pass"), 2);
  EXPECT_EQ(*find_pass(g, "Image", "--pass"), 2);
  const Scene e = export_scene();
  EXPECT_EQ(*find_pass(e, "cube", "--pass"), 1);
  EXPECT_EQ(*find_pass(e, "cubea", "--pass"), 1);
  EXPECT_EQ(*find_pass(e, "Cube A", "--pass"), 1);
  EXPECT_EQ(*find_pass(e, "B", "--pass"), 0);
}

TEST(PassOutput, UnknownNameListsThePasses) {
  auto r = find_pass(glsl_scene(), "Buffer C", "--pass");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
  EXPECT_EQ(r.error().message,
            "--pass Buffer C: the scene has no such pass; its passes: Buffer A, Buffer B, Image");
  auto a = find_pass(export_scene(), "a", "--pointcloud-pass");  // the export has no Buffer A
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().message,
            "--pointcloud-pass a: the scene has no such pass; its passes: Buffer B, Cube A, Image");
  EXPECT_FALSE(find_pass(glsl_scene(), "Buffer", "--pass").ok());
  EXPECT_FALSE(find_pass(glsl_scene(), "", "--pass").ok());
}

TEST(PassOutput, CubeFacePaths) {
  EXPECT_EQ(cube_face_path("out/cube.png", 0), "out/cube_px.png");
  EXPECT_EQ(cube_face_path("out/cube.png", 5), "out/cube_nz.png");
  EXPECT_EQ(cube_face_path("f%04d.exr", 3), "f%04d_ny.exr");
  EXPECT_EQ(cube_face_path("dir.v2/cube", 2), "dir.v2/cube_py");
}

}  // namespace
}  // namespace toyrun
