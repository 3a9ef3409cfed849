// `toyrun test --chaos-check`: a case whose shader fails its own checks when sin, pow... change
// by a few ulps is warned about (text, JSON and JUnit), without failing; a smooth case is not.
// And `toyrun stress`'s chaos check through the binary: its class, rows, heatmap and flags.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

using nlohmann::json;

const char* kHash =
    "float hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }\n"
    "void mainImage(out vec4 c, in vec2 f) { c = vec4(vec3(hash(floor(f))), 1.0); }\n";
const char* kSmooth =
    "void mainImage(out vec4 c, in vec2 f) {\n"
    "  vec2 uv = f / iResolution.xy;\n"
    "  c = vec4(0.5 + 0.4 * sin(6.2831 * uv.x), pow(uv.y, 2.0), 0.5, 1.0);\n"
    "}\n";

json entry(const std::string& name, const std::string& shader, const json& checks) {
  return {{"name", name},
          {"shader", shader},
          {"size", "32x16"},
          {"backend", "egl"},
          {"checks", checks}};
}

TEST(GoldenChaos, ChaoticCaseWarnsAndSuggestsACoarserMetric) {
  TempDir tmp;
  tmp.write("hash.glsl", kHash);
  tmp.write("smooth.glsl", kSmooth);
  const json strict = {{{"metric", "max_abs"}, {"max", 0.02}}};
  // The hash's mean hardly moves when its values do: a statistic holds where pixels do not.
  const json coarse = {{{"metric", "mean_diff"}, {"max", 0.05}}};
  const json manifest = {{"golden_dir", "golden"},
                         {"cases", json::array({entry("hash", "hash.glsl", strict),
                                                entry("hash_mean", "hash.glsl", coarse),
                                                entry("smooth", "smooth.glsl", strict)})}};
  tmp.write("c.golden.json", manifest.dump(2));
  CommandResult update = run_toyrun("test c.golden.json --update", tmp.path());
  ASSERT_EQ(update.exit_code, 0) << update.err;

  // Without the flag: no probe, no warning.
  CommandResult plain = run_toyrun("test c.golden.json --json plain.json", tmp.path());
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.err.find("chaotic"), std::string::npos) << plain.err;

  CommandResult r = run_toyrun(
      "test c.golden.json --chaos-check --json report.json --junit junit.xml", tmp.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;  // a warning, not a failure
  EXPECT_NE(r.err.find("warning: chaotic at its tolerance"), std::string::npos) << r.err;
  const json report = json::parse(read_file(tmp.file("report.json")));
  std::map<std::string, json> cases;
  for (const json& c : report["cases"]) cases[c["name"]] = c;
  ASSERT_EQ(cases.size(), 3u);
  const json& hash = cases["hash/32x16/t0/egl"];
  EXPECT_EQ(hash["result"], "pass");
  ASSERT_TRUE(hash.contains("warnings")) << hash.dump(2);
  const std::string w = hash["warnings"][0];
  EXPECT_NE(w.find("1+1e-06"), std::string::npos) << w;         // the perturbation
  EXPECT_NE(w.find("max_abs"), std::string::npos) << w;         // the check it fails
  EXPECT_NE(w.find("of pixels move"), std::string::npos) << w;  // the share that moved
  EXPECT_NE(w.find("mean_diff"), std::string::npos) << w;       // a coarser metric
  EXPECT_FALSE(cases["hash_mean/32x16/t0/egl"].contains("warnings"))
      << cases["hash_mean/32x16/t0/egl"].dump(2);
  EXPECT_FALSE(cases["smooth/32x16/t0/egl"].contains("warnings"))
      << cases["smooth/32x16/t0/egl"].dump(2);
  const std::string junit = read_file(tmp.file("junit.xml"));
  EXPECT_NE(junit.find("warning: chaotic at its tolerance"), std::string::npos) << junit;
}

const json* check_named(const json& report, const std::string& name) {
  for (const json& c : report["checks"]) {
    if (c["name"] == name) return &c;
  }
  return nullptr;
}

TEST(StressChaosCli, HashIsChaoticSmoothIsStableAndTheFlagsWork) {
  TempDir tmp;
  tmp.write("hash.glsl", kHash);
  tmp.write("smooth.glsl", kSmooth);
  CommandResult r = run_toyrun(
      "stress hash.glsl --size 32x16 --no-knobs --json --out out --perturbations 1e-4,1e-6",
      tmp.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;  // chaotic warns, it does not fail
  json j = json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  const json* chaos = check_named(j, "chaos");
  ASSERT_NE(chaos, nullptr) << r.out;
  EXPECT_EQ((*chaos)["class"], "chaotic");
  EXPECT_EQ((*chaos)["verdict"], "warn");
  ASSERT_EQ((*chaos)["rows"].size(), 2u);
  EXPECT_EQ((*chaos)["rows"][0]["figures"]["perturb"], 1e-6);  // sorted small to large
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out/chaos.png")));

  CommandResult smooth =
      run_toyrun("stress smooth.glsl --size 32x16 --no-knobs --json", tmp.path());
  EXPECT_EQ(smooth.exit_code, 0) << smooth.err;
  const json js = json::parse(smooth.out, nullptr, false);
  ASSERT_NE(check_named(js, "chaos"), nullptr) << smooth.out;
  EXPECT_EQ((*check_named(js, "chaos"))["class"], "stable");

  CommandResult skipped =
      run_toyrun("stress hash.glsl --size 32x16 --no-knobs --no-chaos --json", tmp.path());
  EXPECT_EQ(skipped.exit_code, 0) << skipped.err;
  EXPECT_EQ(check_named(json::parse(skipped.out), "chaos"), nullptr);

  CommandResult bad = run_toyrun("stress hash.glsl --perturbations 0,1e-6", tmp.path());
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--perturbations"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace toyrun::testing
