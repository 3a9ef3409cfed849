// LDR-FLIP, implemented from the paper (Andersson et al. 2020, sections 3-4).
//
// Per image (test and reference alike):
//  1. sRGB -> linear RGB (the sRGB transfer function), -> XYZ (sRGB primaries, D65) -> YCxCz:
//     Y' = 116 Y/Yn - 16, Cx = 500 (X/Xn - Y/Yn), Cz = 200 (Y/Yn - Z/Zn), white = M (1, 1, 1).
//  2. Each of Y', Cx, Cz is filtered with its contrast sensitivity function, a sum of Gaussians
//     S(x) = sum_i a_i sqrt(pi / b_i) exp(-pi^2 x^2 / b_i), x in degrees (1 px = 1 / ppd):
//     achromatic a = (1, 0), b = (0.0047, 1e-5); red-green a = (1, 0), b = (0.0053, 1e-5);
//     blue-yellow a = (34.1, 13.5), b = (0.04, 0.025). The 2D kernel is S(x) S(y)-like per term
//     (each term a_i sqrt(pi / b_i) g_i(x) g_i(y), so it is filtered separably term by term),
//     normalized to sum 1, of radius ceil(3 sqrt(b_max / (2 pi^2)) ppd) px with b_max = 0.04
//     for all three channels. Borders clamp to the edge pixel.
//  3. Filtered YCxCz -> XYZ -> linear RGB, clamped to [0, 1], -> CIELAB (D65 white) with the
//     Hunt adjustment a* <- 0.01 L* a*, b* <- 0.01 L* b*.
//  4. Features on the achromatic channel Y/Yn = (Y' + 16) / 116 of the unfiltered image:
//     sigma = 0.5 * 0.082 * ppd px, radius ceil(3 sigma); edges: the first derivative of the
//     Gaussian, -x g(x, y) (and its transpose); points: the second, (x^2 / sigma^2 - 1) g(x, y)
//     (and its transpose); each kernel scaled so that its positive weights sum to 1 and its
//     negative ones to -1. A feature's strength is the length of its (x, y) response pair.
// Per pixel:
//  5. Colour: dE = HyAB(test, reference)^0.7 (HyAB = |dL| + sqrt(da^2 + db^2)); with
//     cmax = HyAB(green, blue)^0.7 (Hunt-adjusted), pc = 0.4, pt = 0.95 the remap is
//     dE < pc cmax: dE pt / (pc cmax); else pt + (dE - pc cmax) / (cmax - pc cmax) (1 - pt).
//  6. Features: dF = (max(|edge_t - edge_r|, |point_t - point_r|) / sqrt(2))^0.5.
//  7. error = colour^(1 - dF), clamped to [0, 1].
// Filtering runs in float; the per-pixel colour pipeline in double.
#include "toyrun/flip.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <thread>

namespace toyrun {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Linear sRGB (D65) -> XYZ and back.
constexpr double kRgbToXyz[3][3] = {{0.4124564, 0.3575761, 0.1804375},
                                    {0.2126729, 0.7151522, 0.0721750},
                                    {0.0193339, 0.1191920, 0.9503041}};
constexpr double kXyzToRgb[3][3] = {{3.2404542, -1.5371385, -0.4985314},
                                    {-0.9692660, 1.8760108, 0.0415560},
                                    {0.0556434, -0.2040259, 1.0572252}};
// The white point: XYZ of linear RGB (1, 1, 1), so that white is exactly (100, 0, 0) in L*a*b*.
constexpr double kWhite[3] = {kRgbToXyz[0][0] + kRgbToXyz[0][1] + kRgbToXyz[0][2],
                              kRgbToXyz[1][0] + kRgbToXyz[1][1] + kRgbToXyz[1][2],
                              kRgbToXyz[2][0] + kRgbToXyz[2][1] + kRgbToXyz[2][2]};

struct CsfTerm {
  double a, b;
};
// Achromatic, red-green, blue-yellow (terms with a = 0 are left out).
const std::array<std::vector<CsfTerm>, 3> kCsf = {
    {{{1.0, 0.0047}}, {{1.0, 0.0053}}, {{34.1, 0.04}, {13.5, 0.025}}}};
constexpr double kCsfMaxB = 0.04;
constexpr double kFeatureWidth = 0.082;  // degrees
constexpr double kQc = 0.7, kQf = 0.5, kPc = 0.4, kPt = 0.95;

double srgb_to_linear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// A width x height float plane, row major. Planes are few and reused: a fresh large buffer
// costs a page fault per 4 KiB, which dominated the run time before.
struct Plane {
  int width = 0, height = 0;
  std::vector<float> v;
  Plane() = default;
  Plane(int w, int h) : width(w), height(h), v(static_cast<size_t>(w) * h) {}
  float* row(int y) { return v.data() + static_cast<size_t>(y) * width; }
  const float* row(int y) const { return v.data() + static_cast<size_t>(y) * width; }
};

// out[x] += w * in[x] for x < n, in blocks of 8 for the vectorizer.
inline void axpy(float* __restrict out, const float* __restrict in, float w, int n) {
  int x = 0;
  for (; x + 8 <= n; x += 8) {
    for (int j = 0; j < 8; ++j) out[x + j] += w * in[x + j];
  }
  for (; x < n; ++x) out[x] += w * in[x];
}

// A centred kernel of 2r + 1 taps.
using Kernel = std::vector<float>;

// One row of a horizontal convolution with clamp-to-edge borders; `padded` is scratch.
void convolve_row(const float* src, int w, const Kernel& k, std::vector<float>& padded,
                  float* dst) {
  const int r = static_cast<int>(k.size() / 2);
  padded.resize(static_cast<size_t>(w) + 2 * r);
  for (int i = 0; i < w + 2 * r; ++i) padded[i] = src[std::clamp(i - r, 0, w - 1)];
  std::fill(dst, dst + w, 0.0f);
  for (size_t t = 0; t < k.size(); ++t) axpy(dst, padded.data() + t, k[t], w);
}

// Horizontal convolution of a whole plane into `out` (same size).
void convolve_rows(const Plane& in, const Kernel& k, Plane& out) {
  std::vector<float> padded;
  for (int y = 0; y < in.height; ++y) convolve_row(in.row(y), in.width, k, padded, out.row(y));
}

// Row y of a vertical convolution with clamp-to-edge borders, added into `dst` times `scale`.
void convolve_col_row_add(const Plane& in, const Kernel& k, int y, float scale, float* dst) {
  const int r = static_cast<int>(k.size() / 2), h = in.height;
  for (size_t t = 0; t < k.size(); ++t) {
    const int sy = std::clamp(y + static_cast<int>(t) - r, 0, h - 1);
    axpy(dst, in.row(sy), k[t] * scale, in.width);
  }
}

// The separable factors of a CSF channel: per term, its 1D Gaussian and its 2D weight.
struct CsfFilter {
  std::vector<Kernel> g;
  std::vector<float> weight;  // c_i / total, total = sum_i c_i (sum g_i)^2
};

CsfFilter make_csf(const std::vector<CsfTerm>& terms, double ppd) {
  const int r = static_cast<int>(std::ceil(3.0 * std::sqrt(kCsfMaxB / (2 * kPi * kPi)) * ppd));
  CsfFilter f;
  std::vector<double> c;
  double total = 0;
  for (const CsfTerm& t : terms) {
    Kernel g(2 * r + 1);
    double sum = 0;
    for (int i = -r; i <= r; ++i) {
      const double x = i / ppd;
      sum += g[i + r] = static_cast<float>(std::exp(-kPi * kPi * x * x / t.b));
    }
    const double ci = t.a * std::sqrt(kPi / t.b);
    c.push_back(ci);
    total += ci * sum * sum;
    f.g.push_back(std::move(g));
  }
  for (double ci : c) f.weight.push_back(static_cast<float>(ci / total));
  return f;
}

// The CSF-filtered `plane`, in place: `scratch` (and, for blue-yellow's second term, `scratch2`)
// holds the horizontal pass, which is all the vertical pass reads.
void apply_csf(Plane& plane, const CsfFilter& f, Plane& scratch, Plane& scratch2) {
  convolve_rows(plane, f.g[0], scratch);
  if (f.g.size() > 1) convolve_rows(plane, f.g[1], scratch2);
  for (int y = 0; y < plane.height; ++y) {  // the input is no longer read: write in place
    float* dst = plane.row(y);
    std::fill(dst, dst + plane.width, 0.0f);
    convolve_col_row_add(scratch, f.g[0], y, f.weight[0], dst);
    if (f.g.size() > 1) convolve_col_row_add(scratch2, f.g[1], y, f.weight[1], dst);
  }
}

// Edge and point detectors, separable: edge_x = d(x) g(y), point_x = p(x) g(y), transposes
// for y; d, p and g are scaled so that each 2D kernel's positive weights sum to 1 and its
// negative weights to -1.
struct FeatureFilters {
  Kernel g, d, p;
};

FeatureFilters make_feature_filters(double ppd) {
  const double sd = 0.5 * kFeatureWidth * ppd;
  const int r = static_cast<int>(std::ceil(3.0 * sd));
  std::vector<double> g(2 * r + 1), d(g.size()), p(g.size());
  double g_sum = 0, d_pos = 0, p_pos = 0, p_neg = 0;
  for (int i = -r; i <= r; ++i) {
    const double gi = std::exp(-(i * i) / (2 * sd * sd));
    g[i + r] = gi;
    d[i + r] = -i * gi;
    p[i + r] = (i * i / (sd * sd) - 1.0) * gi;
    g_sum += gi;
    if (d[i + r] > 0) d_pos += d[i + r];  // the negative half has the same sum
    (p[i + r] > 0 ? p_pos : p_neg) += std::abs(p[i + r]);
  }
  FeatureFilters f;
  f.g.resize(g.size());
  f.d.resize(g.size());
  f.p.resize(g.size());
  for (size_t i = 0; i < g.size(); ++i) {
    f.g[i] = static_cast<float>(g[i] / g_sum);
    f.d[i] = static_cast<float>(d[i] / d_pos);
    f.p[i] = static_cast<float>(p[i] / (p[i] > 0 ? p_pos : p_neg));
  }
  return f;
}

double lab_f(double t) {
  constexpr double kDelta = 6.0 / 29.0;
  return t > kDelta * kDelta * kDelta ? std::cbrt(t) : t / (3 * kDelta * kDelta) + 4.0 / 29.0;
}

// Linear RGB in [0, 1] -> Hunt-adjusted L*a*b*.
std::array<double, 3> hunt_lab(double r, double g, double b) {
  double f[3];
  for (int i = 0; i < 3; ++i) {
    f[i] = lab_f((kRgbToXyz[i][0] * r + kRgbToXyz[i][1] * g + kRgbToXyz[i][2] * b) / kWhite[i]);
  }
  const double l = 116 * f[1] - 16;
  return {l, 0.01 * l * 500 * (f[0] - f[1]), 0.01 * l * 200 * (f[1] - f[2])};
}

double hyab(const std::array<double, 3>& p, const std::array<double, 3>& q) {
  const double da = p[1] - q[1], db = p[2] - q[2];
  return std::abs(p[0] - q[0]) + std::sqrt(da * da + db * db);
}

// What one image contributes: its filtered colours (Hunt L*a*b*) and feature strengths.
struct Prepared {
  Plane l, a, b;      // Hunt-adjusted L*a*b* of the CSF-filtered image
  Plane edge, point;  // feature strengths of Y / Yn
  // Per pixel, the classes of R, G and B, two bits each: 0 a number, 1 NaN, 2 +Inf, 3 -Inf.
  std::vector<uint8_t> classes;
};

uint8_t value_class(double v) {
  if (std::isfinite(v)) return 0;
  return std::isnan(v) ? 1 : v > 0 ? 2 : 3;
}

Prepared prepare(const Image& image, double ppd) {
  const int w = image.width, h = image.height;
  Prepared out;
  out.classes.assign(static_cast<size_t>(w) * h, 0);
  // Y', Cx, Cz become the Hunt L*a*b* planes in place; `achromatic` is Y / Yn.
  out.l = Plane(w, h), out.a = Plane(w, h), out.b = Plane(w, h);
  Plane achromatic(w, h);
  std::array<double, 256> lut{};  // sRGB level -> linear, for RGBA8
  for (int i = 0; i < 256; ++i) lut[i] = srgb_to_linear(i / 255.0);
  const bool bytes = image.format == PixelFormat::kRGBA8;
  for (int y = 0; y < h; ++y) {
    const uint8_t* row8 = image.row(y);
    const float* rowf = reinterpret_cast<const float*>(image.row(y));
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      double lin[3];
      for (int c = 0; c < 3; ++c) {
        if (bytes) {
          lin[c] = lut[row8[x * 4 + c]];
          continue;
        }
        const double v = rowf[x * 4 + c];
        out.classes[i] |= static_cast<uint8_t>(value_class(v) << (2 * c));
        lin[c] = std::isfinite(v) ? srgb_to_linear(std::clamp(v, 0.0, 1.0)) : 0.0;
      }
      double n[3];  // X/Xn, Y/Yn, Z/Zn
      for (int k = 0; k < 3; ++k) {
        n[k] = (kRgbToXyz[k][0] * lin[0] + kRgbToXyz[k][1] * lin[1] + kRgbToXyz[k][2] * lin[2]) /
               kWhite[k];
      }
      out.l.v[i] = static_cast<float>(116 * n[1] - 16);
      out.a.v[i] = static_cast<float>(500 * (n[0] - n[1]));
      out.b.v[i] = static_cast<float>(200 * (n[1] - n[2]));
      achromatic.v[i] = static_cast<float>(n[1]);
    }
  }
  Plane s1(w, h), s2(w, h);
  apply_csf(out.l, make_csf(kCsf[0], ppd), s1, s2);
  apply_csf(out.a, make_csf(kCsf[1], ppd), s1, s2);
  apply_csf(out.b, make_csf(kCsf[2], ppd), s1, s2);
  for (size_t i = 0; i < out.l.v.size(); ++i) {
    const double yn = (out.l.v[i] + 16.0) / 116.0;
    const double n[3] = {out.a.v[i] / 500.0 + yn, yn, yn - out.b.v[i] / 200.0};
    double xyz[3], lin[3];
    for (int k = 0; k < 3; ++k) xyz[k] = n[k] * kWhite[k];
    for (int k = 0; k < 3; ++k) {
      lin[k] = std::clamp(
          kXyzToRgb[k][0] * xyz[0] + kXyzToRgb[k][1] * xyz[1] + kXyzToRgb[k][2] * xyz[2], 0.0, 1.0);
    }
    const auto lab = hunt_lab(lin[0], lin[1], lin[2]);
    out.l.v[i] = static_cast<float>(lab[0]);
    out.a.v[i] = static_cast<float>(lab[1]);
    out.b.v[i] = static_cast<float>(lab[2]);
  }

  // Features: three horizontal passes (d, p, g), then per output row the four vertical ones.
  const FeatureFilters f = make_feature_filters(ppd);
  Plane hg(w, h);
  convolve_rows(achromatic, f.d, s1);
  convolve_rows(achromatic, f.p, s2);
  convolve_rows(achromatic, f.g, hg);
  out.edge = std::move(achromatic);  // no longer read
  out.point = Plane(w, h);
  std::vector<float> ex(w), ey(w), px(w), py(w);
  for (int y = 0; y < h; ++y) {
    for (auto* v : {&ex, &ey, &px, &py}) std::fill(v->begin(), v->end(), 0.0f);
    convolve_col_row_add(s1, f.g, y, 1.0f, ex.data());
    convolve_col_row_add(hg, f.d, y, 1.0f, ey.data());
    convolve_col_row_add(s2, f.g, y, 1.0f, px.data());
    convolve_col_row_add(hg, f.p, y, 1.0f, py.data());
    float* edge = out.edge.row(y);
    float* point = out.point.row(y);
    for (int x = 0; x < w; ++x) {
      edge[x] = std::sqrt(ex[x] * ex[x] + ey[x] * ey[x]);
      point[x] = std::sqrt(px[x] * px[x] + py[x] * py[x]);
    }
  }
  return out;
}

}  // namespace

Result<FlipResult> compute_flip(const Image& test, const Image& reference,
                                const FlipOptions& options) {
  if (test.width != reference.width || test.height != reference.height) {
    return make_error(ErrorKind::kInput, "image sizes differ: test " + std::to_string(test.width) +
                                             "x" + std::to_string(test.height) + ", reference " +
                                             std::to_string(reference.width) + "x" +
                                             std::to_string(reference.height));
  }
  const double ppd = options.pixels_per_degree;
  if (!std::isfinite(ppd) || ppd <= 0 || ppd > 1e4) {
    return make_error(ErrorKind::kUsage, "pixels_per_degree " + std::to_string(ppd) +
                                             ": expected a finite number > 0 and <= 10000");
  }
  FlipResult result;
  result.width = test.width;
  result.height = test.height;
  if (test.empty()) return result;

  // The two images are independent until the per-pixel step: the test on a second thread.
  Prepared t;
  std::thread worker([&] { t = prepare(test, ppd); });
  Prepared r = prepare(reference, ppd);
  worker.join();

  const double cmax = std::pow(hyab(hunt_lab(0, 1, 0), hunt_lab(0, 0, 1)), kQc);
  const double knee = kPc * cmax;
  const size_t n = static_cast<size_t>(test.width) * test.height;
  result.error.resize(n);
  if (options.keep_terms) result.colour.assign(n, 1.0f), result.feature.assign(n, 1.0f);
  double total = 0;
  for (size_t i = 0; i < n; ++i) {
    double e = 1.0;
    if (t.classes[i] == r.classes[i]) {  // non-finite values that match count as equal (0)
      const double de =
          std::pow(hyab({t.l.v[i], t.a.v[i], t.b.v[i]}, {r.l.v[i], r.a.v[i], r.b.v[i]}), kQc);
      const double colour =
          de < knee ? de * kPt / knee : kPt + (de - knee) / (cmax - knee) * (1.0 - kPt);
      const double feature =
          std::max(std::abs(t.edge.v[i] - r.edge.v[i]), std::abs(t.point.v[i] - r.point.v[i]));
      const double df = std::pow(std::min(1.0, feature / std::sqrt(2.0)), kQf);
      e = std::clamp(std::pow(std::min(colour, 1.0), 1.0 - df), 0.0, 1.0);
      if (options.keep_terms) {
        result.colour[i] = static_cast<float>(std::min(colour, 1.0));
        result.feature[i] = static_cast<float>(df);
      }
    }
    result.error[i] = static_cast<float>(e);
    total += e;
  }
  result.mean = total / static_cast<double>(n);
  return result;
}

double flip_percentile(const FlipResult& flip, double p) {
  if (flip.error.empty()) return 0;
  p = std::isnan(p) ? 0.0 : std::clamp(p, 0.0, 100.0);
  std::vector<float> v = flip.error;
  const double pos = p / 100.0 * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(lo), v.end());
  const double a = v[lo];
  if (lo + 1 >= v.size()) return a;
  const double b = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(lo) + 1, v.end());
  return a + (pos - static_cast<double>(lo)) * (b - a);
}

Image flip_heatmap(const FlipResult& flip) {
  // Nine samples of matplotlib's magma (at 0, 1/8, ..., 1), linearly interpolated.
  static constexpr uint8_t kMagma[9][3] = {{0, 0, 4},      {28, 16, 68},    {79, 18, 123},
                                           {129, 37, 129}, {181, 54, 122},  {229, 80, 100},
                                           {251, 135, 97}, {254, 194, 135}, {252, 253, 191}};
  Image out = Image::make(flip.width, flip.height, PixelFormat::kRGBA8);
  for (size_t i = 0; i < flip.error.size(); ++i) {
    const double t = std::clamp(static_cast<double>(flip.error[i]), 0.0, 1.0) * 8.0;
    const int k = std::min(7, static_cast<int>(t));
    const double f = t - k;
    uint8_t* o = out.bytes.data() + i * 4;
    for (int c = 0; c < 3; ++c) {
      // NOLINTNEXTLINE(bugprone-incorrect-roundings): the value is >= 0: + 0.5 and truncation rounds half up
      o[c] = static_cast<uint8_t>(kMagma[k][c] + f * (kMagma[k + 1][c] - kMagma[k][c]) + 0.5);
    }
    o[3] = 255;
  }
  return out;
}

}  // namespace toyrun
