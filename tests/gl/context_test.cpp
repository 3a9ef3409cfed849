// The EGL device platform path without a GPU: the device enumeration runs (eglQueryDevicesEXT),
// skips Mesa's software device and falls back to the surfaceless platform. On a machine with a
// GPU the same code opens "egl-device" (docs/performance.md, "The GPU path").
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

bool has_gpu_node() {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev/dri", ec)) {
    if (e.path().filename().string().rfind("renderD", 0) == 0) return true;
  }
  return std::filesystem::exists("/dev/nvidia0", ec);
}

TEST(EglContext, WithoutAGpuTheDeviceSearchFallsBackToSurfaceless) {
  if (has_gpu_node()) GTEST_SKIP() << "this machine has a GPU render node: egl-device is expected";
  for (bool allow_device : {true, false}) {
    ContextOptions o;
    o.allow_device = allow_device;
    auto ctx = create_context(o);
    ASSERT_TRUE(ctx.ok()) << ctx.error().format();
    EXPECT_EQ((*ctx)->backend_name(), "egl-surfaceless") << "allow_device " << allow_device;
    EXPECT_TRUE((*ctx)->is_es());
  }
}

TEST(EglContext, AGpuRenderNodeGivesTheDevicePlatform) {
  if (!has_gpu_node()) GTEST_SKIP() << "no GPU render node (/dev/dri/renderD*, /dev/nvidia0)";
  auto ctx = create_context({});
  ASSERT_TRUE(ctx.ok()) << ctx.error().format();
  EXPECT_EQ((*ctx)->backend_name(), "egl-device");
}

}  // namespace
}  // namespace toyrun::testing
