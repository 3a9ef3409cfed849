// The golden tolerances discriminate: changes to the course scenes that a person would notice
// fail their goldens, and unchanged copies pass. Each mutation edits a fresh copy of shaders/
// (a text edit or a -D define), and runs with the checks of tests/golden/course.golden.json
// against the committed goldens. The table printed at the end is the source of the mutation
// columns of docs/golden-tolerances.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <utility>

#include "test_support.hpp"
#include "toyrun/builtin_assets.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Edit {
  std::string file;  // under the shaders/ copy
  std::string from, to;
};

struct Mutation {
  std::string name;
  std::string scene;  // raymarch, hard_shadow, soft_shadow, envmap
  std::vector<Edit> edits;
  std::vector<std::string> defines;  // -D style
  bool swapped_faces = false;        // envmap: a cube map from files with +Z and -Z exchanged
  // kPass: a change that alters no pixel (measured), so nobody can see it; kMeasured: reported
  // but not asserted (see docs/golden-tolerances.md).
  enum Expect { kFail, kPass, kMeasured } expect = kFail;
};

const char* const kScenes[] = {"raymarch", "hard_shadow", "soft_shadow", "envmap"};
const Edit kHitEps{"lib/course_scene.glsl", "#define HIT_EPS 0.001", "#define HIT_EPS 0.01"};
const Edit kLight{"lib/course_scene.glsl", "#define LIGHT_POS vec3(-2, 2, 1.0)",
                  "#define LIGHT_POS vec3(-1.9, 2, 1.0)"};
const std::string kCamera = "CAMERA_POS=vec3(0.05,0.7,4.0)";  // moved 0.05 along x

std::vector<Mutation> mutations() {
  std::vector<Mutation> m;
  for (const char* scene : kScenes) {
    m.push_back({"light_moved_0.1", scene, {kLight}, {}});
    // In envmap the larger epsilon moves only a few silhouette pixels (10 at 160x90), as
    // softpipe does: measured, not asserted.
    m.push_back({"hit_eps_0.01",
                 scene,
                 {kHitEps},
                 {},
                 false,
                 std::string(scene) == "envmap" ? Mutation::kMeasured : Mutation::kFail});
    m.push_back({"camera_moved_0.05", scene, {}, {kCamera}});
  }
  m.push_back({"shadow_k_8",
               "soft_shadow",
               {{"soft_shadow.glsl", "#define SHADOW_K 14.0", "#define SHADOW_K 8.0"}},
               {}});
  // One step less in the shadow loop (`i < SHADOW_STEPS - 1`): no shadow ray of these scenes
  // needs all 256 steps, so not one pixel changes; it must pass. A coarse loop (16 steps) is
  // visible and must fail.
  m.push_back({"shadow_one_step_less",
               "hard_shadow",
               {{"hard_shadow.glsl", "i < SHADOW_STEPS &&", "i < SHADOW_STEPS - 1 &&"}},
               {},
               false,
               Mutation::kPass});
  m.push_back({"shadow_one_step_less",
               "soft_shadow",
               {{"soft_shadow.glsl", "i < SHADOW_STEPS &&", "i < SHADOW_STEPS - 1 &&"}},
               {},
               false,
               Mutation::kPass});
  m.push_back({"shadow_steps_16",
               "hard_shadow",
               {{"hard_shadow.glsl", "#define SHADOW_STEPS 256", "#define SHADOW_STEPS 16"}},
               {}});
  m.push_back({"shadow_steps_16",
               "soft_shadow",
               {{"soft_shadow.glsl", "#define SHADOW_STEPS 256", "#define SHADOW_STEPS 16"}},
               {}});
  m.push_back({"shadow_eps_0.01",
               "hard_shadow",
               {{"hard_shadow.glsl", "if (h < 0.001)", "if (h < 0.01)"}},
               {}});
  m.push_back({"cube_faces_swapped", "envmap", {}, {}, true});
  m.push_back({"reflectivity_0.5",
               "envmap",
               {{"envmap.glsl", "#define REFLECTIVITY 0.6", "#define REFLECTIVITY 0.5"}},
               {}});
  return m;
}

// The six faces of builtin://sky as sky_px.png ... sky_nz.png, optionally with +X and -X
// exchanged; and the envmap copy pointed at them.
void use_file_faces(const fs::path& shaders, bool swap) {
  auto sky = builtin_channel("builtin://sky");
  ASSERT_TRUE(sky.ok()) << sky.error().format();
  const char* names[] = {"px", "nx", "py", "ny", "pz", "nz"};
  for (int i = 0; i < 6; ++i) {
    const int source = swap && i >= 4 ? 9 - i : i;  // pz <-> nz
    Status s = write_image((shaders / ("sky_" + std::string(names[i]) + ".png")).string(),
                           sky->faces[source]);
    ASSERT_TRUE(s.ok()) << s.error().format();
  }
  const fs::path envmap = shaders / "envmap.glsl";
  std::string text = read_file(envmap.string());
  const std::string from = "#iChannel0 \"builtin://sky\"";
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "envmap.glsl no longer names builtin://sky";
  text.replace(at, from.size(), "#iChannel0 \"file://sky_{}.png\"");
  std::ofstream(envmap, std::ios::binary) << text;
}

// A copy of shaders/ under `dir` with the mutation applied; returns the scene's path.
std::string mutated_copy(const Mutation& m, const fs::path& dir) {
  fs::create_directories(dir);
  fs::copy(source_path("shaders"), dir, fs::copy_options::recursive);
  for (const Edit& e : m.edits) {
    const fs::path file = dir / e.file;
    std::string text = read_file(file.string());
    const size_t at = text.find(e.from);
    EXPECT_NE(at, std::string::npos) << m.name << ": '" << e.from << "' not in " << e.file;
    if (at == std::string::npos) continue;
    text.replace(at, e.from.size(), e.to);
    std::ofstream(file, std::ios::binary) << text;
  }
  if (m.scene == "envmap") use_file_faces(dir, m.swapped_faces);
  return (dir / (m.scene + ".glsl")).string();
}

std::string metric_text(const json& metrics, const char* key) {
  const json& v = metrics[key];
  if (v.is_string()) return v.get<std::string>();
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v.get<double>());
  return buf;
}

TEST(GoldenMutations, NoticeableChangesFailAndUnchangedCopiesPass) {
  const json course = json::parse(read_file(source_path("tests/golden/course.golden.json")));
  TempDir tmp;
  json cases = json::array();
  std::vector<Mutation> all = mutations();
  // Controls: the unchanged scenes (envmap with its faces loaded from files) must pass.
  for (const char* scene : kScenes)
    all.push_back({"control", scene, {}, {}, false, Mutation::kPass});
  for (size_t i = 0; i < all.size(); ++i) {
    const Mutation& m = all[i];
    const std::string shader = mutated_copy(m, fs::path(tmp.path()) / std::to_string(i));
    json entry = {{"name", m.name + "/" + m.scene},
                  {"golden", m.scene},
                  {"shader", shader},
                  {"times", {0}},
                  {"backends", {"egl"}}};
    if (!m.defines.empty()) entry["defines"] = m.defines;
    cases.push_back(entry);
  }
  // FLIP is measured for the table of docs/golden-tolerances.md (bounds of 1: never decisive).
  json defaults = course["defaults"];
  defaults["checks"].push_back({{"metric", "flip"}, {"max", 1}});
  defaults["checks"].push_back({{"metric", "flip_p99"}, {"max", 1}});
  json manifest = {{"golden_dir", source_path("golden")}, {"defaults", defaults}, {"cases", cases}};
  const std::string path = tmp.write("mutations.golden.json", manifest.dump(2));
  const std::string report_path = tmp.file("report.json");
  CommandResult r = run_toyrun("test '" + path + "' -q --json '" + report_path + "' --artifacts '" +
                                   tmp.file("artifacts") + "'",
                               tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json report = json::parse(read_file(report_path), nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << r.err;

  std::printf("%-44s %-7s %-9s %-9s %-9s %-8s %-9s\n", "case", "result", "max_abs", "rmse", "ssim",
              "psnr", "frac>1/255");
  int checked = 0;
  for (const json& c : report["cases"]) {
    const std::string name = c["name"];
    const std::string result = c["result"];
    const std::string base = name.substr(0, name.find('/', name.find('/') + 1));
    Mutation::Expect expect = Mutation::kFail;
    for (const Mutation& m : all) {
      if (m.name + "/" + m.scene == base) expect = m.expect;
    }
    if (c.contains("metrics")) {
      const json& m = c["metrics"];
      std::printf("%-44s %-7s %-9s %-9s %-9s %-8s %-9s\n", name.c_str(), result.c_str(),
                  metric_text(m, "max_abs").c_str(), metric_text(m, "rmse").c_str(),
                  metric_text(m, "ssim").c_str(), metric_text(m, "psnr").c_str(),
                  metric_text(m, "fraction_over_1_255").c_str());
      std::string checks = "    checks:";
      for (const json& k : c["checks"]) {
        char buf[96];
        std::snprintf(
            buf, sizeof buf, " %s%s=%s", k["metric"].get<std::string>().c_str(),
            k["metric"] == "fraction_over" ? metric_text(k, "threshold").insert(0, 1, '@').c_str()
                                           : "",
            k["value"].is_string() ? k["value"].get<std::string>().c_str()
                                   : std::to_string(k["value"].get<double>()).c_str());
        checks += buf;
      }
      std::printf("%s\n", checks.c_str());
    }
    // FLIP sees every change: 0 where no pixel changes, and at least 0.0025 for every required
    // mutation (the smallest measured is 0.0031, shadow_steps_16/hard_shadow at 800x450; a
    // floor, not a tolerance: softpipe's envmap at 160x90 scores 0.0088, see
    // docs/golden-tolerances.md#flip).
    bool saw_flip = false;
    for (const json& k : c.value("checks", json::array())) {
      if (k["metric"] != "flip") continue;
      saw_flip = true;
      ASSERT_TRUE(k["value"].is_number()) << name << ": " << k.dump();
      const double flip = k["value"].get<double>();
      if (expect == Mutation::kPass) {
        EXPECT_EQ(flip, 0.0) << name;
      } else if (expect == Mutation::kFail) {
        EXPECT_GE(flip, 0.0025) << name;
      }
    }
    if (result != "error") {
      EXPECT_TRUE(saw_flip) << name << ": no flip value in the report";
    }
    // A mutant must fail its checks: an error (say, a compile error) would prove nothing.
    if (expect == Mutation::kMeasured) {
      EXPECT_NE(result, "error") << name << ": " << c["messages"].dump();
    } else {
      EXPECT_EQ(result, expect == Mutation::kFail ? "fail" : "pass")
          << name << ": " << c["messages"].dump();
    }
    ++checked;
  }
  // Every mutation and control at every default size.
  EXPECT_EQ(checked, static_cast<int>(all.size() * course["defaults"]["sizes"].size()));
}

// The lecture's scenes (tests/golden/lecture.golden.json): each mutation is a -D define on one
// case, with that case's own checks and golden. The table printed is the source of the lecture
// mutation table of docs/golden-tolerances.md.
struct LectureMutation {
  std::string golden_case;  // a case of lecture.golden.json
  std::string define;       // NAME=VALUE, replacing the case's own NAME if it has one
  Mutation::Expect expect = Mutation::kFail;
};

std::vector<LectureMutation> lecture_mutations() {
  const std::string light = "LIGHT_POS=vec3(-1.9,2,1.0)";  // moved 0.1 along x
  return {
      {"shadow_map", "BIAS=0.01"},
      {"shadow_map", "MAP_SIZE=64"},
      {"shadow_map", "MAP_SIZE=100"},
      {"shadow_map", light},
      {"shadow_map", "BIAS=0.1", Mutation::kMeasured},  // passes: few pixels move at 128 texels
      {"pcf", "PCF_TAPS=4"},
      {"pcf", "PCF_TAPS=1"},
      {"pcf", "PCF_RADIUS=3.0"},
      {"pcf", "BIAS=0.03"},
      {"pcf", "MAP_SIZE=100"},
      {"pcf", light},
      {"baked_light", "LIGHTMAP_SIZE=16"},
      {"baked_light", "BAKE_SAMPLES=4"},
      {"baked_light", "LIGHT_RADIUS=0.05"},
      {"baked_light", "LIGHT_POS=vec3(-2,2.2,1.0)"},
      {"baked_light", "LIGHTMAP_SIZE=64", Mutation::kMeasured},  // passes: the light is smooth
      {"ssao", "AO_RADIUS=0.4"},
      {"ssao", "AO_SAMPLES=8"},
      {"ssao", "AO_STEPS=2"},
      {"ssao", "AO_THICKNESS=0.1"},
      {"ssao", "BLUR_RADIUS=0"},
      {"ssao", "AMBIENT=0.85"},
      {"ssao", "BLUR_RADIUS=1", Mutation::kMeasured},  // the noise changes a little
      {"reflections", "REFLECT_MODE=1"},
      {"reflections", "MIRROR=0.75"},
      {"reflections", "PLANE_MIRROR=0.3"},
      {"reflections", "PYRAMID_ALBEDO=vec3(0.8,0.5,0.2)"},
      {"reflections", light},
      // The cube map's centre moved 0.25 up: only the pyramid's grazing edges reflect the plane.
      {"reflections", "ENV_CENTER=vec3(0,0.6,0)", Mutation::kMeasured},
      {"reflections_traced", "BOUNCES=0"},
      {"reflections_traced", "MIRROR=0.75"},
      {"reflections_traced", light},
      // A ray of this scene meets at most three surfaces (pyramid, plane, pyramid): a ray going up
      // off a pyramid face (whose normals point up) only climbs, and the pyramid is convex, so it
      // reaches the sky, which the environment after the last bounce also gives. BOUNCES 2 and
      // more are the same image, pixel for pixel.
      {"reflections_traced", "BOUNCES=2", Mutation::kPass},
      {"reflections_traced", "BOUNCES=8", Mutation::kPass},
      // BOUNCES 1 misses the third surface, which only grazing rays where the pyramid meets the
      // plane reach (9 pixels of 800x450, none of 320x180).
      {"reflections_traced", "BOUNCES=1", Mutation::kMeasured},
  };
}

// `defines` with NAME=VALUE put in place of its NAME (or added).
json with_define(json defines, const std::string& define) {
  const std::string name = define.substr(0, define.find('='));
  json out = json::array();
  for (const json& d : defines) {
    const std::string text = d.get<std::string>();
    if (text.substr(0, text.find('=')) != name) out.push_back(text);
  }
  out.push_back(define);
  return out;
}

TEST(GoldenMutations, LectureScenesNoticeableChangesFailAndControlsPass) {
  const json lecture = json::parse(read_file(source_path("tests/golden/lecture.golden.json")));
  std::map<std::string, json> by_name;
  for (const json& c : lecture["cases"]) {
    json merged = lecture["defaults"];
    for (const auto& [key, v] : c.items()) merged[key] = v;
    const std::string shader = c["shader"].get<std::string>();
    merged["shader"] = source_path(shader.substr(shader.find("shaders/")));
    merged["golden"] = c["name"];
    merged["backends"] = {"egl"};
    by_name[c["name"].get<std::string>()] = merged;
  }
  std::vector<LectureMutation> all = lecture_mutations();
  for (const auto& [name, entry] : by_name) all.push_back({name, "", Mutation::kPass});  // controls
  TempDir tmp;
  json cases = json::array();
  for (size_t i = 0; i < all.size(); ++i) {
    ASSERT_TRUE(by_name.count(all[i].golden_case)) << all[i].golden_case;
    json entry = by_name[all[i].golden_case];
    entry["name"] = std::to_string(i).insert(0, 1, 'm') + "_" + all[i].golden_case;
    if (!all[i].define.empty()) entry["defines"] = with_define(entry["defines"], all[i].define);
    cases.push_back(entry);
  }
  json manifest = {{"golden_dir", source_path("golden")}, {"cases", cases}};
  const std::string path = tmp.write("lecture_mutations.golden.json", manifest.dump(2));
  const std::string report_path = tmp.file("report.json");
  CommandResult r = run_toyrun("test '" + path + "' -q --json '" + report_path + "'", tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json report = json::parse(read_file(report_path), nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << r.err;
  std::printf("%-20s %-34s %-7s %-9s %-9s %-9s %-9s\n", "case", "define", "result", "rmse", "ssim",
              "frac>1/255", "mean_diff");
  int checked = 0;
  for (const json& c : report["cases"]) {
    const std::string name = c["name"];
    const size_t i = std::strtoul(name.c_str() + 1, nullptr, 10);  // "m<i>_<case>"
    ASSERT_LT(i, all.size()) << name;
    const LectureMutation& m = all[i];
    if (c.contains("metrics")) {
      const json& k = c["metrics"];
      std::string mean = "-";
      for (const json& check : c.value("checks", json::array())) {
        if (check["metric"] == "mean_diff") mean = metric_text(check, "value");
      }
      std::printf("%-20s %-34s %-7s %-9s %-9s %-9s %-9s\n", m.golden_case.c_str(),
                  m.define.empty() ? "(control)" : m.define.c_str(),
                  c["result"].get<std::string>().c_str(), metric_text(k, "rmse").c_str(),
                  metric_text(k, "ssim").c_str(), metric_text(k, "fraction_over_1_255").c_str(),
                  mean.c_str());
    }
    if (m.expect == Mutation::kMeasured) {
      EXPECT_NE(c["result"], "error") << name << " " << m.define << ": " << c["messages"].dump();
    } else {
      EXPECT_EQ(c["result"], m.expect == Mutation::kFail ? "fail" : "pass")
          << name << " " << m.define << ": " << c["messages"].dump();
    }
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(all.size()));
}

}  // namespace
}  // namespace toyrun::testing
