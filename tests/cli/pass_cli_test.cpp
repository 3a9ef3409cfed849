// `toyrun render --pass NAME`: a buffer's raw RGBA32F values in an EXR, its PNG quantised as the
// Image pass's RGBA8 target, a feedback buffer's state at the frame asked for (one frame and a
// sequence) and Cube A's six face files.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::testing {
namespace {

Image read_or_fail(const std::string& path) {
  auto img = read_image(path);
  EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().format());
  return img.ok() ? std::move(img).value() : Image{};
}

// Buffer A writes known values: fragCoord (pixel centres, x + 0.5), a negative and a value far
// above 1, as a depth or position pass does. The Image pass shows something else (a constant),
// so reading the wrong pass is seen.
void write_known_buffer_scene(const TempDir& tmp) {
  tmp.write("known_a.glsl",
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(f, -1.5, 1000.0); }\n");
  tmp.write("known.glsl",
            "#iChannel0 \"file://known_a.glsl\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(0.25) + 0.0 * texelFetch(iChannel0, "
            "ivec2(f), 0); }\n");
}

TEST(PassCli, FloatExrKeepsTheBufferRawValues) {
  TempDir tmp;
  write_known_buffer_scene(tmp);
  for (const char* name : {"Buffer A", "a", "bufferA"}) {
    CommandResult r = run_toyrun(
        std::string("render known.glsl --pass '") + name + "' --float -o a.exr --size 8x4",
        tmp.path());
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    Image img = read_or_fail(tmp.file("a.exr"));
    ASSERT_EQ(img.format, PixelFormat::kRGBA32F);
    ASSERT_EQ(img.width, 8);
    ASSERT_EQ(img.height, 4);
    for (int row = 0; row < 4; ++row) {
      const int y = 3 - row;  // the file's top row is fragCoord's last
      for (int x = 0; x < 8; ++x) {
        EXPECT_EQ(img.at(x, row, 0), x + 0.5f) << x << "," << y;
        EXPECT_EQ(img.at(x, row, 1), y + 0.5f) << x << "," << y;
        EXPECT_EQ(img.at(x, row, 2), -1.5f) << x << "," << y;    // negatives survive
        EXPECT_EQ(img.at(x, row, 3), 1000.0f) << x << "," << y;  // above 1 too
      }
    }
    std::filesystem::remove(tmp.file("a.exr"));
  }
  // The Image pass is still the default.
  CommandResult image = run_toyrun("render known.glsl --float -o i.exr --size 8x4", tmp.path());
  ASSERT_EQ(image.exit_code, 0) << image.err;
  EXPECT_EQ(read_or_fail(tmp.file("i.exr")).at(3, 2, 0), 0.25f);
}

// A buffer to PNG clamps and rounds as an RGBA8 Image target does: the same expression drawn
// by the Image pass of a one-pass shader gives the same colour bytes. Alpha is the buffer's own
// (the Image pass forces it to 1), rounded as round(clamp(a, 0, 1) * 255).
TEST(PassCli, PngOfABufferIsQuantisedAsTheImagePass) {
  TempDir tmp;
  // Below 0, within [0, 1] at many levels, and above 1, per channel.
  const std::string expr =
      "vec4(f.x / 32.0 * 1.4 - 0.2, f.y / 24.0, -0.5 + f.x / 16.0, 2.0 - f.y / 8.0)";
  tmp.write("b.glsl", "void mainImage(out vec4 c, in vec2 f) { c = " + expr + "; }\n");
  tmp.write("scene.glsl",
            "#iChannel0 \"file://b.glsl\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(1) - texelFetch(iChannel0, "
            "ivec2(f), 0); }\n");
  ASSERT_EQ(run_toyrun("render scene.glsl --pass A -o buf.png --size 32x24", tmp.path()).exit_code,
            0);
  ASSERT_EQ(run_toyrun("render b.glsl -o img.png --size 32x24", tmp.path()).exit_code, 0);
  Image buf = read_or_fail(tmp.file("buf.png"));
  Image img = read_or_fail(tmp.file("img.png"));
  ASSERT_EQ(buf.format, PixelFormat::kRGBA8);
  ASSERT_EQ(buf.bytes.size(), img.bytes.size());
  int zeros = 0, full = 0, between = 0;
  for (int row = 0; row < 24; ++row) {
    for (int x = 0; x < 32; ++x) {
      for (int c = 0; c < 3; ++c) {
        const uint8_t b = buf.row(row)[4 * x + c];
        ASSERT_EQ(b, img.row(row)[4 * x + c]) << x << "," << row << " channel " << c;
        zeros += b == 0;
        full += b == 255;
        between += b > 0 && b < 255;
      }
      const float a = 2.0f - (23 - row + 0.5f) / 8.0f;
      const auto want = static_cast<uint8_t>(std::floor(std::clamp(a, 0.0f, 1.0f) * 255 + 0.5f));
      EXPECT_EQ(buf.row(row)[4 * x + 3], want) << x << "," << row << " alpha";
    }
  }
  EXPECT_GT(zeros, 0);  // the comparison covered clamping at both ends and rounding
  EXPECT_GT(full, 0);
  EXPECT_GT(between, 100);
}

// Buffer A adds 1 to itself every frame: at frame N it holds N + 1 (frames 0..N drawn).
void write_counter_scene(const TempDir& tmp) {
  tmp.write("count_a.glsl",
            "#iChannel0 \"self\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) + "
            "vec4(1.0, 0.0, 0.0, 0.0); }\n");
  tmp.write("count.glsl",
            "#iChannel0 \"file://count_a.glsl\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) * "
            "0.0; }\n");
}

TEST(PassCli, FeedbackBufferShowsItsStateAtTheFrame) {
  TempDir tmp;
  write_counter_scene(tmp);
  CommandResult one =
      run_toyrun("render count.glsl --pass a --float --frame 5 -o f5.exr --size 4x4", tmp.path());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(read_or_fail(tmp.file("f5.exr")).at(1, 1, 0), 6.0f);
  CommandResult seq = run_toyrun(
      "render count.glsl --pass a --float --frames 3:5 -o 'seq/f%04d.exr' --size 4x4", tmp.path());
  ASSERT_EQ(seq.exit_code, 0) << seq.err;
  for (int f = 3; f <= 5; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "seq/f%04d.exr", f);
    EXPECT_EQ(read_or_fail(tmp.file(name)).at(2, 3, 0), static_cast<float>(f + 1)) << name;
  }
}

// OpenGL's cube map faces (GL 4.6, table 8.19): the direction of face coordinates (sc, tc) in
// [-1, 1], faces in the order +X, -X, +Y, -Y, +Z, -Z.
std::array<double, 3> face_direction(int face, double sc, double tc) {
  switch (face) {
    case 0:
      return {1, -tc, -sc};
    case 1:
      return {-1, -tc, sc};
    case 2:
      return {sc, 1, tc};
    case 3:
      return {sc, -1, -tc};
    case 4:
      return {sc, -tc, 1};
    default:
      return {-sc, -tc, -1};
  }
}

TEST(PassCli, CubeAWritesSixFacesWithSuffixes) {
  TempDir tmp;
  tmp.write("cube.json", R"json({"Shader": {"renderpass": [
      {"name": "Cube A", "type": "cubemap", "inputs": [], "outputs": [{"id": "4dX3Rr", "channel": 0}],
       "code": "void mainCubemap(out vec4 c, in vec2 f, in vec3 ro, in vec3 rd) { c = vec4(rd * 0.5 + 0.5, 1.0); }"},
      {"name": "Image", "type": "image", "outputs": [{"id": 37, "channel": 0}],
       "inputs": [{"id": "4dX3Rr", "channel": 0, "ctype": "cubemap",
                   "sampler": {"filter": "linear", "wrap": "clamp", "vflip": "false"}}],
       "code": "void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, vec3(1, 0, 0)); }"}
    ]}})json");
  CommandResult r =
      run_toyrun("render cube.json --pass 'Cube A' -o out/cube.png --size 8x8", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const char* suffixes[6] = {"px", "nx", "py", "ny", "pz", "nz"};
  for (int face = 0; face < 6; ++face) {
    const std::string name = std::string("out/cube_") + suffixes[face] + ".png";
    Image img = read_or_fail(tmp.file(name));
    ASSERT_EQ(img.width, 1024) << name;
    ASSERT_EQ(img.height, 1024) << name;
    // Texel (s, t) of a face is direction face_direction(2s - 1, 2t - 1); the file's rows run
    // from t = 1 down (t grows upwards, as the 2D passes' y).
    for (int x : {0, 100, 511, 900, 1023}) {
      for (int row : {0, 333, 512, 1023}) {
        const double s = (x + 0.5) / 1024, t = (1023 - row + 0.5) / 1024;
        std::array<double, 3> d = face_direction(face, 2 * s - 1, 2 * t - 1);
        const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int c = 0; c < 3; ++c) {
          // RGBA16F storage then 8 bits: within one step of 1/255.
          EXPECT_NEAR(img.at(x, row, c), d[c] / len * 0.5 + 0.5, 1.5 / 255)
              << name << " pixel " << x << "," << row << " channel " << c;
        }
      }
    }
  }
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out/cube.png")));
  // Cube A is not a video.
  CommandResult video =
      run_toyrun("render cube.json --pass cube -o cube.mp4 --frames 0:1 --size 8x8", tmp.path());
  EXPECT_EQ(video.exit_code, 2) << video.err;
}

// The names toyrun info shows are the names --pass takes.
TEST(PassCli, InfoShowsTheNamesPassTakes) {
  TempDir tmp;
  write_counter_scene(tmp);
  CommandResult info = run_toyrun("info count.glsl --json", tmp.path());
  ASSERT_EQ(info.exit_code, 0) << info.err;
  auto j = nlohmann::json::parse(info.out);
  ASSERT_EQ(j["passes"].size(), 2u);
  EXPECT_TRUE(j["passes"][0]["file"].get<std::string>().ends_with("count_a.glsl"))
      << j["passes"][0];
  for (const auto& p : j["passes"]) {
    const std::string name = p["name"];
    CommandResult r =
        run_toyrun("render count.glsl --pass '" + name + "' -o p.png --size 4x4", tmp.path());
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  }
  EXPECT_EQ(j["passes"][0]["name"], "Buffer A");
  EXPECT_EQ(j["passes"][1]["name"], "Image");
}

}  // namespace
}  // namespace toyrun::testing
