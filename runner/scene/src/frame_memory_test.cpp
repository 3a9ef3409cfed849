#include "toyrun/frame_memory.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace toyrun {
namespace {

constexpr uint64_t kGiB = uint64_t{1} << 30;

// The figures by hand: 16384^2 = 2^28 pixels; RGBA32F is 16 bytes each = 4 GiB per texture,
// 16/3 GiB with its mip chain.
TEST(FrameMemory, BytesAddUpTheTargetTheReadBackAndEveryBufferTexture) {
  FrameFootprint f{16384, 16384, true, 0, 0, false, true};
  // target + read-back, 4 GiB each, + the read-back's RGBA8 copy (what a PNG is written from),
  // 4 bytes a pixel.
  EXPECT_EQ(frame_bytes(f), 9 * kGiB);
  f.buffers = 4;
  // + 4 passes x 2 textures x (4 GiB + 4/3 GiB)
  EXPECT_EQ(frame_bytes(f), 9 * kGiB + 4 * 2 * (4 * kGiB + 4 * kGiB / 3));
  f.software = false;  // a GPU keeps its textures: only the read-back is in this process
  EXPECT_EQ(frame_bytes(f), 5 * kGiB);
  FrameFootprint small{800, 450, false, 0, 1, false, true};
  // RGBA8 target + read-back, + Cube A: 2 x 6 faces x 1024^2 x 8 bytes x 4/3
  const uint64_t face = 1024 * 1024 * 8;
  EXPECT_EQ(frame_bytes(small), 2 * 800 * 450 * 4 + 2 * 6 * (face + face / 3));
}

TEST(FrameMemory, AFrameLargerThanTheMemoryAvailableIsAUsageErrorWithItsFigures) {
  // 8192^2 = 2^26 pixels: 1 GiB target + 1 GiB read-back + 1/4 GiB RGBA8 copy + 2 passes x 2
  // textures x 4/3 GiB = 7.58 GiB.
  const FrameFootprint f{8192, 8192, true, 2, 0, false, true};
  Status s = check_frame_memory(f, 5 * kGiB);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
  EXPECT_EQ(s.error().message,
            "target size 8192x8192: the frame needs 7.6 GiB (RGBA32F target, read-back and RGBA8 "
            "copy, 2 buffer pass(es) x 2 RGBA32F, in the software rasterizer's memory), more than "
            "the 5.0 GiB of memory available");
  EXPECT_TRUE(check_frame_memory(f, 8 * kGiB));
  EXPECT_TRUE(check_frame_memory(f, std::nullopt));  // unknown: not refused
  EXPECT_TRUE(check_frame_memory(FrameFootprint{800, 450, false, 4, 1, true, true}, 1 * kGiB));
}

// llvmpipe allocates at most 2 GiB for one texture, its mip chain included, whatever the memory
// free: a 16384x16384 RGBA32F target (4 GiB, 16/3 GiB with the chain) passed the memory check
// on a machine with 22 GiB free, prefaulted 4 GiB and failed in the driver (exit 5) after 21 s.
TEST(FrameMemory, ATexturePastTheSoftwareRasterizersLimitIsRefused) {
  const FrameFootprint f{16384, 16384, true, 0, 0, false, true};
  Status s = check_frame_memory(f, 64 * kGiB);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
  EXPECT_EQ(s.error().message,
            "target size 16384x16384: its RGBA32F Image target needs 5.3 GiB with its mip chain, "
            "more than the 2.0 GiB the software rasterizer allocates for one texture");
  EXPECT_TRUE(check_frame_memory(FrameFootprint{16384, 16384, true, 0, 0, false, false},
                                 64 * kGiB));  // a GPU's own limits
  // RGBA8: 1 GiB, 4/3 GiB with the chain; a buffer pass's RGBA32F texture of that size is not.
  EXPECT_TRUE(
      check_frame_memory(FrameFootprint{16384, 16384, false, 0, 0, false, true}, 64 * kGiB));
  Status buffer =
      check_frame_memory(FrameFootprint{16384, 16384, false, 1, 0, false, true}, 64 * kGiB);
  ASSERT_FALSE(buffer);
  EXPECT_NE(buffer.error().message.find(": a buffer pass's RGBA32F texture needs 5.3 GiB"),
            std::string::npos)
      << buffer.error().message;
  // The largest RGBA32F heights llvmpipe (Mesa 22.3) allocated, by bisection with
  // glTexImage2D: 6140 rows at 16384 wide, 12284 at 8192, 10064 at 10000.
  EXPECT_LE(software_texture_bytes(16384, 6140, 16), kSoftwareMaxTextureBytes);
  EXPECT_GT(software_texture_bytes(16384, 6141, 16), kSoftwareMaxTextureBytes);
  EXPECT_LE(software_texture_bytes(8192, 12284, 16), kSoftwareMaxTextureBytes);
  EXPECT_GT(software_texture_bytes(8192, 12285, 16), kSoftwareMaxTextureBytes);
  EXPECT_LE(software_texture_bytes(10000, 10064, 16), kSoftwareMaxTextureBytes);
  EXPECT_GT(software_texture_bytes(10000, 10065, 16), kSoftwareMaxTextureBytes);
  EXPECT_EQ(software_texture_bytes(1, 1, 4), 4u * 4 * 4);  // one 4x4 block
  // Just past the limit both round to 2.0 GiB: the message gives the bytes.
  EXPECT_EQ(check_frame_memory(FrameFootprint{16384, 6141, true, 0, 0, false, true}, 64 * kGiB)
                .error()
                .message,
            "target size 16384x6141: its RGBA32F Image target needs " +
                std::to_string(software_texture_bytes(16384, 6141, 16)) +
                " bytes with its mip chain, more than the 2147483648 bytes the software "
                "rasterizer allocates for one texture");
}

// Buffers and Cube A count, the Image pass does not.
TEST(FrameMemory, FootprintCountsBufferAndCubePasses) {
  const std::vector<PassKind> kinds = {PassKind::kBuffer, PassKind::kBuffer, PassKind::kCubeMap,
                                       PassKind::kImage};
  const FrameFootprint f = frame_footprint(320, 180, true, kinds, [](PassKind k) { return k; });
  EXPECT_EQ(f.width, 320);
  EXPECT_EQ(f.height, 180);
  EXPECT_TRUE(f.float_target);
  EXPECT_EQ(f.buffers, 2);
  EXPECT_EQ(f.cube_buffers, 1);
  EXPECT_FALSE(f.zero_buffer);
}

TEST(FrameMemory, AvailableMemoryIsKnownOnLinux) {
  auto available = available_memory_bytes();
  ASSERT_TRUE(available.has_value());
  EXPECT_GT(*available, 0u);
}

}  // namespace
}  // namespace toyrun
