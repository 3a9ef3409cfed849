#include "toyrun/harness/golden_manifest.hpp"

#include <gtest/gtest.h>

#include <set>

namespace toyrun {
namespace {

const char* kPath = "/m/tests/golden/a.golden.json";

Manifest parse_ok(const std::string& text) {
  auto m = parse_manifest(text, kPath);
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.ok() ? *m : Manifest{};
}

TEST(GoldenManifest, ExpandsTheMatrixInOrder) {
  Manifest m = parse_ok(R"({"golden_dir": "../../golden",
    "defaults": {"checks": [{"metric": "ssim", "min": 0.99}]},
    "cases": [{"name": "s", "shader": "../../shaders/s.glsl", "sizes": ["800x450", "160x90"],
               "times": [0, 1.5], "backends": ["egl", "osmesa"]}]})");
  ASSERT_EQ(m.cases.size(), 8u);
  EXPECT_EQ(m.cases[0].name, "s/800x450/t0/egl");
  EXPECT_EQ(m.cases[1].name, "s/800x450/t0/osmesa");
  EXPECT_EQ(m.cases[2].name, "s/800x450/t1.5/egl");
  EXPECT_EQ(m.cases[7].name, "s/160x90/t1.5/osmesa");
  EXPECT_EQ(m.cases[0].spec.shader, "/m/shaders/s.glsl");
  EXPECT_EQ(m.cases[7].spec.target.width, 160);
  EXPECT_EQ(m.cases[7].spec.context.backend, Backend::kOsmesa);
  // Both backends share one golden; the time is part of its path.
  EXPECT_EQ(m.cases[0].golden_path(), "/m/golden/s/800x450/t0.png");
  EXPECT_EQ(m.cases[1].golden_path(), m.cases[0].golden_path());
  EXPECT_EQ(m.cases[2].record_path(), "/m/golden/s/800x450/t1.5.json");
}

TEST(GoldenManifest, CaseFieldsReplaceDefaultGroups) {
  Manifest m = parse_ok(R"({"defaults": {"sizes": ["8x8", "4x4"], "backends": ["osmesa"],
      "fps": 30, "checks": [{"metric": "rmse", "max": 0.1}]},
    "cases": [{"name": "a", "shader": "a.glsl", "size": "2x2", "frame": 7, "float": true,
               "golden": "shared/a", "defines": ["K=2"], "mouse": "1,2,3,4",
               "channels": {"0": "builtin://checker,filter=nearest"}}]})");
  ASSERT_EQ(m.cases.size(), 1u);
  const GoldenCase& c = m.cases[0];
  EXPECT_TRUE(c.error.empty()) << c.error;
  EXPECT_EQ(c.name, "a/2x2/f7/osmesa");
  EXPECT_DOUBLE_EQ(c.spec.fps, 30);
  EXPECT_EQ(*c.spec.frame, 7);
  EXPECT_EQ(c.golden_path(), "/m/tests/golden/golden/shared/a/2x2/f7.exr");
  ASSERT_EQ(c.spec.scene.defines.size(), 1u);
  EXPECT_EQ(c.spec.scene.defines[0].name, "K");
  EXPECT_FLOAT_EQ(c.spec.mouse.w, 4);
  ASSERT_TRUE(c.spec.scene.channel_overrides[0].has_value());
  EXPECT_EQ(c.spec.scene.channel_overrides[0]->source, "builtin://checker");
  ASSERT_EQ(c.checks.size(), 1u);
}

TEST(GoldenManifest, BadEntryBecomesAnErroredCaseNamingFileCaseAndField) {
  Manifest m = parse_ok(R"({"cases": [
      {"name": "good", "shader": "g.glsl", "checks": [{"metric": "rmse", "max": 0.1}]},
      {"name": "typo", "shader": "t.glsl", "sizes": ["8x8"], "tiems": [1],
       "checks": [{"metric": "rmse", "max": 0.1}]},
      {"name": "dir", "shader": "d.glsl", "checks": [{"metric": "ssim", "max": 0.1}]},
      {"name": "nochecks", "shader": "n.glsl"},
      {"name": "../up", "shader": "u.glsl", "checks": [{"metric": "rmse", "max": 0.1}]}]})");
  ASSERT_EQ(m.cases.size(), 5u);
  EXPECT_TRUE(m.cases[0].error.empty());
  EXPECT_EQ(m.cases[1].name, "typo");
  EXPECT_NE(m.cases[1].error.find(kPath), std::string::npos) << m.cases[1].error;
  EXPECT_NE(m.cases[1].error.find("case 'typo'"), std::string::npos) << m.cases[1].error;
  EXPECT_NE(m.cases[1].error.find("field 'tiems'"), std::string::npos) << m.cases[1].error;
  EXPECT_NE(m.cases[2].error.find("checks[0].max"), std::string::npos) << m.cases[2].error;
  EXPECT_NE(m.cases[3].error.find("field 'checks'"), std::string::npos) << m.cases[3].error;
  EXPECT_NE(m.cases[4].error.find("field 'name'"), std::string::npos) << m.cases[4].error;
}

TEST(GoldenManifest, UnusableFilesAreInputErrors) {
  auto syntax = parse_manifest("{\"cases\": [", kPath);
  ASSERT_FALSE(syntax.ok());
  EXPECT_EQ(syntax.error().kind, ErrorKind::kInput);
  EXPECT_NE(syntax.error().message.find(kPath), std::string::npos);
  auto top = parse_manifest(R"({"cases": [], "golden_dri": "x"})", kPath);
  ASSERT_FALSE(top.ok());
  EXPECT_NE(top.error().message.find("golden_dri"), std::string::npos);
  EXPECT_FALSE(parse_manifest(R"({"defaults": {"colour": 1}, "cases": []})", kPath).ok());
  EXPECT_FALSE(parse_manifest(R"([1, 2])", kPath).ok());
}

TEST(GoldenManifest, SelectionByFilterGlobExactAndShard) {
  Manifest m = parse_ok(R"({"defaults": {"checks": [{"metric": "rmse", "max": 0.1}],
      "sizes": ["8x8", "4x4"], "backends": ["egl", "osmesa"]},
    "cases": [{"name": "a", "shader": "a.glsl"}, {"name": "b", "shader": "b.glsl"}]})");
  ASSERT_EQ(m.cases.size(), 8u);
  auto count = [&](const CaseSelection& s) {
    int n = 0;
    for (const GoldenCase& c : m.cases) n += is_selected(c, s);
    return n;
  };
  EXPECT_EQ(count({{"b/"}, {}}), 4);
  EXPECT_EQ(count({{"*/4x4/*"}, {}}), 4);
  EXPECT_EQ(count({{"*/4x4/egl"}, {}}), 0);  // the time sits between size and backend
  EXPECT_EQ(count({{"a/*/osmesa"}, {}}), 2);
  EXPECT_EQ(count({{}, {"a/8x8/t0/egl"}}), 1);
  EXPECT_EQ(count({{}, {"a/8x8"}}), 0);  // exact means exact
  // Shards partition the cases.
  std::multiset<std::string> seen;
  for (int k = 1; k <= 3; ++k) {
    CaseSelection s;
    s.shard_index = k;
    s.shard_count = 3;
    for (const GoldenCase& c : m.cases) {
      if (is_selected(c, s)) seen.insert(c.name);
    }
  }
  EXPECT_EQ(seen.size(), m.cases.size());
  EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()).size(), m.cases.size());
  EXPECT_FALSE(parse_shard("0/3").ok());
  EXPECT_FALSE(parse_shard("4/3").ok());
  EXPECT_TRUE(parse_shard("3/3").ok());
}

}  // namespace
}  // namespace toyrun
