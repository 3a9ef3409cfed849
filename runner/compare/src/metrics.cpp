// Pixel statistics and image comparison (max abs, RMSE, PSNR, SSIM, difference heatmap).
//
// Conventions:
// - Values are on the [0, 1] scale; RGBA8 is divided by 255.
// - stddev is the population standard deviation (divided by N).
// - NonFinite counts channel values (a pixel with NaN in R and G counts 2), and first_x/first_y
//   is the first pixel in row order (top row first) with any non-finite channel.
// - In a comparison, values differ by value_difference (metrics.hpp): non-finite values of one
//   class at the same pixel and channel (NaN and NaN, +Inf and +Inf, -Inf and -Inf) match and
//   differ by 0; any other pair with a NaN or an Inf differs by +Inf, so max_abs and rmse are +Inf,
//   psnr -Inf, fraction_over counts the pixel, ssim is 0 (where it is in R, G or B) and mean_diff
//   and stddev_diff of that channel are +Inf. Matching values enter SSIM's luma as 0 in both
//   images; the statistics behind mean_diff leave them out (compute_stats).
// - SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) is computed on the luma Y = 0.299R + 0.587G +
//   0.114B with an 11x11 Gaussian window (sigma 1.5), K1 = 0.01, K2 = 0.03, L = 1, over the
//   *valid* region only (window centres at least 5 px from the border, as in the reference
//   MATLAB ssim_index), and averaged. A dimension smaller than 11 px shrinks the window to that
//   size along it (same sigma), so a valid region of at least one pixel always exists.
//   Filtering is separable, in float, on values centred on each image's mean luma (which keeps
//   the variances free of cancellation; SSIM's formula is unchanged by it).
#include "toyrun/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

namespace toyrun {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kSsimWindow = 11;
constexpr double kSsimSigma = 1.5;
constexpr double kSsimC1 = 0.01 * 0.01;
constexpr double kSsimC2 = 0.03 * 0.03;
constexpr float kLumaR = 0.299f, kLumaG = 0.587f, kLumaB = 0.114f;

inline int histogram_bin(double v) {
  if (!(v > 0.0)) return 0;
  if (v >= 1.0) return kHistogramBins - 1;
  return std::min(kHistogramBins - 1, static_cast<int>(v * kHistogramBins));
}

void stats_rgba8(const Image& image, ImageStats& stats) {
  // One pass filling the four histograms; with 256 levels they hold everything else exactly.
  std::array<std::array<uint32_t, 256>, 4> counts{};
  const size_t pixels = static_cast<size_t>(image.width) * image.height;
  const uint8_t* p = image.bytes.data();
  for (size_t i = 0; i < pixels; ++i, p += 4) {
    ++counts[0][p[0]];
    ++counts[1][p[1]];
    ++counts[2][p[2]];
    ++counts[3][p[3]];
  }
  for (int c = 0; c < 4; ++c) {
    ChannelStats& s = stats.channels[c];
    uint64_t sum = 0;
    int lo = 255, hi = 0;
    for (int k = 0; k < 256; ++k) {
      if (counts[c][k] == 0) continue;
      sum += static_cast<uint64_t>(k) * counts[c][k];
      lo = std::min(lo, k);
      hi = std::max(hi, k);
    }
    const double mean = static_cast<double>(sum) / pixels;  // in levels
    double sq = 0;
    for (int k = 0; k < 256; ++k) sq += counts[c][k] * (k - mean) * (k - mean);
    s.mean = mean / 255.0;
    s.stddev = std::sqrt(sq / pixels) / 255.0;
    s.min = lo / 255.0;
    s.max = hi / 255.0;
    s.histogram = counts[c];  // level k is bin k: floor(k / 255 * 256) == k
  }
}

void stats_rgba32f(const Image& image, ImageStats& stats) {
  // Sums of (v - shift) and its square in double, shift = the channel's first finite value.
  struct Acc {
    uint64_t n = 0;
    double shift = 0, sum = 0, sumsq = 0;
    double lo = kInf, hi = -kInf;
  };
  std::array<Acc, 4> acc{};
  NonFinite& nf = stats.non_finite;
  const float* p = image.floats();
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x, p += 4) {
      for (int c = 0; c < 4; ++c) {
        const double v = p[c];
        if (!std::isfinite(v)) {
          (std::isnan(v) ? nf.nan_count : nf.inf_count)++;
          if (nf.first_x < 0) nf.first_x = x, nf.first_y = y;
          continue;
        }
        Acc& a = acc[c];
        if (a.n++ == 0) a.shift = v;
        const double d = v - a.shift;
        a.sum += d;
        a.sumsq += d * d;
        a.lo = std::min(a.lo, v);
        a.hi = std::max(a.hi, v);
        ++stats.channels[c].histogram[histogram_bin(v)];
      }
    }
  }
  for (int c = 0; c < 4; ++c) {
    const Acc& a = acc[c];
    ChannelStats& s = stats.channels[c];
    if (a.n == 0) continue;
    const double m = a.sum / a.n;
    s.mean = a.shift + m;
    s.stddev = std::sqrt(std::max(0.0, a.sumsq / a.n - m * m));
    s.min = a.lo;
    s.max = a.hi;
  }
}

// Row y of `image` as interleaved RGBA doubles on the [0, 1] scale.
void load_row(const Image& image, int y, double* out) {
  const size_t n = static_cast<size_t>(image.width) * 4;
  if (image.format == PixelFormat::kRGBA8) {
    const uint8_t* p = image.row(y);
    for (size_t i = 0; i < n; ++i) out[i] = p[i] / 255.0;
  } else {
    const float* p = reinterpret_cast<const float*>(image.row(y));
    for (size_t i = 0; i < n; ++i) out[i] = p[i];
  }
}

// Normalized Gaussian weights of a window of n taps centred on (n - 1) / 2.
std::vector<float> gaussian_weights(int n) {
  std::vector<double> w(n);
  double total = 0;
  for (int i = 0; i < n; ++i) {
    const double d = i - (n - 1) / 2.0;
    total += w[i] = std::exp(-d * d / (2 * kSsimSigma * kSsimSigma));
  }
  std::vector<float> out(n);
  for (int i = 0; i < n; ++i) out[i] = static_cast<float>(w[i] / total);
  return out;
}

// out[x] += w * in[x] for x < n, in blocks of 8 so that even -O2's cheap vectorizer handles it.
inline void axpy(float* __restrict out, const float* __restrict in, float w, int n) {
  int x = 0;
  for (; x + 8 <= n; x += 8) {
    for (int j = 0; j < 8; ++j) out[x + j] += w * in[x + j];
  }
  for (; x < n; ++x) out[x] += w * in[x];
}

// Mean SSIM of two luma planes (width * height, row major), see the notes at the top.
double mean_ssim(const std::vector<float>& a, const std::vector<float>& b, int width, int height) {
  const size_t count = a.size();
  double mean_a = 0, mean_b = 0;
  for (size_t i = 0; i < count; ++i) mean_a += a[i], mean_b += b[i];
  const float ca = static_cast<float>(mean_a / count), cb = static_cast<float>(mean_b / count);

  const std::vector<float> wx = gaussian_weights(std::min(kSsimWindow, width));
  const std::vector<float> wy = gaussian_weights(std::min(kSsimWindow, height));
  const int nx = static_cast<int>(wx.size()), ny = static_cast<int>(wy.size());
  const int out_w = width - nx + 1, out_h = height - ny + 1;

  // Horizontal pass: five planes (a, b, aa, bb, ab) of out_w x height.
  constexpr int kPlanes = 5;
  const size_t plane = static_cast<size_t>(out_w) * height;
  std::vector<float> h(plane * kPlanes, 0.0f);
  std::vector<float> src(static_cast<size_t>(width) * kPlanes);
  for (int y = 0; y < height; ++y) {
    float* s[kPlanes];
    for (int q = 0; q < kPlanes; ++q) s[q] = src.data() + static_cast<size_t>(width) * q;
    const float* ra = a.data() + static_cast<size_t>(y) * width;
    const float* rb = b.data() + static_cast<size_t>(y) * width;
    for (int x = 0; x < width; ++x) {
      const float va = ra[x] - ca, vb = rb[x] - cb;
      s[0][x] = va, s[1][x] = vb, s[2][x] = va * va, s[3][x] = vb * vb, s[4][x] = va * vb;
    }
    for (int q = 0; q < kPlanes; ++q) {
      float* out = h.data() + plane * q + static_cast<size_t>(y) * out_w;
      for (int k = 0; k < nx; ++k) axpy(out, s[q] + k, wx[k], out_w);
    }
  }

  // Vertical pass, one output row at a time, then the SSIM map summed in double.
  std::vector<float> v(static_cast<size_t>(out_w) * kPlanes);
  const float c1 = static_cast<float>(kSsimC1), c2 = static_cast<float>(kSsimC2);
  double total = 0;
  for (int y = 0; y < out_h; ++y) {
    std::fill(v.begin(), v.end(), 0.0f);
    for (int q = 0; q < kPlanes; ++q) {
      float* out = v.data() + static_cast<size_t>(out_w) * q;
      for (int k = 0; k < ny; ++k) {
        axpy(out, h.data() + plane * q + static_cast<size_t>(y + k) * out_w, wy[k], out_w);
      }
    }
    const float* ma = v.data();
    const float* mb = ma + out_w;
    const float* maa = mb + out_w;
    const float* mbb = maa + out_w;
    const float* mab = mbb + out_w;
    double row_total = 0;
    for (int x = 0; x < out_w; ++x) {
      const float var_a = maa[x] - ma[x] * ma[x];  // variances and covariance: centring-free
      const float var_b = mbb[x] - mb[x] * mb[x];
      const float cov = mab[x] - ma[x] * mb[x];
      const float mu_a = ma[x] + ca, mu_b = mb[x] + cb;
      const float num = (2 * mu_a * mu_b + c1) * (2 * cov + c2);
      const float den = (mu_a * mu_a + mu_b * mu_b + c1) * (var_a + var_b + c2);
      row_total += num / den;
    }
    total += row_total;
  }
  return total / (static_cast<double>(out_w) * out_h);
}

// SSIM's luma of one pixel; a non-finite channel counts as 0 (where it matches the other
// image's, the two lumas stay equal; where it does not, SSIM is 0 anyway).
inline float luma(const double* rgb) {
  auto v = [rgb](int c) { return std::isfinite(rgb[c]) ? static_cast<float>(rgb[c]) : 0.0f; };
  return kLumaR * v(0) + kLumaG * v(1) + kLumaB * v(2);
}

}  // namespace

ImageStats compute_stats(const Image& image) {
  ImageStats stats;
  stats.width = image.width;
  stats.height = image.height;
  if (image.empty()) return stats;
  if (image.format == PixelFormat::kRGBA8) {
    stats_rgba8(image, stats);
  } else {
    stats_rgba32f(image, stats);
  }
  return stats;
}

Result<Comparison> compare_images(const Image& actual, const Image& golden,
                                  const CompareOptions& options) {
  if (actual.width != golden.width || actual.height != golden.height) {
    return make_error(ErrorKind::kInput,
                      "image sizes differ: actual " + std::to_string(actual.width) + "x" +
                          std::to_string(actual.height) + ", golden " +
                          std::to_string(golden.width) + "x" + std::to_string(golden.height));
  }
  Comparison result;
  result.psnr = kInf;
  if (options.flip) result.flip = 0.0;
  if (actual.empty()) return result;

  const int width = actual.width, height = actual.height;
  const int channels = options.include_alpha ? 4 : 3;
  const bool both_8bit =
      actual.format == PixelFormat::kRGBA8 && golden.format == PixelFormat::kRGBA8;
  std::vector<double> ra(static_cast<size_t>(width) * 4), rg(ra.size());
  std::vector<float> luma_a(static_cast<size_t>(width) * height), luma_g(luma_a.size());
  bool luma_finite = true;
  std::array<bool, 4> mismatch{};  // a channel with non-finite values of different classes
  double sum_sq = 0;
  uint64_t over = 0;
  for (int y = 0; y < height; ++y) {
    load_row(actual, y, ra.data());
    load_row(golden, y, rg.data());
    const uint8_t* ba = actual.row(y);
    const uint8_t* bg = golden.row(y);
    float* la = luma_a.data() + static_cast<size_t>(y) * width;
    float* lg = luma_g.data() + static_cast<size_t>(y) * width;
    for (int x = 0; x < width; ++x) {
      const double* a = ra.data() + x * 4;
      const double* g = rg.data() + x * 4;
      double pixel_max = 0;
      for (int c = 0; c < channels; ++c) {
        double d;
        if (both_8bit) {
          d = std::abs(ba[x * 4 + c] - bg[x * 4 + c]) / 255.0;  // exact: 1 level == 1/255
        } else {
          d = value_difference(a[c], g[c]);
          if (d == kInf) mismatch[c] = true;
        }
        sum_sq += d * d;
        pixel_max = std::max(pixel_max, d);
      }
      if (!both_8bit && channels == 3 && value_difference(a[3], g[3]) == kInf) mismatch[3] = true;
      if (pixel_max > result.max_abs) {
        result.max_abs = pixel_max;
        result.worst_x = x;
        result.worst_y = y;
      }
      if (pixel_max > options.threshold) ++over;
      la[x] = luma(a);
      lg[x] = luma(g);
      if (!both_8bit && !(std::isfinite(la[x]) && std::isfinite(lg[x]))) luma_finite = false;
    }
  }
  const double pixels = static_cast<double>(width) * height;
  result.rmse = std::sqrt(sum_sq / (pixels * channels));
  result.psnr = result.rmse == 0 ? kInf : -20.0 * std::log10(result.rmse);
  result.fraction_over = over / pixels;
  const bool rgb_match = !mismatch[0] && !mismatch[1] && !mismatch[2];
  result.ssim = luma_finite && rgb_match ? mean_ssim(luma_a, luma_g, width, height) : 0.0;

  const ImageStats sa = compute_stats(actual), sg = compute_stats(golden);
  for (int c = 0; c < 4; ++c) {
    result.mean_diff[c] = mismatch[c] ? kInf : sa.channels[c].mean - sg.channels[c].mean;
    result.stddev_diff[c] = mismatch[c] ? kInf : sa.channels[c].stddev - sg.channels[c].stddev;
  }
  if (options.flip) {
    FlipOptions fo;
    fo.pixels_per_degree = options.flip_pixels_per_degree;
    auto flip = compute_flip(actual, golden, fo);
    if (!flip) return std::move(flip).error();
    result.flip = flip->mean;
  }
  return result;
}

Image difference_heatmap(const Image& actual, const Image& golden, double scale) {
  // Over the common area; the difference is the max over R, G and B. Black -> red -> yellow ->
  // white as |diff| / scale goes 0 -> 1/3 -> 2/3 -> 1 (non-finite values: black where they
  // match, white where they do not).
  const int width = std::min(actual.width, golden.width);
  const int height = std::min(actual.height, golden.height);
  Image out = Image::make(width, height, PixelFormat::kRGBA8);
  if (out.empty()) return out;
  const double inv_scale = scale > 0 ? 1.0 / scale : kInf;
  // NOLINTNEXTLINE(bugprone-incorrect-roundings): the value is >= 0: + 0.5 and truncation rounds half up
  auto level = [](double t) { return static_cast<uint8_t>(std::clamp(t, 0.0, 1.0) * 255.0 + 0.5); };
  for (int y = 0; y < height; ++y) {
    uint8_t* o = out.row(y);
    for (int x = 0; x < width; ++x, o += 4) {
      double d = 0;
      for (int c = 0; c < 3; ++c) {
        d = std::max(d, value_difference(actual.at(x, y, c), golden.at(x, y, c)));
      }
      const double t = std::min(1.0, d * inv_scale) * 3.0;  // 0..3; 0 * inf stays 0 below
      const double tt = d == 0 ? 0.0 : t;
      o[0] = level(tt);
      o[1] = level(tt - 1.0);
      o[2] = level(tt - 2.0);
      o[3] = 255;
    }
  }
  return out;
}

}  // namespace toyrun
