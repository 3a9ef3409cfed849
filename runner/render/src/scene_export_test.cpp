// The JSON export's structure without GL: pass order and the site's ids, channel mapping, self
// feedback, sampler fields, defines, the warnings for media the site lacks, and the errors for
// what the site cannot express. Expected ids are the site's (shadertoy.md, "The site's JSON
// export"); expected samplers are what each directive below asks for.
#include "toyrun/scene_export.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace toyrun {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class SceneExport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("toyrun_scene_export_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    fs::create_directories(fs::path(path).parent_path());
    std::ofstream(path) << text;
    return path;
  }

  // Image reads Buffer A (a.glsl, first met) and Buffer B (b.glsl), the keyboard and a
  // built-in; Buffer A reads itself (repeat) and Buffer B; both passes include lib.glsl.
  Result<Scene> multipass(const SceneOptions& options = {}) {
    write("lib.glsl", "float lib_value() { return 0.25; }\n");
    write("a.glsl",
          "#iChannel0 \"self\"\n"
          "#iChannel0::WrapMode \"Repeat\"\n"
          "#iChannel1 \"file://b.glsl\"\n"
          "#include \"lib.glsl\"\n"
          "void mainImage(out vec4 c, in vec2 f) {\n"
          "  c = texture(iChannel0, f) + texture(iChannel1, f) * lib_value();\n"
          "}\n");
    write("b.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(K); }\n");
    const std::string image =
        write("image.glsl",
              "#iChannel0 \"file://a.glsl\"\n"
              "#iChannel1 \"file://b.glsl\"\n"
              "#iChannel1::MinFilter \"Linear\"\n"
              "#iChannel1::WrapMode \"Repeat\"\n"
              "#iChannel2 \"keyboard\"\n"
              "#iChannel3 \"builtin://noise\"\n"
              "#include \"lib.glsl\"\n"
              "void mainImage(out vec4 c, in vec2 f) {\n"
              "  c = texture(iChannel0, f) + texture(iChannel1, f) + texture(iChannel2, f) +\n"
              "      texture(iChannel3, f) * lib_value();\n"
              "}\n");
    return load_scene(image, options);
  }

  fs::path dir_;
};

SceneOptions with_defines() {
  SceneOptions options;
  options.defines = {{"K", "2.0"}, {"FLAG", ""}};
  return options;
}

TEST_F(SceneExport, MultipassIdsChannelsSamplersAndDefines) {
  auto scene = multipass(with_defines());
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  auto out = export_shadertoy_json(*scene);
  ASSERT_TRUE(out.ok()) << out.error().format();
  const json doc = json::parse(out->json);
  ASSERT_TRUE(doc["Shader"]["renderpass"].is_array());
  const json& passes = doc["Shader"]["renderpass"];
  ASSERT_EQ(passes.size(), 3u);
  EXPECT_EQ(doc["Shader"]["info"]["name"], "image");

  // Buffers in the order met from the Image pass (a.glsl, then b.glsl), then Image.
  const json &a = passes[0], &b = passes[1], &img = passes[2];
  EXPECT_EQ(a["type"], "buffer");
  EXPECT_EQ(a["name"], "Buffer A");
  EXPECT_EQ(a["outputs"], json::parse(R"([{"id": 257, "channel": 0}])"));
  EXPECT_EQ(b["name"], "Buffer B");
  EXPECT_EQ(b["outputs"], json::parse(R"([{"id": 258, "channel": 0}])"));
  EXPECT_EQ(img["type"], "image");
  EXPECT_EQ(img["outputs"], json::parse(R"([{"id": 37, "channel": 0}])"));

  // Buffer A's "self" is its own id; a buffer's sampler defaults to nearest, never flipped.
  ASSERT_EQ(a["inputs"].size(), 2u);
  EXPECT_EQ(a["inputs"][0], json::parse(R"({"id": 257, "src": "", "ctype": "buffer",
      "channel": 0, "sampler": {"filter": "nearest", "wrap": "repeat", "vflip": "false",
      "srgb": "false", "internal": "byte"}, "published": 1})"));
  EXPECT_EQ(a["inputs"][1]["id"], 258);
  EXPECT_EQ(a["inputs"][1]["sampler"]["wrap"], "clamp");
  EXPECT_TRUE(b["inputs"].empty());

  ASSERT_EQ(img["inputs"].size(), 4u);
  EXPECT_EQ(img["inputs"][0]["id"], 257);
  EXPECT_EQ(img["inputs"][1]["id"], 258);
  EXPECT_EQ(img["inputs"][1]["sampler"]["filter"], "linear");
  EXPECT_EQ(img["inputs"][1]["sampler"]["wrap"], "repeat");
  EXPECT_EQ(img["inputs"][2]["ctype"], "keyboard");
  EXPECT_EQ(img["inputs"][2]["id"], 33);
  EXPECT_EQ(img["inputs"][2]["channel"], 2);
  // A built-in keeps its name; a 2D texture's defaults: mipmap, repeat, flipped.
  EXPECT_EQ(img["inputs"][3], json::parse(R"({"id": 0, "src": "builtin://noise",
      "ctype": "texture", "channel": 3, "sampler": {"filter": "mipmap", "wrap": "repeat",
      "vflip": "true", "srgb": "false", "internal": "byte"}, "published": 1})"));

  // Self-contained code: the defines first, includes inlined, no directive left.
  for (const json& p : passes) {
    const std::string code = p["code"];
    EXPECT_EQ(code.rfind("#define K 2.0\n#define FLAG\n", 0), 0u) << p["name"];
    EXPECT_EQ(code.find("#iChannel"), std::string::npos) << p["name"];
    EXPECT_EQ(code.find("#include"), std::string::npos) << p["name"];
    EXPECT_EQ(code.find("#line"), std::string::npos) << p["name"];
    EXPECT_EQ(code.find("#version"), std::string::npos) << p["name"];
  }
  EXPECT_NE(a["code"].get<std::string>().find("float lib_value()"), std::string::npos);
  EXPECT_NE(img["code"].get<std::string>().find("float lib_value()"), std::string::npos);

  // Warnings: the built-in the site lacks, and Buffers A and B each read with two wraps (the
  // site keeps the last loaded: passes in list order, then channels).
  ASSERT_EQ(out->warnings.size(), 3u);
  EXPECT_NE(out->warnings[0].message.find("Image iChannel3: builtin://noise"), std::string::npos)
      << out->warnings[0].message;
  EXPECT_NE(out->warnings[1].message.find("Buffer A is read with different wraps (Buffer A "
                                          "iChannel0 repeat, Image iChannel0 clamp); on "
                                          "shadertoy.com the last input loaded (Image iChannel0, "
                                          "clamp)"),
            std::string::npos)
      << out->warnings[1].message;
  EXPECT_NE(out->warnings[2].message.find("Buffer B is read with different wraps (Buffer A "
                                          "iChannel1 clamp, Image iChannel1 repeat)"),
            std::string::npos)
      << out->warnings[2].message;
}

// The loader reads the export back to the same passes, channels, samplers and code.
TEST_F(SceneExport, LoadsBackAsTheSameScene) {
  auto scene = multipass(with_defines());
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  auto out = export_shadertoy_json(*scene);
  ASSERT_TRUE(out.ok()) << out.error().format();
  auto back = shadertoy_json_from_string(out->json, (dir_ / "image.json").string());
  ASSERT_TRUE(back.ok()) << back.error().format();
  ASSERT_EQ(back->passes.size(), scene->passes.size());
  EXPECT_TRUE(back->defines.empty());  // they are in the code now
  for (size_t i = 0; i < scene->passes.size(); ++i) {
    const PassDesc &p = scene->passes[i], &q = back->passes[i];
    EXPECT_EQ(q.kind, p.kind);
    EXPECT_EQ(q.source.code, "#define K 2.0\n#define FLAG\n" + p.source.code);
    for (int c = 0; c < kChannelCount; ++c) {
      const ChannelSpec &s = p.channels[c], &t = q.channels[c];
      EXPECT_EQ(t.type, s.type) << i << " " << c;
      const Sampler ss = s.sampler(), ts = t.sampler();
      EXPECT_EQ(ts.filter, ss.filter) << i << " " << c;
      EXPECT_EQ(ts.vflip, ss.vflip) << i << " " << c;
      if (s.type == ChannelType::kBuffer) {
        // .glsl buffers are named by file; the export's are Buffer A, B in that order.
        EXPECT_EQ(back->pass_index(t.source), scene->pass_index(s.source)) << i << " " << c;
      } else if (s.type != ChannelType::kNone) {
        EXPECT_EQ(t.source, s.source) << i << " " << c;
      }
    }
  }
}

// A scene read from an export: Common gets the defines (the site pastes it before every pass),
// Cube A keeps its id and its reader names it, buffer letters are kept (B listed first).
TEST_F(SceneExport, CommonCubeAndBufferLettersOfAnExport) {
  const std::string path = write("in.json", R"({"Shader": {"renderpass": [
    {"type": "common", "name": "Common", "code": "float k() { return K; }\n"},
    {"type": "buffer", "name": "Buffer B", "outputs": [{"id": 258, "channel": 0}],
     "code": "void mainImage(out vec4 c, in vec2 f) { c = vec4(k()); }\n"},
    {"type": "cubemap", "name": "Cube A", "outputs": [{"id": "4dX3Rr", "channel": 0}],
     "code": "void mainCubemap(out vec4 c, in vec2 f, in vec3 o, in vec3 d) { c = vec4(d, 1); }\n"},
    {"type": "image", "name": "Image", "outputs": [{"id": 37, "channel": 0}],
     "inputs": [{"id": "4dX3Rr", "ctype": "cubemap", "channel": 1,
                 "sampler": {"filter": "linear", "wrap": "clamp", "vflip": "false"}},
                {"id": 258, "ctype": "buffer", "channel": 0}],
     "code": "void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel1, vec3(1)) + texture(iChannel0, f); }\n"}
  ]}})");
  SceneOptions options;
  options.defines = {{"K", "0.5"}};
  auto scene = load_shadertoy_json(path, options);
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  auto out = export_shadertoy_json(*scene, {"probe", "a description"});
  ASSERT_TRUE(out.ok()) << out.error().format();
  const json doc = json::parse(out->json);
  const json& passes = doc["Shader"]["renderpass"];
  ASSERT_EQ(passes.size(), 4u);
  EXPECT_EQ(doc["Shader"]["info"]["name"], "probe");
  EXPECT_EQ(doc["Shader"]["info"]["description"], "a description");
  EXPECT_EQ(passes[0]["type"], "common");
  EXPECT_EQ(passes[0]["code"], "#define K 0.5\nfloat k() { return K; }\n");
  EXPECT_EQ(passes[1]["name"], "Buffer B");
  EXPECT_EQ(passes[1]["outputs"][0]["id"], 258);
  EXPECT_EQ(passes[1]["code"].get<std::string>().find("#define"), std::string::npos);
  EXPECT_EQ(passes[2]["type"], "cubemap");
  EXPECT_EQ(passes[2]["outputs"][0]["id"], "4dX3Rr");
  const json& inputs = passes[3]["inputs"];
  ASSERT_EQ(inputs.size(), 2u);
  EXPECT_EQ(inputs[0]["id"], 258);
  EXPECT_EQ(inputs[0]["channel"], 0);
  EXPECT_EQ(inputs[1]["id"], "4dX3Rr");
  EXPECT_EQ(inputs[1]["ctype"], "cubemap");
  EXPECT_EQ(inputs[1]["sampler"]["filter"], "linear");
  EXPECT_TRUE(out->warnings.empty());
}

// An export's input naming a buffer no pass writes (it reads zeros, on the site and in toyrun)
// stays that buffer's input, with a warning.
TEST_F(SceneExport, ABufferNoPassWritesKeepsItsId) {
  const std::string path = write("in.json", R"({"Shader": {"renderpass": [
    {"type": "image", "name": "Image", "outputs": [{"id": 37, "channel": 0}],
     "inputs": [{"id": 259, "ctype": "buffer", "channel": 2}],
     "code": "void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel2, f); }\n"}
  ]}})");
  auto scene = load_shadertoy_json(path);
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  auto out = export_shadertoy_json(*scene);
  ASSERT_TRUE(out.ok()) << out.error().format();
  const json input = json::parse(out->json)["Shader"]["renderpass"][0]["inputs"][0];
  EXPECT_EQ(input["id"], 259);
  EXPECT_EQ(input["ctype"], "buffer");
  EXPECT_EQ(input["channel"], 2);
  ASSERT_EQ(out->warnings.size(), 1u);
  EXPECT_NE(out->warnings[0].message.find("Image iChannel2: reads Buffer C, which no pass writes"),
            std::string::npos)
      << out->warnings[0].message;
}

TEST_F(SceneExport, AFileTextureIsNamedRelativeToTheShaderAndWarned) {
  const std::string image = write("image.glsl",
                                  "#iChannel0 \"file://tex/wood.png\"\n"
                                  "#iChannel0::VFlip \"false\"\n"
                                  "void mainImage(out vec4 c, in vec2 f) {\n"
                                  "  c = texture(iChannel0, f / iResolution.xy);\n"
                                  "}\n");
  auto scene = load_scene(image);
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  auto out = export_shadertoy_json(*scene);
  ASSERT_TRUE(out.ok()) << out.error().format();
  const json input = json::parse(out->json)["Shader"]["renderpass"][0]["inputs"][0];
  EXPECT_EQ(input["src"], "tex/wood.png");
  EXPECT_EQ(input["ctype"], "texture");
  EXPECT_EQ(input["sampler"]["vflip"], "false");
  ASSERT_EQ(out->warnings.size(), 1u);
  EXPECT_NE(out->warnings[0].message.find("Image iChannel0: the file tex/wood.png is not one of "
                                          "shadertoy.com's media"),
            std::string::npos)
      << out->warnings[0].message;
}

TEST_F(SceneExport, WhatTheSiteCannotExpressIsAnErrorNamingIt) {
  auto scene = multipass(with_defines());
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  struct Case {
    void (*change)(Scene&);
    const char* names;
  };
  const Case cases[] = {
      {[](Scene& s) { s.webgl.zero_init = false; }, "WebglOptions.zero_init"},
      {[](Scene& s) { s.webgl.precision = PrecisionMode::kDriver; }, "precision driver"},
      {[](Scene& s) { s.no_unroll = true; }, "no_unroll"},
      {[](Scene& s) { s.perturb = 1e-6; }, "perturb"},
  };
  for (const Case& c : cases) {
    Scene changed = *scene;
    c.change(changed);
    auto out = export_shadertoy_json(changed);
    ASSERT_FALSE(out.ok()) << c.names;
    EXPECT_EQ(out.error().kind, ErrorKind::kUsage);
    EXPECT_NE(out.error().message.find(c.names), std::string::npos) << out.error().message;
  }
}

// The exported code goes through glslang after the site's prelude; an error points at the
// original file and line, past the define lines.
TEST_F(SceneExport, CodeTheSiteWouldRejectIsACompileError) {
  const std::string image = write("bad.glsl",
                                  "void mainImage(out vec4 c, in vec2 f) {\n"
                                  "  c = vec4(f.xyz, 1.0);\n"
                                  "}\n");
  auto scene = load_scene(image, with_defines());
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  auto out = export_shadertoy_json(*scene);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().kind, ErrorKind::kCompile);
  ASSERT_FALSE(out.error().diagnostics.empty());
  EXPECT_EQ(out.error().diagnostics[0].file, image);
  EXPECT_EQ(out.error().diagnostics[0].line, 2);

  // `#version` in the code: the site's prelude starts with its own.
  const std::string versioned = write("versioned.glsl",
                                      "#version 300 es\n"
                                      "void mainImage(out vec4 c, in vec2 f) { c = vec4(1); }\n");
  auto scene2 = load_scene(versioned);
  ASSERT_TRUE(scene2.ok()) << scene2.error().format();
  auto out2 = export_shadertoy_json(*scene2);
  ASSERT_FALSE(out2.ok());
  EXPECT_EQ(out2.error().kind, ErrorKind::kCompile);
}

}  // namespace
}  // namespace toyrun
