#include "toyrun/harness/golden_manifest.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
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

TEST(GoldenManifest, InputTimelineGivesTheCasesMouseAndKeys) {
  Manifest m = parse_ok(R"({"cases": [
      {"name": "drag", "shader": "d.glsl", "frame": 3, "checks": [{"metric": "rmse", "max": 0.1}],
       "input": {"events": [{"frame": 1, "mouse": "down", "x": 4, "y": 5},
                            {"frame": 2, "mouse": "move", "x": 6, "y": 7},
                            {"frame": 3, "key": 32, "down": true}]}},
      {"name": "bad", "shader": "b.glsl", "checks": [{"metric": "rmse", "max": 0.1}],
       "input": {"events": [{"frame": 0, "mouse": "down", "x": 1}]}}]})");
  ASSERT_EQ(m.cases.size(), 2u);
  const GoldenCase& c = m.cases[0];
  ASSERT_TRUE(c.error.empty()) << c.error;
  ASSERT_TRUE(c.spec.input.has_value());
  const FrameInput in = frame_input(c.spec, std::nullopt);  // frame 3: held, dragged to (6, 7)
  EXPECT_EQ(in.mouse.x, 6);
  EXPECT_EQ(in.mouse.y, 7);
  EXPECT_EQ(in.mouse.z, 4);
  EXPECT_EQ(in.mouse.w, -5);
  EXPECT_EQ(input_at(*c.spec.input, 3).keyboard[256 + 32], 255);
  EXPECT_NE(m.cases[1].error.find("field 'input'"), std::string::npos) << m.cases[1].error;
  EXPECT_NE(m.cases[1].error.find("events[0].y: expected a number of pixels"), std::string::npos)
      << m.cases[1].error;
}

// "input" may name a timeline file (what `view --record` writes), relative to the manifest.
TEST(GoldenManifest, InputTimelineFromAFileBesideTheManifest) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("toyrun_manifest_input_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "inputs");
  std::ofstream(dir / "inputs" / "drag.json")
      << R"({"events": [{"frame": 1, "mouse": "down", "x": 4, "y": 5},
                        {"frame": 2, "mouse": "move", "x": 6, "y": 7}]})";
  auto m = parse_manifest(R"({"defaults": {"checks": [{"metric": "rmse", "max": 0.1}]}, "cases": [
      {"name": "drag", "shader": "d.glsl", "frame": 3, "input": "inputs/drag.json"},
      {"name": "missing", "shader": "d.glsl", "input": "inputs/none.json"},
      {"name": "number", "shader": "d.glsl", "input": 7}]})",
                          (dir / "m.golden.json").string());
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->cases.size(), 3u);
  ASSERT_TRUE(m->cases[0].error.empty()) << m->cases[0].error;
  const FrameInput in = frame_input(m->cases[0].spec, std::nullopt);  // dragged to (6, 7)
  EXPECT_EQ(in.mouse.x, 6);
  EXPECT_EQ(in.mouse.y, 7);
  EXPECT_EQ(in.mouse.z, 4);
  EXPECT_NE(m->cases[1].error.find("field 'input'"), std::string::npos) << m->cases[1].error;
  EXPECT_NE(m->cases[1].error.find((dir / "inputs" / "none.json").string()), std::string::npos)
      << m->cases[1].error;
  EXPECT_NE(m->cases[2].error.find("expected {\"events\": [...]} or the path of such a file"),
            std::string::npos)
      << m->cases[2].error;
  std::filesystem::remove_all(dir);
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

// The one errored case an entry becomes, or "" when it expanded cleanly.
std::string entry_error(const std::string& entry_fields) {
  Manifest m = parse_ok(R"({"cases": [{"name": "e", "shader": "e.glsl", )" + entry_fields + "}]}");
  for (const GoldenCase& c : m.cases) {
    if (!c.error.empty()) return c.error;
  }
  return "";
}

TEST(GoldenManifest, TimesThatPercentGMergedGetTheirOwnCasesAndGoldens) {
  Manifest m = parse_ok(R"({"cases": [{"name": "t", "shader": "t.glsl",
      "times": [1000000, 1000001, 0.1], "checks": [{"metric": "rmse", "max": 0.1}]}]})");
  ASSERT_EQ(m.cases.size(), 3u);
  EXPECT_EQ(m.cases[0].name, "t/800x450/t1e+06/egl");
  EXPECT_EQ(m.cases[1].name, "t/800x450/t1000001/egl");
  EXPECT_EQ(m.cases[2].name, "t/800x450/t0.1/egl");
  EXPECT_NE(m.cases[0].golden_path(), m.cases[1].golden_path());
}

TEST(GoldenManifest, DuplicateExpandedNamesAreAnErrorNamingFileAndCase) {
  const std::string checks = R"("checks": [{"metric": "rmse", "max": 0.1}])";
  EXPECT_EQ(entry_error(R"("sizes": ["8x8", "8x8"], )" + checks),
            std::string(kPath) +
                ": case 'e': expands to the case name 'e/8x8/t0/egl' twice (a repeated size, "
                "time or backend, or another entry's case)");
  EXPECT_EQ(entry_error(R"("times": [0.5, 0.50], )" + checks),
            std::string(kPath) +
                ": case 'e': expands to the case name 'e/800x450/t0.5/egl' twice (a repeated "
                "size, time or backend, or another entry's case)");
  // A repeated backend (as written in the issue's report, sizes and times alike).
  Manifest m = parse_ok(R"({"defaults": {"checks": [{"metric": "rmse", "max": 0.1}]}, "cases": [
      {"name": "a", "shader": "a.glsl", "backends": ["egl", "egl"]}]})");
  ASSERT_EQ(m.cases.size(), 1u);
  EXPECT_NE(m.cases[0].error.find("'a/800x450/t0/egl' twice"), std::string::npos);
}

TEST(GoldenManifest, ListExpansionIsCapped) {
  std::string times;
  for (int i = 0; i < 1001; ++i) (times += i ? "," : "") += std::to_string(i);
  std::string sizes;
  for (int i = 1; i <= 10; ++i)
    sizes += std::string(i > 1 ? "," : "") + "\"" + std::to_string(i) + "x1\"";
  EXPECT_EQ(entry_error("\"times\": [" + times + "], \"sizes\": [" + sizes +
                        "], \"checks\": [{\"metric\": \"rmse\", \"max\": 0.1}]"),
            std::string(kPath) +
                ": case 'e': field 'sizes': expands to 10010 cases (10 sizes x 1001 times x 1 "
                "backends); a manifest may have at most 10000 cases");
  // 1000 x 10 is exactly the cap: accepted.
  std::string fewer;
  for (int i = 0; i < 1000; ++i) (fewer += i ? "," : "") += std::to_string(i);
  EXPECT_EQ(entry_error("\"times\": [" + fewer + "], \"sizes\": [" + sizes +
                        "], \"checks\": [{\"metric\": \"rmse\", \"max\": 0.1}]"),
            "");
}

TEST(GoldenManifest, NumbersOutOfRangeAreEntryErrors) {
  const std::string checks = R"("checks": [{"metric": "rmse", "max": 0.1}])";
  const std::string head = std::string(kPath) + ": case 'e': field ";
  EXPECT_EQ(entry_error(R"("times": [1e7, 10000000.5], )" + checks),
            head + "'times': expected numbers from 0 to 1e+07");
  EXPECT_EQ(entry_error(R"("frames": [99999999999], )" + checks),
            head + "'frames': expected integers from 0 to 10000000");
  EXPECT_EQ(entry_error(R"("frames": [18446744073709551615], )" + checks),
            head + "'frames': expected integers from 0 to 10000000");
  EXPECT_EQ(entry_error(R"("fps": 1e-300, )" + checks),
            head + "'fps': expected a number from 0.001 to 10000");
  EXPECT_EQ(entry_error(R"("timeout": 1e19, )" + checks),
            head + "'timeout': expected seconds from 0 to 1e+06 (0: no limit)");
  EXPECT_EQ(entry_error(R"("size": "4294967297x1", )" + checks),
            head + "'sizes': expected \"WxH\" strings such as \"800x450\"");
}

TEST(GoldenManifest, InfiniteNonNumericAndUnsatisfiableBoundsAreEntryErrors) {
  const std::string head = std::string(kPath) + ": case 'e': field ";
  // A number past double's range is no number JSON can hold: the whole file is refused.
  auto inf = parse_manifest(R"({"cases": [{"name": "e", "shader": "e.glsl",
      "checks": [{"metric": "rmse", "max": 1e999}]}]})",
                            kPath);
  ASSERT_FALSE(inf.ok());
  EXPECT_EQ(inf.error().kind, ErrorKind::kInput);
  EXPECT_EQ(inf.error().message, std::string(kPath) +
                                     ": JSON syntax error: [json.exception.out_of_range.406] "
                                     "number overflow parsing '1e999'");
  EXPECT_EQ(entry_error(R"("checks": [{"metric": "rmse", "max": "0.1"}])"),
            head + "'checks[0].max': missing or not a number");
  EXPECT_EQ(entry_error(R"("checks": [{"metric": "max_abs", "max": -1}])"),
            head + "'checks[0].max': -1 can never be met: max_abs is never below 0");
  EXPECT_EQ(entry_error(R"("checks": [{"metric": "ssim", "min": 1.5}])"),
            head + "'checks[0].min': 1.5 can never be met: ssim is at most 1");
  EXPECT_EQ(entry_error(R"("checks": [{"metric": "fraction_over", "max": 0.1, "threshold": -1}])"),
            head + "'checks[0].threshold': expected a finite number >= 0");
  // A non-finite bound built in memory (parse_check_spec, a manifest written by code).
  Check c;
  c.metric = Metric::kPsnr;
  c.bound = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(check_bound(c).error().message, "-inf: expected a finite number");
  EXPECT_EQ(entry_error(R"("checks": [{"metric": "max_abs", "max": 0}])"), "");  // exact match
}

TEST(GoldenManifest, FlipChecksAndTheirErrors) {
  const std::string head = std::string(kPath) + ": case 'e': field ";
  EXPECT_EQ(entry_error(R"("checks": [{"metric": "flip", "max": 0.05},
                                      {"metric": "flip_p99", "max": 0.3}])"),
            "");
  auto m = parse_ok(R"({"cases": [{"name": "e", "shader": "e.glsl",
      "checks": [{"metric": "flip_p99", "max": 0.3}]}]})");
  ASSERT_EQ(m.cases.size(), 1u);
  ASSERT_EQ(m.cases[0].checks.size(), 1u);
  EXPECT_EQ(m.cases[0].checks[0].metric, Metric::kFlipPercentile);
  EXPECT_DOUBLE_EQ(m.cases[0].checks[0].threshold, 99);
  EXPECT_EQ(entry_error(R"("checks": [{"metric": "flip", "min": 0.05}])"),
            head + "'checks[0].min': flip takes 'max', not 'min'");
  EXPECT_EQ(entry_error(R"("checks": [{"metric": "flip_p95", "min": 0.05}])"),
            head + "'checks[0].min': flip_p95 takes 'max', not 'min'");
  EXPECT_EQ(entry_error(R"("checks": [{"metric": "flip", "max": 0.1, "channel": "r"}])"),
            head + "'checks[0].channel': FLIP compares colours: it takes no channel");
  EXPECT_EQ(entry_error(R"("checks": [{"metric": "flip", "max": 0.1, "threshold": 0.5}])"),
            head + "'checks[0].threshold': only fraction_over takes a threshold");
  EXPECT_EQ(entry_error(R"("checks": [{"metric": "flip_p200", "max": 0.1}])"),
            head +
                "'checks[0].metric': unknown metric 'flip_p200': a FLIP percentile is flip_pNN "
                "with NN an integer 0-100, e.g. flip_p95");
}

TEST(GoldenManifest, DefinesWithABackslashOrCarriageReturnAreRejected) {
  const std::string checks = R"(, "checks": [{"metric": "rmse", "max": 0.1}])";
  const std::string head = std::string(kPath) + ": case 'e': field 'defines': ";
  EXPECT_EQ(entry_error(R"("defines": ["K=1\\"])" + checks),
            head + "SceneOptions.defines K: the value may not end in a backslash (it would join the next line)");
  EXPECT_EQ(entry_error(R"("defines": ["K=1\r#define iResolution x"])" + checks),
            head + "SceneOptions.defines K: the value may not contain a line break (CR or LF)");
}

TEST(GoldenManifest, AFifoOrFolderAsManifestIsAnInputError) {
  auto folder = load_manifest("/");
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().kind, ErrorKind::kInput);
  EXPECT_NE(folder.error().message.find("cannot read the manifest: is a folder"), std::string::npos)
      << folder.error().message;
  auto dev = load_manifest("/dev/zero");
  ASSERT_FALSE(dev.ok());
  EXPECT_NE(dev.error().message.find("cannot read the manifest: is a device, not a regular file"),
            std::string::npos)
      << dev.error().message;
}
}  // namespace
}  // namespace toyrun
