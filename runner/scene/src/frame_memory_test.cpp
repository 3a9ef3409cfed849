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
  EXPECT_EQ(frame_bytes(f), 8 * kGiB);  // target + read-back
  f.buffers = 4;
  // + 4 passes x 2 textures x (4 GiB + 4/3 GiB)
  EXPECT_EQ(frame_bytes(f), 8 * kGiB + 4 * 2 * (4 * kGiB + 4 * kGiB / 3));
  f.software = false;  // a GPU keeps its textures: only the read-back is in this process
  EXPECT_EQ(frame_bytes(f), 4 * kGiB);
  FrameFootprint small{800, 450, false, 0, 1, false, true};
  // RGBA8 target + read-back, + Cube A: 2 x 6 faces x 1024^2 x 8 bytes x 4/3
  const uint64_t face = 1024 * 1024 * 8;
  EXPECT_EQ(frame_bytes(small), 2 * 800 * 450 * 4 + 2 * 6 * (face + face / 3));
}

TEST(FrameMemory, AFrameLargerThanTheMemoryAvailableIsAUsageErrorWithItsFigures) {
  const FrameFootprint f{16384, 16384, true, 2, 0, false, true};
  Status s = check_frame_memory(f, 20 * kGiB);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
  EXPECT_EQ(s.error().message,
            "target size 16384x16384: the frame needs 29.3 GiB (RGBA32F target and read-back, 2 "
            "buffer pass(es) x 2 RGBA32F, in the software rasterizer's memory), more than the "
            "20.0 GiB of memory available");
  EXPECT_TRUE(check_frame_memory(f, 30 * kGiB));
  EXPECT_TRUE(check_frame_memory(f, std::nullopt));  // unknown: not refused
  EXPECT_TRUE(check_frame_memory(FrameFootprint{800, 450, false, 4, 1, true, true}, 1 * kGiB));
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
