// point_cloud.hpp: which pixels become points, the PLY header's exact text and the body's bytes.
#include "toyrun/point_cloud.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

namespace toyrun {
namespace {

// 3x2 positions, top row first; pixel (x, y) from the bottom left holds (x, y, 10 + x, w).
Image positions(float w_of_hit = 1.0f) {
  Image img = Image::make(3, 2, PixelFormat::kRGBA32F);
  for (int row = 0; row < 2; ++row) {
    float* p = reinterpret_cast<float*>(img.row(row));
    const int y = 1 - row;
    for (int x = 0; x < 3; ++x, p += 4) {
      p[0] = static_cast<float>(x);
      p[1] = static_cast<float>(y);
      p[2] = 10.0f + static_cast<float>(x);
      p[3] = (x + y) % 2 == 0 ? w_of_hit : 0.0f;  // hits: (0,0), (2,0), (1,1)
    }
  }
  return img;
}

// Each pixel's colour is (x, y, 7) with rows top first.
Image colors() {
  Image img = Image::make(3, 2, PixelFormat::kRGBA8);
  for (int row = 0; row < 2; ++row) {
    for (int x = 0; x < 3; ++x) {
      uint8_t* c = img.row(row) + 4 * x;
      c[0] = static_cast<uint8_t>(x);
      c[1] = static_cast<uint8_t>(1 - row);
      c[2] = 7;
      c[3] = 255;
    }
  }
  return img;
}

TEST(PointCloud, HitsInFragCoordOrderWithTheirColours) {
  auto r = extract_point_cloud(positions(), colors(), "Buffer A");
  ASSERT_TRUE(r.ok()) << r.error().format();
  ASSERT_EQ(r->size(), 3u);
  const int expect[3][2] = {{0, 0}, {2, 0}, {1, 1}};  // bottom row first, left to right
  for (int i = 0; i < 3; ++i) {
    const CloudPoint& p = (*r)[static_cast<size_t>(i)];
    EXPECT_EQ(p.x, static_cast<float>(expect[i][0])) << i;
    EXPECT_EQ(p.y, static_cast<float>(expect[i][1])) << i;
    EXPECT_EQ(p.z, 10.0f + static_cast<float>(expect[i][0])) << i;
    EXPECT_EQ(p.red, expect[i][0]) << i;  // the colour of the same pixel
    EXPECT_EQ(p.green, expect[i][1]) << i;
    EXPECT_EQ(p.blue, 7) << i;
  }
}

TEST(PointCloud, OnlyWExactlyOneIsAHit) {
  auto r = extract_point_cloud(positions(0.999f), colors(), "Buffer A");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kInput);
  EXPECT_EQ(r.error().message,
            "Buffer A: no pixel has w = 1 (a hit), so there is no point to write");
}

TEST(PointCloud, NonFiniteHitNamesItsPixel) {
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity()}) {
    Image pos = positions();
    reinterpret_cast<float*>(pos.row(0))[4 * 1 + 2] = bad;  // pixel (1, 1): a hit, z bad
    auto r = extract_point_cloud(pos, colors(), "--pointcloud-pass Buffer A");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().message,
              "--pointcloud-pass Buffer A: pixel (1, 1) from the bottom left has w = 1 but a "
              "position that is not finite");
  }
  Image miss = positions();
  reinterpret_cast<float*>(miss.row(0))[0] = std::nanf("");  // pixel (0, 1): a miss, ignored
  EXPECT_TRUE(extract_point_cloud(miss, colors(), "Buffer A").ok());
}

TEST(PointCloud, SizesMustMatch) {
  Image small = Image::make(2, 2, PixelFormat::kRGBA8);
  EXPECT_FALSE(extract_point_cloud(positions(), small, "Buffer A").ok());
  EXPECT_FALSE(extract_point_cloud(colors(), colors(), "Buffer A").ok());
}

TEST(PointCloud, HeaderText) {
  EXPECT_EQ(ply_header(42),
            "ply\n"
            "format binary_little_endian 1.0\n"
            "comment toyrun point cloud: the hit pixels (w = 1) of a position pass\n"
            "element vertex 42\n"
            "property float x\n"
            "property float y\n"
            "property float z\n"
            "property uchar red\n"
            "property uchar green\n"
            "property uchar blue\n"
            "end_header\n");
}

TEST(PointCloud, BodyIsLittleEndianFloatsThenThreeBytes) {
  // 1.0f is 0x3f800000, -2.5f is 0xc0200000, 0x1p-149 (the least subnormal) is 0x00000001.
  const std::vector<CloudPoint> pts = {{1.0f, -2.5f, 0x1p-149f, 1, 2, 255},
                                       {0.0f, 1.0f, -2.5f, 9, 8, 7}};
  const std::string bytes = ply_bytes(pts);
  const std::string header = ply_header(2);
  ASSERT_EQ(bytes.size(), header.size() + 2 * 15);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  const std::string body = bytes.substr(header.size());
  const unsigned char expect[30] = {0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x20, 0xc0, 0x01, 0x00,
                                    0x00, 0x00, 1,    2,    255,  0x00, 0x00, 0x00, 0x00, 0x00,
                                    0x00, 0x80, 0x3f, 0x00, 0x00, 0x20, 0xc0, 9,    8,    7};
  for (size_t i = 0; i < 30; ++i) {
    EXPECT_EQ(static_cast<unsigned char>(body[i]), expect[i]) << "byte " << i;
  }
}

TEST(PointCloud, WrittenFileHoldsTheBytes) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("toyrun_cloud_" + std::to_string(::getpid()) + ".ply"))
                               .string();
  const std::vector<CloudPoint> pts = {{1.0f, 2.0f, 3.0f, 4, 5, 6}};
  ASSERT_TRUE(write_ply(path, pts).ok());
  std::ifstream in(path, std::ios::binary);
  const std::string got((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(got, ply_bytes(pts));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace toyrun
