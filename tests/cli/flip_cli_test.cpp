// FLIP through the binary: compare's flip checks, --flip, --heatmap-metric flip, and the
// flip.png artifact of a failing golden case with a flip check.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "test_support.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(FlipCli, CompareChecksPrintsAndDrawsFlip) {
  TempDir tmp;
  // Two course goldens that differ in their shadows only.
  const std::string a = source_path("golden/hard_shadow/160x90/t0.png");
  const std::string b = source_path("golden/soft_shadow/160x90/t0.png");
  const std::string heatmap = tmp.file("flip.png");
  CommandResult r =
      run_toyrun("compare '" + a + "' '" + b + "' --check 'flip<=0.01' --check " +
                     "'flip_p50<=0.01' --heatmap '" + heatmap + "' --heatmap-metric flip --json",
                 tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;  // the mean check fails
  const json j = json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  const double mean = j["metrics"]["flip"]["mean"].get<double>();
  EXPECT_GT(mean, 0.01);
  EXPECT_LT(mean, 0.1);  // a shadow's softness, not a different image
  EXPECT_EQ(j["checks"][0]["check"], "flip <= 0.01");
  EXPECT_FALSE(j["checks"][0]["ok"].get<bool>());
  EXPECT_DOUBLE_EQ(j["checks"][0]["value"].get<double>(), mean);
  EXPECT_EQ(j["checks"][1]["check"], "flip_p50 <= 0.01");  // most pixels are equal
  EXPECT_TRUE(j["checks"][1]["ok"].get<bool>());
  auto map = read_image(heatmap, ReadAs::kRGBA8);
  ASSERT_TRUE(map.ok()) << map.error().message;
  EXPECT_EQ(map->width, 160);
  EXPECT_EQ(map->height, 90);
  EXPECT_EQ(map->bytes[2], 4);  // the top-left corner is unchanged: magma(0) = (0, 0, 4)
  bool lit = false;
  for (size_t i = 0; i < map->bytes.size(); i += 4) lit = lit || map->bytes[i] > 100;
  EXPECT_TRUE(lit) << "no pixel of the FLIP map is bright";

  // Without a flip check or --flip, FLIP is not computed.
  CommandResult plain = run_toyrun("compare '" + a + "' '" + b + "' --json", tmp.path());
  const json p = json::parse(plain.out, nullptr, false);
  ASSERT_FALSE(p.is_discarded()) << plain.out;
  EXPECT_FALSE(p["metrics"].contains("flip"));
  // The same image: 0, and the check holds.
  CommandResult same = run_toyrun("compare '" + a + "' '" + a + "' --check 'flip<=0'", tmp.path());
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_NE(same.out.find("ok    flip 0 <= max 0"), std::string::npos) << same.out;
}

TEST(FlipCli, AFailingCaseWithAFlipCheckLeavesTheFlipMap) {
  TempDir tmp;
  tmp.write("t.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(0.5, 0.5, 0.5, 1); }\n");
  const json manifest = {{"golden_dir", "golden"},
                         {"cases",
                          {{{"name", "t"},
                            {"shader", "t.glsl"},
                            {"size", "16x16"},
                            {"checks", {{{"metric", "flip"}, {"max", 0.05}}}}}}}};
  tmp.write("t.golden.json", manifest.dump(2));
  CommandResult u = run_toyrun("test t.golden.json --update", tmp.path());
  ASSERT_EQ(u.exit_code, 0) << u.err;
  CommandResult pass = run_toyrun("test t.golden.json --artifacts art", tmp.path());
  EXPECT_EQ(pass.exit_code, 0) << pass.err;
  // Grey 0.5 -> (0.6, 0.5, 0.5): FLIP 0.2496 (flip_test.cpp works it out), over 0.05.
  tmp.write("t.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(0.6, 0.5, 0.5, 1); }\n");
  CommandResult fail = run_toyrun("test t.golden.json --artifacts art --json r.json", tmp.path());
  EXPECT_EQ(fail.exit_code, 1) << fail.err;
  EXPECT_NE((fail.out + fail.err).find("flip 0.2"), std::string::npos) << fail.out << fail.err;
  int maps = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(tmp.path()) / "art")) {
    if (e.path().filename() == "flip.png") ++maps;
  }
  EXPECT_EQ(maps, 1);
  const json report = json::parse(read_file(tmp.file("r.json")), nullptr, false);
  ASSERT_FALSE(report.is_discarded());
  EXPECT_EQ(report["cases"][0]["checks"][0]["metric"], "flip");
}

}  // namespace
}  // namespace toyrun::testing
