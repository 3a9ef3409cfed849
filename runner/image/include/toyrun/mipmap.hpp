// Mipmap chains built on the CPU. GL's glGenerateMipmap leaves the filter to the
// driver (llvmpipe and softpipe need not agree) and costs ~85 ms for a 256-px cube map on
// llvmpipe (it JIT-compiles a blit shader); a 2x2 box filter here is deterministic and ~1 ms.
#pragma once

#include <vector>

#include "toyrun/image.hpp"

namespace toyrun {

// Level 1 onwards of `base` (level 0 is `base` itself): each level is floor(size / 2) (at least
// 1) and each texel the mean of the 2x2 (or, at an odd edge, 1x2 / 2x1 / 1x1) block below it.
// RGBA8 rounds to nearest.
std::vector<Image> build_mip_chain(const Image& base);

}  // namespace toyrun
