// The site's preset table and find_medium: an export's medium by its own path, its hash name or
// the preset's name in any common spelling, the size check of a file found by name, what is
// tried when nothing is found, and the export loader's use of it (missing_media).
#include "toyrun/media_lookup.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "toyrun/image_io.hpp"
#include "toyrun/media_presets.hpp"
#include "toyrun/scene.hpp"

namespace toyrun {
namespace {

namespace fs = std::filesystem;

constexpr const char* kAbstract1 =
    "52d2a8f514c4fd2d9866587f4d7b2a5bfa1a11a0e772077d7682deb8b3b517e5.jpg";
constexpr const char* kBasilica =
    "488bd40303a2e2b9a71987e48c66ef41f5e937174bf316d3ed0e86410784b919.jpg";
constexpr const char* kGreyNoise3D =
    "27012b4eadd0c3ce12498b867058e4f717ce79e10a99568cca461682d84a4b04.bin";

TEST(MediaPresets, EveryPresetHasAUniqueIdAndHash) {
  std::set<std::string_view> ids, hashes, names;
  for (const MediaPreset& p : media_presets()) {
    EXPECT_FALSE(p.name.empty());
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    if (!p.id.empty()) {
      EXPECT_EQ(p.id.size(), 6u) << p.name;
      EXPECT_TRUE(ids.insert(p.id).second) << p.id;
    }
    if (p.file.empty()) continue;
    const std::string_view hash = p.hash();
    EXPECT_EQ(hash.size(), 64u) << p.name;
    for (const char c : hash) EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(c))) << p.name;
    EXPECT_TRUE(hashes.insert(hash).second) << p.name;
    EXPECT_FALSE(p.extension().empty()) << p.name;
    if (p.kind == MediaKind::kVolume) {
      EXPECT_GT(p.depth, 0) << p.name;
    }
  }
  EXPECT_GE(ids.size(), 30u);
}

TEST(MediaPresets, FoundByIdOrByTheHashOfItsPath) {
  const MediaPreset* a = find_media_preset("XdX3Rn", "");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->name, "Abstract1");
  EXPECT_EQ(a->file, kAbstract1);
  EXPECT_EQ(a->width, 1024);
  EXPECT_EQ(a->height, 1024);
  EXPECT_EQ(a->kind, MediaKind::kTexture);
  EXPECT_EQ(find_media_preset("", std::string("/media/a/") + kAbstract1), a);
  // A cube map's face 3 names the same preset; an unknown id falls back to the path's hash.
  const MediaPreset* b = find_media_preset(
      "", "/media/a/488bd40303a2e2b9a71987e48c66ef41f5e937174bf316d3ed0e86410784b919_3.jpg");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->name, "Basilica");
  EXPECT_EQ(find_media_preset("nope", std::string("/media/a/") + kBasilica), b);
  EXPECT_EQ(find_media_preset("4sfGRr", "")->kind, MediaKind::kVolume);
  EXPECT_EQ(find_media_preset("", "/media/a/abc.png"), nullptr);
  EXPECT_EQ(find_media_preset("", ""), nullptr);
  // The site's own sampler for a preset that asks for one (Nyancat: nearest, clamp).
  const MediaPreset* nyan = find_media_preset("Xsf3Rn", "");
  ASSERT_TRUE(nyan->sampler.known);
  EXPECT_EQ(nyan->sampler.filter, Filter::kNearest);
  EXPECT_EQ(nyan->sampler.wrap, Wrap::kClamp);
}

class MediaLookup : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("toyrun_media_lookup_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "export");
    fs::create_directories(dir_ / "mirror");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string at(const std::string& rel) const { return (dir_ / rel).string(); }

  // A PNG of w x h (under any name: the size check reads the header, not the extension).
  void png(const std::string& rel, int w, int h) const {
    fs::create_directories((dir_ / rel).parent_path());
    ASSERT_TRUE(write_image(at(rel) + ".tmp.png", Image::make(w, h, PixelFormat::kRGBA8)).ok());
    fs::rename(at(rel) + ".tmp.png", at(rel));
  }

  // The site's volume format: "BIN\0", then width, height, depth, channels (LE 32-bit), bytes.
  void volume(const std::string& rel, uint32_t w, uint32_t h, uint32_t d) const {
    std::ofstream out(at(rel), std::ios::binary);
    out.write("BIN", 4);
    for (uint32_t v : {w, h, d, 1u}) {
      const char b[4] = {static_cast<char>(v), static_cast<char>(v >> 8),
                         static_cast<char>(v >> 16), static_cast<char>(v >> 24)};
      out.write(b, 4);
    }
    out << std::string(static_cast<size_t>(w) * h * d, '\x80');
  }

  MediaQuery query(const std::string& src, const std::string& id = "",
                   MediaKind kind = MediaKind::kTexture) const {
    return {src, id, kind, at("export"), {at("mirror")}};
  }

  fs::path dir_;
};

TEST_F(MediaLookup, TheExportsOwnPathThenItsHashNameBesideTheJsonOrInAMediaFolder) {
  const std::string src = std::string("/media/a/") + kAbstract1;
  png(std::string("mirror/") + kAbstract1, 4, 4);  // wrong size: not checked for a hash name
  auto by_hash = find_medium(query(src, "XdX3Rn"));
  ASSERT_TRUE(by_hash.ok()) << by_hash.error().message;
  EXPECT_EQ(by_hash->path, at("mirror/") + kAbstract1);
  EXPECT_EQ(by_hash->found_by, "its hash name");
  png(std::string("export/media/a/") + kAbstract1, 1024, 1024);
  auto own = find_medium(query(src, "XdX3Rn"));
  ASSERT_TRUE(own.ok());
  EXPECT_EQ(own->path, at("export/media/a/") + kAbstract1);
  EXPECT_EQ(own->found_by, "the export's path");
  EXPECT_EQ(own->preset_label(), "Abstract1, XdX3Rn");
}

TEST_F(MediaLookup, ThePresetsNameInAnyCommonSpelling) {
  const std::string src = std::string("/media/a/") + kAbstract1;
  for (const char* name : {"Abstract1.jpeg", "abstract1.JPG", "Abstract_1.png", "ABSTRACT-1.jpg"}) {
    png(std::string("mirror/") + name, 1024, 1024);
    auto found = find_medium(query(src, "XdX3Rn"));
    ASSERT_TRUE(found.ok()) << name << ": " << found.error().message;
    EXPECT_EQ(found->path, at("mirror/") + name);
    EXPECT_EQ(found->found_by, "the preset's name");
    fs::remove(at(std::string("mirror/") + name));
  }
  // Only files of the preset's type count: a .bin named Abstract1 is no texture.
  volume("mirror/Abstract1.bin", 2, 2, 2);
  EXPECT_FALSE(find_medium(query(src, "XdX3Rn"))->found());
  // The id alone (no src) is enough.
  png("mirror/Abstract1.jpeg", 1024, 1024);
  auto by_id = find_medium(query("", "XdX3Rn"));
  ASSERT_TRUE(by_id.ok());
  EXPECT_EQ(by_id->path, at("mirror/Abstract1.jpeg"));
}

TEST_F(MediaLookup, CubeMapsAlsoInACubemapsFolderAndUnderTheirOtherName) {
  const std::string src = std::string("/media/a/") + kBasilica;
  png("mirror/cubemaps/Basilica.jpeg", 256, 256);
  auto found = find_medium(query(src, "XdX3zn", MediaKind::kCubeMap));
  ASSERT_TRUE(found.ok()) << found.error().message;
  EXPECT_EQ(found->path, at("mirror/cubemaps/Basilica.jpeg"));
  fs::remove(at("mirror/cubemaps/Basilica.jpeg"));
  png("mirror/st_peters_basilica.png", 256, 256);
  auto alias = find_medium(query(src, "XdX3zn", MediaKind::kCubeMap));
  ASSERT_TRUE(alias.ok());
  EXPECT_EQ(alias->path, at("mirror/st_peters_basilica.png"));
  // A preset of another type than the input's is not looked for by name.
  EXPECT_FALSE(find_medium(query(src, "XdX3zn", MediaKind::kTexture))->found());
}

TEST_F(MediaLookup, AFileFoundByNameMustHaveThePresetsSize) {
  const std::string src = std::string("/media/a/") + kAbstract1;
  png("mirror/Abstract1.jpeg", 512, 512);
  auto wrong = find_medium(query(src, "XdX3Rn"));
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().kind, ErrorKind::kInput);
  EXPECT_EQ(wrong.error().message,
            "media input '" + src + "': " + at("mirror/Abstract1.jpeg") +
                ", found by the preset's name (Abstract1, XdX3Rn), is 512x512; the preset is "
                "1024x1024");
  const std::string vsrc = std::string("/media/a/") + kGreyNoise3D;
  volume("mirror/GreyNoise3D.bin", 32, 32, 16);
  auto flat = find_medium(query(vsrc, "4sfGRr", MediaKind::kVolume));
  ASSERT_FALSE(flat.ok());
  EXPECT_EQ(flat.error().message,
            "media input '" + vsrc + "': " + at("mirror/GreyNoise3D.bin") +
                ", found by the preset's name (GreyNoise3D, 4sfGRr), is 32x32x16; the preset is "
                "32x32x32");
  volume("mirror/GreyNoise3D.bin", 32, 32, 32);
  auto right = find_medium(query(vsrc, "4sfGRr", MediaKind::kVolume));
  ASSERT_TRUE(right.ok()) << right.error().message;
  EXPECT_EQ(right->path, at("mirror/GreyNoise3D.bin"));
}

TEST_F(MediaLookup, NothingFoundSaysEveryNameTried) {
  const std::string src = std::string("/media/a/") + kAbstract1;
  auto none = find_medium(query(src, "XdX3Rn"));
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->found());
  EXPECT_EQ(none->tried(), std::string("media/a/") + kAbstract1 + ", " + kAbstract1 +
                               " and Abstract1.{jpeg,jpg,png} (any case; _, - and spaces "
                               "ignored) in " +
                               at("export") + " and " + at("mirror"));
  auto cube = find_medium(query(std::string("/media/a/") + kBasilica, "", MediaKind::kCubeMap));
  EXPECT_EQ(cube->tried(), std::string("media/a/") + kBasilica + ", " + kBasilica +
                               ", Basilica.{jpeg,jpg,png}, StPetersBasilica.{jpeg,jpg,png}, "
                               "cubemaps/Basilica.{jpeg,jpg,png} and "
                               "cubemaps/StPetersBasilica.{jpeg,jpg,png} (any case; _, - and "
                               "spaces ignored) in " +
                               at("export") + " and " + at("mirror"));
  auto unknown = find_medium(query("/media/a/abc.png"));
  EXPECT_EQ(unknown->tried(),
            "media/a/abc.png and abc.png in " + at("export") + " and " + at("mirror"));
}

TEST_F(MediaLookup, AFileFoundIsConfinedToTheFolders) {
  png("outside/Abstract1.jpeg", 1024, 1024);
  fs::create_symlink(at("outside/Abstract1.jpeg"), at("mirror/Abstract1.jpeg"));
  auto linked = find_medium(query(std::string("/media/a/") + kAbstract1, "XdX3Rn"));
  ASSERT_FALSE(linked.ok());
  EXPECT_EQ(linked.error().kind, ErrorKind::kInput);
  EXPECT_NE(linked.error().message.find("is outside"), std::string::npos) << linked.error().message;
}

TEST(MissingMedia, ParsesErrorOrBlack) {
  EXPECT_EQ(*parse_missing_media("error"), MissingMedia::kError);
  EXPECT_EQ(*parse_missing_media("black"), MissingMedia::kBlack);
  auto bad = parse_missing_media("grey");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind, ErrorKind::kUsage);
  EXPECT_EQ(bad.error().message, "'grey': expected error or black");
}

// The export loader: a medium by preset name from a media folder, one found nowhere (an error,
// or with missing_media black an empty channel of the input's type and a warning), and the
// loader's pass warnings in Scene::warnings (they were dropped before).
class ExportMedia : public MediaLookup {
 protected:
  Result<Scene> load(const std::string& inputs, MissingMedia missing = MissingMedia::kError) {
    path_ = at("export/x.json");
    std::ofstream(path_) << R"({"Shader": {"renderpass": [{"type": "image", "name": "Image", )"
                         << R"("code": "void mainImage(out vec4 c, in vec2 f) { c = vec4(0); }", )"
                         << R"("inputs": [)" << inputs << R"(], "outputs": []}]}})";
    SceneOptions options;
    options.media_dirs = {at("mirror")};
    options.missing_media = missing;
    return load_shadertoy_json(path_, options);
  }
  std::string path_;
};

std::string media_input(int channel, const char* type, const char* id, const char* file) {
  return std::string(R"({"channel": )") + std::to_string(channel) + R"(, "type": ")" + type +
         R"(", "id": ")" + id + R"(", "filepath": "/media/a/)" + file + R"("})";
}

TEST_F(ExportMedia, APresetFromAMediaFolderByName) {
  png("mirror/Abstract1.jpeg", 1024, 1024);
  png("mirror/cubemaps/Basilica.jpeg", 256, 256);
  auto scene = load(media_input(0, "texture", "XdX3Rn", kAbstract1) + "," +
                    media_input(1, "cubemap", "XdX3zn", kBasilica));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const PassDesc& image = scene->passes.back();
  EXPECT_EQ(image.channels[0].type, ChannelType::kTexture2D);
  EXPECT_EQ(image.channels[0].source, at("mirror/Abstract1.jpeg"));
  EXPECT_EQ(image.channels[1].type, ChannelType::kCubeMap);
  EXPECT_EQ(image.channels[1].source, at("mirror/cubemaps/Basilica{}.jpeg"));
  ASSERT_EQ(scene->inputs.size(), 2u);
  EXPECT_EQ(scene->inputs[0].preset, "Abstract1, XdX3Rn");
  EXPECT_EQ(scene->inputs[0].found_by, "the preset's name");
  EXPECT_EQ(scene->inputs[1].path, at("mirror/cubemaps/Basilica.jpeg"));
}

TEST_F(ExportMedia, AMissingMediumIsAnErrorNamingPassChannelAndNamesTried) {
  auto scene = load(media_input(2, "texture", "XdX3Rn", kAbstract1));
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().kind, ErrorKind::kInput);
  EXPECT_EQ(scene.error().message,
            path_ + ": " + path_ + "#Image iChannel2: media input '/media/a/" + kAbstract1 +
                "' (Abstract1, XdX3Rn) not found; tried media/a/" + kAbstract1 + ", " + kAbstract1 +
                " and Abstract1.{jpeg,jpg,png} (any case; _, - and spaces ignored) in " +
                at("export") + " and " + at("mirror") +
                "; point SceneOptions.media_dirs at a folder holding it, or set SceneOptions.missing_media to black");
}

TEST_F(ExportMedia, MissingMediaBlackIsAnEmptyChannelOfTheInputsTypeAndAWarning) {
  auto scene = load(media_input(0, "texture", "XdX3Rn", kAbstract1) + "," +
                        media_input(1, "cubemap", "XdX3zn", kBasilica),
                    MissingMedia::kBlack);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const PassDesc& image = scene->passes.back();
  EXPECT_EQ(image.channels[0].type, ChannelType::kNone);
  EXPECT_EQ(image.channels[1].type, ChannelType::kCubeMap);  // the shader samples a samplerCube
  EXPECT_EQ(image.channels[1].source, "builtin://empty-cube");
  ASSERT_EQ(scene->warnings.size(), 2u);
  EXPECT_EQ(scene->warnings[0].message,
            path_ + "#Image iChannel0: media input '/media/a/" + kAbstract1 +
                "' (Abstract1, XdX3Rn) not found (tried media/a/" + kAbstract1 + ", " + kAbstract1 +
                " and Abstract1.{jpeg,jpg,png} (any case; _, - and spaces ignored) in " +
                at("export") + " and " + at("mirror") +
                "); the channel is empty (black), as on shadertoy.com while a medium loads "
                "(SceneOptions.missing_media black)");
  EXPECT_TRUE(scene->inputs[0].missing);
  EXPECT_TRUE(scene->inputs[1].missing);
}

TEST_F(ExportMedia, ThePassesWarningsReachTheScene) {
  auto scene = load(R"({"channel": 0, "type": "hologram", "id": "x", "filepath": "/media/a/v.hg"},
                       {"channel": 1, "type": "keyboard", "sampler": {"filter": "fuzzy"}})");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->warnings.size(), 2u);
  EXPECT_EQ(scene->warnings[0].message,
            path_ + "#Image iChannel0: 'hologram' inputs are not supported; the channel is empty");
  EXPECT_EQ(scene->warnings[1].message,
            path_ +
                "#Image iChannel1: sampler filter 'fuzzy' is not nearest, linear or mipmap; the "
                "default is used");
  ASSERT_EQ(scene->inputs.size(), 2u);
  EXPECT_FALSE(scene->inputs[0].supported);
  EXPECT_EQ(scene->inputs[1].source, "keyboard");
}

}  // namespace
}  // namespace toyrun
