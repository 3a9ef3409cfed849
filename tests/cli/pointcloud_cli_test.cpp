// `toyrun render --pointcloud FILE.ply`: shadow_map.glsl's Buffer A (the light's view: hit xyz,
// w = 1) as a point cloud. Every point must lie on the course's scene, |sdScene(p)| within the
// march's bound, computed here from the lecture's formulas (lib/course_scene.glsl ported to
// C++), and the number of points must be the number of map texels whose light ray hits the
// scene within MAX_DIST (misses excluded). Mutated copies of the buffer (misses written as
// hits, a march past MAX_DIST kept, one point moved 0.01 off the surface) must fail the check.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::testing {
namespace {

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 normalize(V3 a) { return a * (1.0 / std::sqrt(dot(a, a))); }

// lib/course_scene.glsl: sdPlane(p, (0, 1, 0), 0), sdPyramid(p, 1) [iq], their union.
double sd_plane(V3 p) { return p.y; }

double sd_pyramid(V3 p, double h) {
  const double m2 = h * h + 0.25;
  double px = std::abs(p.x), pz = std::abs(p.z);
  if (pz > px) std::swap(px, pz);
  px -= 0.5;
  pz -= 0.5;
  const V3 q{pz, h * p.y - 0.5 * px, h * px + 0.5 * p.y};
  const double s = std::max(-q.x, 0.0);
  const double t = std::clamp((q.y - 0.5 * pz) / (m2 + 0.25), 0.0, 1.0);
  const double a = m2 * (q.x + s) * (q.x + s) + q.y * q.y;
  const double b = m2 * (q.x + 0.5 * t) * (q.x + 0.5 * t) + (q.y - m2 * t) * (q.y - m2 * t);
  const double d2 = std::min(q.y, -q.x * m2 - q.y * 0.5) > 0.0 ? 0.0 : std::min(a, b);
  const double m = std::max(q.z, -p.y);
  return std::sqrt((d2 + q.z * q.z) / m2) * (m > 0 ? 1.0 : m < 0 ? -1.0 : 0.0);
}

double sd_scene(V3 p) { return std::min(sd_plane(p), sd_pyramid(p, 1.0)); }

// lib/shadow_map_light.glsl's defaults: the light's camera.
const V3 kLightPos{-2, 2, 1}, kLightTarget{0.3, 0, -0.1};
constexpr double kLightFovDeg = 34.0;

V3 light_ray(double u, double v) {
  const V3 f = normalize(kLightTarget - kLightPos);
  const V3 r = normalize(cross(f, {0, 1, 0}));
  const V3 up = cross(r, f);
  const double k = std::tan(kLightFovDeg * M_PI / 180.0 * 0.5);
  return normalize(r * ((u * 2 - 1) * k) + up * ((v * 2 - 1) * k) + f);
}

// The first hit along the ray in doubles (sphere tracing to 1e-9), or infinity.
double first_hit(V3 ro, V3 rd) {
  double t = 0;
  for (int i = 0; i < 100000 && t < 1000; ++i) {
    const double d = sd_scene(ro + rd * t);
    if (d < 1e-9) return t;
    t += d;
  }
  return std::numeric_limits<double>::infinity();
}

// The bound on |sdScene| at a hit. The march stops at the first point p_k with
// sdScene(p_k) < HIT_EPS and returns one step further, p_k + d rd: sdScene is 1-Lipschitz, so
// there |sdScene| < 2 HIT_EPS, and it does not cross the surface (the steps are the exact
// distance of iq's pyramid and the plane). 1e-4 more covers float32 (positions below 10 units:
// ulps near 1e-6, the GPU's sqrt and dot products a few of them).
constexpr double kHitEps = 0.001;  // course_scene.glsl's HIT_EPS
constexpr double kSurfaceBound = 2 * kHitEps + 1e-4;

struct Ply {
  size_t count = 0;
  std::vector<std::array<float, 3>> xyz;
  std::vector<std::array<uint8_t, 3>> rgb;
  std::string error;
};

// Parses the binary little-endian PLY toyrun writes (the header must be the expected one).
Ply parse_ply(const std::string& bytes) {
  Ply ply;
  const size_t end = bytes.find("end_header\n");
  if (end == std::string::npos) return {0, {}, {}, "no end_header"};
  std::istringstream header(bytes.substr(0, end));
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(header, line)) lines.push_back(line);
  const std::vector<std::string> props = {"property float x",     "property float y",
                                          "property float z",     "property uchar red",
                                          "property uchar green", "property uchar blue"};
  if (lines.size() != 10 || lines[0] != "ply" || lines[1] != "format binary_little_endian 1.0" ||
      lines[3].rfind("element vertex ", 0) != 0 ||
      !std::equal(props.begin(), props.end(), lines.begin() + 4)) {
    return {0, {}, {}, "unexpected header:\n" + bytes.substr(0, end)};
  }
  ply.count = std::stoul(lines[3].substr(15));
  const std::string body = bytes.substr(end + 11);
  if (body.size() != ply.count * 15) return {0, {}, {}, "body size " + std::to_string(body.size())};
  for (size_t i = 0; i < ply.count; ++i) {
    const auto* p = reinterpret_cast<const unsigned char*>(body.data() + i * 15);
    std::array<float, 3> v{};
    for (int c = 0; c < 3; ++c) {  // little-endian whatever the host
      const uint32_t bits = uint32_t{p[4 * c]} | uint32_t{p[4 * c + 1]} << 8 |
                            uint32_t{p[4 * c + 2]} << 16 | uint32_t{p[4 * c + 3]} << 24;
      std::memcpy(&v[static_cast<size_t>(c)], &bits, 4);
    }
    ply.xyz.push_back(v);
    ply.rgb.push_back({p[12], p[13], p[14]});
  }
  return ply;
}

struct CloudCheck {
  size_t points = 0;
  size_t min_count = 0, max_count = 0;  // texels whose ray surely / possibly hits
  double worst = 0;                     // the largest |sdScene| of a point
  size_t off_surface = 0;               // points beyond kSurfaceBound
  bool count_ok() const { return points >= min_count && points <= max_count; }
  bool ok() const { return off_surface == 0 && count_ok(); }
};

std::ostream& operator<<(std::ostream& o, const CloudCheck& c) {
  return o << c.points << " points (expected " << c.min_count << ".." << c.max_count << "), "
           << c.off_surface << " beyond |sdScene| " << kSurfaceBound << ", worst " << c.worst;
}

// The cloud against the scene: a map of `size` texels a side, rays ending at `max_dist`.
CloudCheck check_cloud(const Ply& ply, int size, double max_dist) {
  CloudCheck c;
  c.points = ply.count;
  for (const auto& v : ply.xyz) {
    const double d = std::abs(sd_scene({v[0], v[1], v[2]}));
    c.worst = std::max(c.worst, d);
    c.off_surface += d > kSurfaceBound;
  }
  // A surface at t <= max_dist is always found (the march ends at or before it). One a little
  // past max_dist is found when the march's last point, up to 2 HIT_EPS / sin(angle) before the
  // surface, is still within max_dist: the rays ending near 4 units meet the plane (the light is
  // 2 units up) at 30 degrees, 0.004; 0.005 covers that, 1e-4 below float32's depth error.
  constexpr double kBelow = 1e-4, kPast = 0.005;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double t = first_hit(kLightPos, light_ray((x + 0.5) / size, (y + 0.5) / size));
      c.min_count += t <= max_dist - kBelow;
      c.max_count += t <= max_dist + kPast;
    }
  }
  return c;
}

constexpr int kMapSize = 120;  // the map at 160x120: min(MAP_SIZE 256, the buffer's sides)
const char* kSize = "160x120";

// Renders `shader` (in `dir`) with --pointcloud and checks the cloud.
CloudCheck render_and_check(const std::string& dir, const std::string& shader,
                            const std::string& extra, double max_dist) {
  CommandResult r = run_toyrun(
      "render '" + shader + "' -o img.png --pointcloud cloud.ply --size " + kSize + " " + extra,
      dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  Ply ply = parse_ply(read_file(dir + "/cloud.ply"));
  EXPECT_EQ(ply.error, "");
  return check_cloud(ply, kMapSize, max_dist);
}

TEST(PointCloudCli, ShadowMapPointsLieOnTheSceneAndMissesAreLeftOut) {
  TempDir tmp;
  const std::string shader = source_path("shaders/shadow_map.glsl");
  CloudCheck all = render_and_check(tmp.path(), shader, "", 100.0);
  EXPECT_TRUE(all.ok()) << all;
  EXPECT_EQ(all.min_count, static_cast<size_t>(kMapSize * kMapSize)) << all;  // every ray hits
  std::printf("MAX_DIST 100: %s\n", (std::ostringstream() << all).str().c_str());
  // With the march ending at 4, the far part of the frustum misses: those texels are no points.
  CloudCheck near = render_and_check(tmp.path(), shader, "-D MAX_DIST=4.0", 4.0);
  EXPECT_TRUE(near.ok()) << near;
  EXPECT_LT(near.max_count, all.min_count - 1000) << near;  // the misses are many
  std::printf("MAX_DIST 4: %s\n", (std::ostringstream() << near).str().c_str());
}

// ssao.glsl's Buffer A is the camera's depth map: every point on the scene, and every pixel whose
// camera ray meets the scene within 20 units a point (those marches converge well inside 255
// steps); no pixel whose ray misses within MAX_DIST is one. A march that runs out of steps near
// the horizon is no hit (before ssao_depth.glsl tested that, 1058 points floated above the
// plane at 320x180, up to 0.14 off).
TEST(PointCloudCli, SsaoDepthMapPointsLieOnTheScene) {
  TempDir tmp;
  const int w = 320, h = 180;
  CommandResult r = run_toyrun("render '" + source_path("shaders/ssao.glsl") +
                                   "' -o img.png --pointcloud cloud.ply --pointcloud-pass A "
                                   "--size 320x180",
                               tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Ply ply = parse_ply(read_file(tmp.file("cloud.ply")));
  ASSERT_EQ(ply.error, "");
  size_t off = 0;
  double worst = 0;
  for (const auto& v : ply.xyz) {
    const double d = std::abs(sd_scene({v[0], v[1], v[2]}));
    worst = std::max(worst, d);
    off += d > kSurfaceBound;
  }
  EXPECT_EQ(off, 0u) << "worst " << worst;
  size_t near = 0, within = 0;  // rays meeting the scene within 20 units, within MAX_DIST 100
  const V3 ro{0, 0.7, 4};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const V3 rd = normalize({(x + 0.5 - 0.5 * w) / h, (y + 0.5 - 0.5 * h) / h, -1});
      const double t = first_hit(ro, rd);
      near += t <= 20;
      within += t <= 100;
    }
  }
  EXPECT_GE(ply.count, near);
  EXPECT_LE(ply.count, within);
  EXPECT_LT(within, static_cast<size_t>(w * h));  // the sky is no point
  std::printf("ssao depth map: %zu points (%zu..%zu), worst |sdScene| %g\n", ply.count, near,
              within, worst);
}

// The points are the pass's hits in fragCoord order, coloured from the Image pass's pixels.
TEST(PointCloudCli, PointsAreThePassHitsWithTheImageColours) {
  TempDir tmp;
  const std::string shader = source_path("shaders/shadow_map.glsl");
  CommandResult cloud =
      run_toyrun("render '" + shader + "' -o img.png --pointcloud cloud.ply --size 160x120 --json",
                 tmp.path());
  ASSERT_EQ(cloud.exit_code, 0) << cloud.err;
  CommandResult pass = run_toyrun(
      "render '" + shader + "' --pass 'Buffer A' --float -o a.exr --size 160x120", tmp.path());
  ASSERT_EQ(pass.exit_code, 0) << pass.err;
  auto a = read_image(tmp.file("a.exr"));
  auto img = read_image(tmp.file("img.png"));
  ASSERT_TRUE(a.ok() && img.ok());
  Ply ply = parse_ply(read_file(tmp.file("cloud.ply")));
  ASSERT_EQ(ply.error, "");
  EXPECT_EQ(nlohmann::json::parse(cloud.out)["stats"]["points"], ply.count);
  size_t i = 0;
  for (int y = 0; y < 120; ++y) {
    const int row = 119 - y;
    for (int x = 0; x < 160; ++x) {
      if (a->at(x, row, 3) != 1.0f) continue;
      ASSERT_LT(i, ply.count);
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(ply.xyz[i][static_cast<size_t>(c)], a->at(x, row, c)) << x << "," << y;
        ASSERT_EQ(ply.rgb[i][static_cast<size_t>(c)], img->row(row)[4 * x + c]) << x << "," << y;
      }
      ++i;
    }
  }
  EXPECT_EQ(i, ply.count);
  // The colours are not all one value (the lit pyramid, the shadow, the sky at the top).
  EXPECT_NE(ply.rgb.front(), ply.rgb[ply.count / 2]);
}

// A copy of shadow_map.glsl whose Buffer A has `from` replaced by `to`.
std::string mutated_scene(const TempDir& tmp, const std::string& from, const std::string& to) {
  std::filesystem::copy(
      source_path("shaders/lib"), tmp.file("lib"),
      std::filesystem::copy_options::recursive | std::filesystem::copy_options::skip_existing);
  tmp.write("shadow_map.glsl", read_file(source_path("shaders/shadow_map.glsl")));
  std::string buffer = read_file(source_path("shaders/shadow_map_buffer.glsl"));
  const size_t at = buffer.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) buffer.replace(at, from.size(), to);
  tmp.write("shadow_map_buffer.glsl", buffer);
  return tmp.file("shadow_map.glsl");
}

TEST(PointCloudCli, MutatedBuffersFailTheCheck) {
  TempDir tmp;
  // Misses (and the texels outside the map) written as hits at the origin: too many points.
  const std::string misses =
      mutated_scene(tmp, "fragColor = vec4(0);", "fragColor = vec4(0.0, 0.0, 0.0, 1.0);");
  CloudCheck m = render_and_check(tmp.path(), misses, "", 100.0);
  std::printf("mutation: %s\n", (std::ostringstream() << m).str().c_str());
  EXPECT_FALSE(m.count_ok()) << m;
  // A march past MAX_DIST kept as a hit: off the surface, and too many.
  const std::string past = mutated_scene(tmp, "if (d <= MAX_DIST) fragColor", "fragColor");
  CloudCheck p = render_and_check(tmp.path(), past, "-D MAX_DIST=4.0", 4.0);
  std::printf("mutation: %s\n", (std::ostringstream() << p).str().c_str());
  EXPECT_FALSE(p.count_ok()) << p;
  EXPECT_GT(p.off_surface, 0u) << p;
  // One point of 14400 moved 0.01 up: only the surface check sees it.
  const std::string moved = mutated_scene(
      tmp, "vec4(LIGHT_POS + rd * d, 1.0)",
      "vec4(LIGHT_POS + rd * d + (ivec2(fragCoord) == ivec2(60, 60) ? vec3(0.0, 0.01, 0.0) : "
      "vec3(0.0)), 1.0)");
  CloudCheck o = render_and_check(tmp.path(), moved, "", 100.0);
  std::printf("mutation: %s\n", (std::ostringstream() << o).str().c_str());
  EXPECT_TRUE(o.count_ok()) << o;
  EXPECT_EQ(o.off_surface, 1u) << o;
}

}  // namespace
}  // namespace toyrun::testing
