#include "toyrun/source.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "toyrun/input_file.hpp"

namespace toyrun {
namespace {

const std::string kDir = std::string(TOYRUN_TEST_DATA_DIR) + "/source";

// The expanded line `n` (1-based) of `code`.
std::string line_of(const std::string& code, int n) {
  size_t start = 0;
  for (int i = 1; i < n; ++i) start = code.find('\n', start) + 1;
  return code.substr(start, code.find('\n', start) - start);
}

void expect_loc(const LoadedSource& s, int line, const std::string& file, int source_line) {
  const SourceLocation* loc = s.line_map.lookup(line);
  ASSERT_NE(loc, nullptr) << "line " << line;
  EXPECT_EQ(loc->file, file) << "line " << line;
  EXPECT_EQ(loc->line, source_line) << "line " << line;
}

Result<LoadedSource> from_text(const std::string& text, const LoadOptions& options = {}) {
  return load_source_from_string(text, "shaders/toy.glsl", options);
}

// The directive syntax apart from confinement (confine_test.cpp tests that).
LoadOptions unconfined() {
  LoadOptions o;
  o.confine = false;
  return o;
}

const Diagnostic& first_diag(const Result<LoadedSource>& r) {
  static const Diagnostic kNone{};
  if (r.ok() || r.error().diagnostics.empty()) return kNone;
  return r.error().diagnostics.front();
}

TEST(SourceLineMap, LookupAndAppend) {
  LineMap a;
  a.push({"a.glsl", 1});
  a.push({"a.glsl", 2});
  LineMap b;
  b.push({"b.glsl", 7});
  a.append(b);
  EXPECT_EQ(a.size(), 3);
  EXPECT_EQ(a.lookup(0), nullptr);
  EXPECT_EQ(a.lookup(4), nullptr);
  ASSERT_NE(a.lookup(3), nullptr);
  EXPECT_EQ(a.lookup(3)->file, "b.glsl");
  EXPECT_EQ(a.lookup(3)->line, 7);
  EXPECT_EQ(a.lookup(1)->line, 1);
}

TEST(SourceInclude, NestedIncludesAreSplicedWithTheirOwnLines) {
  const std::string main = kDir + "/main.glsl";
  const std::string a = kDir + "/lib/a.glsl";
  const std::string b = kDir + "/lib/b.glsl";
  Result<LoadedSource> r = load_source(main);
  ASSERT_TRUE(r.ok()) << r.error().format();
  const LoadedSource& s = *r;
  // main: comment, include a, after_a, 2 directives, mainImage; a: a1, include b, a3;
  // b: b1, a directive. Includes vanish, directives become blank lines.
  ASSERT_EQ(s.line_map.size(), 9);
  EXPECT_EQ(line_of(s.code, 1), "// main");
  EXPECT_EQ(line_of(s.code, 2), "float a1;");
  EXPECT_EQ(line_of(s.code, 3), "float b1;");
  EXPECT_EQ(line_of(s.code, 4), "");
  EXPECT_EQ(line_of(s.code, 5), "float a3;");
  EXPECT_EQ(line_of(s.code, 6), "float after_a;");
  EXPECT_EQ(line_of(s.code, 7), "");
  EXPECT_EQ(line_of(s.code, 8), "");
  EXPECT_EQ(line_of(s.code, 9), "void mainImage(out vec4 c, in vec2 f) { c = vec4(0); }");
  expect_loc(s, 1, main, 1);
  expect_loc(s, 2, a, 1);
  expect_loc(s, 3, b, 1);
  expect_loc(s, 4, b, 2);
  expect_loc(s, 5, a, 3);
  expect_loc(s, 6, main, 3);
  expect_loc(s, 7, main, 4);
  expect_loc(s, 8, main, 5);
  expect_loc(s, 9, main, 6);
  EXPECT_EQ(s.files, (std::vector<std::string>{main, a, b}));
  EXPECT_EQ(s.code.back(), '\n');
}

TEST(SourceInclude, DirectivesInIncludedFilesResolveAgainstThatFile) {
  Result<LoadedSource> r = load_source(kDir + "/main.glsl");
  ASSERT_TRUE(r.ok()) << r.error().format();
  const ChannelSpec& c0 = r->channels[0];
  EXPECT_EQ(c0.type, ChannelType::kTexture2D);
  EXPECT_EQ(c0.source, kDir + "/tex/stone.png");
  EXPECT_EQ(c0.filter, Filter::kNearest);
  EXPECT_EQ(c0.origin, kDir + "/main.glsl:4");
  // lib/b.glsl line 2 names "../cube/sky_{}.png": the "{}" makes it a cube map.
  const ChannelSpec& c1 = r->channels[1];
  EXPECT_EQ(c1.type, ChannelType::kCubeMap);
  EXPECT_EQ(c1.source, kDir + "/cube/sky_{}.png");
  EXPECT_EQ(c1.origin, kDir + "/lib/b.glsl:2");
  EXPECT_TRUE(r->channels[2].empty());
  EXPECT_TRUE(r->warnings.empty());
}

TEST(SourceInclude, SameFileTwiceIsNotACycle) {
  Result<LoadedSource> r = load_source(kDir + "/diamond.glsl");
  ASSERT_TRUE(r.ok()) << r.error().format();
  ASSERT_EQ(r->line_map.size(), 3);
  EXPECT_EQ(r->code, "float leaf;\nfloat mid;\nfloat leaf;\n");
  expect_loc(*r, 1, kDir + "/lib/leaf.glsl", 1);
  expect_loc(*r, 2, kDir + "/diamond.glsl", 2);
  // "lib/../lib/leaf.glsl" is normalised to the same name, so the file is listed once.
  expect_loc(*r, 3, kDir + "/lib/leaf.glsl", 1);
  EXPECT_EQ(r->files.size(), 2u);
}

TEST(SourceInclude, CycleNamesTheIncludeAndTheChain) {
  Result<LoadedSource> r = load_source(kDir + "/cycle_a.glsl");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kInput);
  const Diagnostic& d = first_diag(r);
  EXPECT_EQ(d.file, kDir + "/cycle_b.glsl");
  EXPECT_EQ(d.line, 3);
  const std::string chain =
      kDir + "/cycle_a.glsl -> " + kDir + "/cycle_b.glsl -> " + kDir + "/cycle_a.glsl";
  EXPECT_NE(d.message.find(chain), std::string::npos) << d.message;
  EXPECT_NE(r.error().message.find("cycle"), std::string::npos);
}

TEST(SourceInclude, SelfIncludeFromStringIsACycle) {
  Result<LoadedSource> r = load_source_from_string("#include \"toy.glsl\"\n", "v/toy.glsl");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(first_diag(r).message.find("v/toy.glsl -> v/toy.glsl"), std::string::npos);
  EXPECT_EQ(first_diag(r).line, 1);
}

TEST(SourceInclude, MissingIncludeNamesFileLineAndColumn) {
  Result<LoadedSource> r = load_source(kDir + "/missing.glsl");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kInput);
  const Diagnostic& d = first_diag(r);
  EXPECT_EQ(d.file, kDir + "/missing.glsl");
  EXPECT_EQ(d.line, 2);
  EXPECT_EQ(d.column, 12);  // `  #include "` : the quote is the 12th character
  EXPECT_NE(d.message.find("nope.glsl"), std::string::npos);
}

TEST(SourceInclude, MissingMainFileIsAnInputError) {
  Result<LoadedSource> r = load_source(kDir + "/does_not_exist.glsl");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kInput);
  EXPECT_NE(r.error().message.find("does_not_exist.glsl"), std::string::npos);
}

TEST(SourceInclude, DepthLimit) {
  const std::string text = "#include \"lib/leaf.glsl\"\n";
  LoadOptions depth;
  depth.max_include_depth = 0;
  EXPECT_FALSE(load_source_from_string(text, kDir + "/x.glsl", depth).ok());
  depth.max_include_depth = 1;
  EXPECT_TRUE(load_source_from_string(text, kDir + "/x.glsl", depth).ok());
}

TEST(SourceInclude, UnquotedIncludeIsAnError) {
  Result<LoadedSource> r = from_text("float a;\n#include <lib.glsl>\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(first_diag(r).line, 2);
  EXPECT_EQ(first_diag(r).column, 10);
}

TEST(SourceText, CrlfAndLoneCrAreLineBreaks) {
  Result<LoadedSource> r = from_text("a;\r\nb;\r\n\r\nc;\rd;");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->code, "a;\nb;\n\nc;\nd;\n");
  EXPECT_EQ(r->line_map.size(), 5);
  expect_loc(*r, 5, "shaders/toy.glsl", 5);
}

TEST(SourceText, CrlfFileWithIncludeAndDirective) {
  Result<LoadedSource> r = load_source(kDir + "/crlf.glsl");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->code, "float c1;\nfloat leaf;\n\nfloat c4;\n");
  expect_loc(*r, 2, kDir + "/lib/leaf.glsl", 1);
  expect_loc(*r, 4, kDir + "/crlf.glsl", 4);
  EXPECT_EQ(r->channels[2].source, "builtin://checker");  // no '\r' kept in the value
  EXPECT_EQ(r->channels[2].type, ChannelType::kTexture2D);
}

TEST(SourceText, CodeAlwaysEndsWithNewline) {
  Result<LoadedSource> r = from_text("void f() {}");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->code, "void f() {}\n");
  Result<LoadedSource> empty = from_text("");
  ASSERT_TRUE(empty.ok());
  EXPECT_EQ(empty->code, "\n");
  EXPECT_EQ(empty->line_map.size(), 1);
  EXPECT_TRUE(empty->files.empty());  // the virtual file was not read
}

TEST(SourceDirective, SourceForms) {
  Result<LoadedSource> r = from_text(
      "#iChannel0 \"file://tex.png\"\n"
      "  #iChannel1 \"../up/t.jpg\"  // comment\n"
      "#iChannel2 \"builtin://sky\"\n"
      "#iChannel3 \"file:///abs/cube_{}.png\"\n",
      unconfined());
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->code, "\n\n\n\n");
  EXPECT_EQ(r->line_map.size(), 4);
  EXPECT_EQ(r->channels[0].source, "shaders/tex.png");
  EXPECT_EQ(r->channels[0].type, ChannelType::kTexture2D);
  EXPECT_EQ(r->channels[0].origin, "shaders/toy.glsl:1");
  EXPECT_EQ(r->channels[1].source, "up/t.jpg");
  EXPECT_EQ(r->channels[2].source, "builtin://sky");
  EXPECT_EQ(r->channels[2].type, ChannelType::kCubeMap);
  EXPECT_EQ(r->channels[3].source, "/abs/cube_{}.png");
  EXPECT_EQ(r->channels[3].type, ChannelType::kCubeMap);
}

TEST(SourceDirective, KeyboardNoiseAndFolder) {
  Result<LoadedSource> r = load_source_from_string(
      "#iChannel0 \"Keyboard\"\n#iChannel1 \"builtin://noise\"\n#iChannel2 \"lib\"\n",
      kDir + "/virtual.glsl");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->channels[0].type, ChannelType::kKeyboard);
  EXPECT_EQ(r->channels[1].type, ChannelType::kTexture2D);
  EXPECT_EQ(r->channels[2].type, ChannelType::kCubeMap);  // a folder of faces
  EXPECT_EQ(r->channels[2].source, kDir + "/lib");
}

TEST(SourceDirective, BinFilesAreVolumes) {
  Result<LoadedSource> r = from_text(
      "#iChannel0 \"GreyNoise3D.bin\"\n#iChannel1 \"noise.dat\"\n#iChannel1::Type \"Volume\"\n"
      "#iChannel2 \"n.BIN\"\n#iChannel2::Type \"2D\"\n");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->channels[0].type, ChannelType::kVolume);
  EXPECT_EQ(r->channels[1].type, ChannelType::kVolume);
  EXPECT_EQ(r->channels[2].type, ChannelType::kTexture2D);  // explicit beats ".bin"
}

TEST(SourceDirective, TypeOption) {
  Result<LoadedSource> r = from_text(
      "#iChannel0 \"sky.png\"\n#iChannel0::Type \"CubeMap\"\n"
      "#iChannel1::type \"2D\"\n#iChannel1 \"a_{}.png\"\n"
      "#iChannel2 \"b.png\"\n#iChannel2::Type \"texture\"\n");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->channels[0].type, ChannelType::kCubeMap);
  EXPECT_EQ(r->channels[1].type, ChannelType::kTexture2D);  // explicit beats "{}"
  EXPECT_EQ(r->channels[2].type, ChannelType::kTexture2D);
}

TEST(SourceDirective, TypeThatDoesNotFitABuiltinIsAnError) {
  Result<LoadedSource> r =
      from_text("#iChannel0 \"builtin://noise\"\n#iChannel0::Type \"CubeMap\"\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(first_diag(r).line, 2);
}

TEST(SourceDirective, Filters) {
  Result<LoadedSource> r = from_text(
      "#iChannel0 \"a.png\"\n#iChannel0::MinFilter \"LinearMipMapNearest\"\n"
      "#iChannel0::MagFilter \"Nearest\"\n"
      "#iChannel1 \"a.png\"\n#iChannel1::MinFilter \"nearest\"\n#iChannel1::MagFilter \"LINEAR\"\n"
      "#iChannel2 \"a.png\"\n#iChannel2::MinFilter \"Linear\"\n"
      "#iChannel3 \"a.png\"\n#iChannel3::MagFilter \"Nearest\"\n");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->channels[0].filter, Filter::kMipmap);  // MinFilter decides mipmapping
  EXPECT_EQ(r->channels[1].filter, Filter::kLinear);  // MagFilter wins nearest vs linear
  EXPECT_EQ(r->channels[2].filter, Filter::kLinear);
  EXPECT_EQ(r->channels[3].filter, Filter::kNearest);
  Result<LoadedSource> mag_linear =
      from_text("#iChannel0 \"a.png\"\n#iChannel0::MagFilter \"Linear\"\n");
  ASSERT_TRUE(mag_linear.ok());
  EXPECT_FALSE(mag_linear->channels[0].filter.has_value());  // the default (mipmap) stays
}

TEST(SourceDirective, WrapAndVFlip) {
  Result<LoadedSource> r = from_text(
      "#iChannel0 \"a.png\"\n#iChannel0::WrapMode \"Repeat\"\n#iChannel0::VFlip \"false\"\n"
      "#iChannel1 \"a.png\"\n#iChannel1::WrapMode \"clamp\"\n#iChannel1::VFlip \"TRUE\"\n"
      "#iChannel2 \"a.png\"\n#iChannel2::WrapMode \"ClampToEdge\"\n");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->channels[0].wrap, Wrap::kRepeat);
  EXPECT_EQ(r->channels[0].vflip, false);
  EXPECT_EQ(r->channels[1].wrap, Wrap::kClamp);
  EXPECT_EQ(r->channels[1].vflip, true);
  EXPECT_EQ(r->channels[2].wrap, Wrap::kClamp);
  EXPECT_FALSE(r->channels[2].vflip.has_value());
}

TEST(SourceDirective, BadValuesNameFileLineAndColumn) {
  struct Case {
    std::string text;
    int line;
    int column;
    std::string word;  // expected in the message
  };
  const std::vector<Case> cases = {
      {"float a;\n#iChannel0::WrapMode \"MirroredRepeat\"\n", 2, 22, "unsupported"},
      {"#iChannel1::MinFilter \"cubic\"\n", 1, 23, "cubic"},
      {"#iChannel1::MagFilter \"NearestMipMapNearest\"\n", 1, 23, "Nearest or Linear"},
      {"#iChannel2::VFlip \"maybe\"\n", 1, 19, "maybe"},
      {"#iChannel3::Type \"hologram\"\n", 1, 18, "hologram"},
      {"#iChannel0 \"builtin://nope\"\n", 1, 12, "builtin://sky"},
      {"#iChannel4 \"a.png\"\n", 1, 10, "iChannel0-3"},
      {"#iChannel0 \"a.png\" extra\n", 1, 20, "unexpected"},
      {"#iChannel0 \"a.png\n", 1, 12, "closing"},
      {"#iChannel0\n", 1, 11, "missing value"},
  };
  for (const Case& c : cases) {
    Result<LoadedSource> r = from_text(c.text);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_EQ(r.error().kind, ErrorKind::kInput) << c.text;
    const Diagnostic& d = first_diag(r);
    EXPECT_EQ(d.file, "shaders/toy.glsl") << c.text;
    EXPECT_EQ(d.line, c.line) << c.text;
    EXPECT_EQ(d.column, c.column) << c.text;
    EXPECT_NE(d.message.find(c.word), std::string::npos) << c.text << " -> " << d.message;
  }
}

TEST(SourceDirective, UnknownOptionWarnsAndIsBlanked) {
  Result<LoadedSource> r = from_text("#iChannel0 \"a.png\"\nfloat a;\n#iChannel0::Srgb \"true\"\n");
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->code, "\nfloat a;\n\n");
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_EQ(r->warnings[0].severity, Severity::kWarning);
  EXPECT_EQ(r->warnings[0].file, "shaders/toy.glsl");
  EXPECT_EQ(r->warnings[0].line, 3);
  EXPECT_EQ(r->warnings[0].column, 13);  // the option name after "#iChannel0::"
  EXPECT_NE(r->warnings[0].message.find("Srgb"), std::string::npos);
}

TEST(SourceDirective, OnlyTheFirstTokenMakesADirective) {
  const std::string text =
      "float x; #iChannel0 \"a.png\"\n"
      "/* comment\n#iChannel1 \"b.png\"\n*/\n"
      "// #iChannel2 \"c.png\"\n";
  Result<LoadedSource> r = from_text(text);
  ASSERT_TRUE(r.ok()) << r.error().format();
  EXPECT_EQ(r->code, text);  // nothing blanked
  for (const ChannelSpec& c : r->channels) EXPECT_TRUE(c.empty());
}

TEST(SourceDirective, LaterSourceWinsWithAWarning) {
  Result<LoadedSource> r = from_text("#iChannel0 \"a.png\"\n#iChannel0 \"b.png\"\n");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->channels[0].source, "shaders/b.png");
  EXPECT_EQ(r->channels[0].origin, "shaders/toy.glsl:2");
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_EQ(r->warnings[0].line, 2);
}

TEST(SourceDirective, OptionsWithoutSourceWarn) {
  Result<LoadedSource> r = from_text("#iChannel1::WrapMode \"Clamp\"\n");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->channels[1].empty());
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_EQ(r->warnings[0].line, 1);
}

// Bounded inputs (issue 14): devices, FIFOs and folders are refused unopened; sizes are capped.
TEST(SourceBounds, IncludeOfADeviceIsAnInputErrorNotAHang) {
  LoadOptions dev_allowed;  // past confinement, to the regular-file check
  dev_allowed.media_dirs = {"/dev"};
  for (const char* dev : {"/dev/zero", "/dev/urandom"}) {
    auto r = from_text(std::string("#include \"") + dev + "\"\n", dev_allowed);
    ASSERT_FALSE(r.ok()) << dev;
    EXPECT_EQ(r.error().kind, ErrorKind::kInput);
    EXPECT_EQ(first_diag(r).message, std::string("cannot include \"") + dev + "\" (" + dev +
                                         "): is a device, not a regular file");
    EXPECT_EQ(first_diag(r).line, 1);
  }
}

TEST(SourceBounds, AFifoAsShaderOrIncludeIsRefusedWithoutBlocking) {
  const std::string dir = ::testing::TempDir() + "toyrun_source_fifo_" + std::to_string(getpid());
  ASSERT_EQ(system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()), 0);
  const std::string fifo = dir + "/pipe.glsl";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  auto main = load_source(fifo);
  ASSERT_FALSE(main.ok());
  EXPECT_EQ(main.error().message, "cannot read " + fifo + ": is a FIFO, not a regular file");
  auto inc = load_source_from_string("#include \"pipe.glsl\"\n", dir + "/main.glsl");
  ASSERT_FALSE(inc.ok());
  EXPECT_EQ(first_diag(inc).message,
            "cannot include \"pipe.glsl\" (" + fifo + "): is a FIFO, not a regular file");
  auto folder = load_source(dir);
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().message, "cannot read " + dir + ": is a folder");
  ASSERT_EQ(system(("rm -rf '" + dir + "'").c_str()), 0);
}

TEST(SourceBounds, FilesPastTheSizeLimitAreRefused) {
  const std::string dir = ::testing::TempDir() + "toyrun_source_big_" + std::to_string(getpid());
  ASSERT_EQ(system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()), 0);
  const std::string big = dir + "/big.glsl";
  {
    FILE* f = fopen(big.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    const std::string line(1023, ' ');
    for (int i = 0; i <= 4096; ++i) fprintf(f, "%s\n", line.c_str());  // 4 MiB + 1 KiB
    fclose(f);
  }
  auto r = load_source(big);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "cannot read " + big + ": is 4195328 bytes; at most 4194304 (4 MiB) are read");
  // Five includes of 3.5 MiB each pass the per-file limit but not the 16 MiB total.
  {
    FILE* f = fopen((dir + "/part.glsl").c_str(), "wb");
    ASSERT_NE(f, nullptr);
    const std::string line(1023, ' ');
    for (int i = 0; i < 3584; ++i) fprintf(f, "%s\n", line.c_str());
    fclose(f);
  }
  std::string text;
  for (int i = 0; i < 5; ++i) text += "#include \"part.glsl\"\n";
  auto total = load_source_from_string(text, dir + "/main.glsl");
  ASSERT_FALSE(total.ok());
  EXPECT_EQ(first_diag(total).line, 5);
  EXPECT_EQ(first_diag(total).message,
            "cannot include \"part.glsl\" (" + dir +
                "/part.glsl): the shader and its includes would be 18350185 bytes; at most "
                "16777216 (16 MiB) are read");
  // --max-file-mb 8 (the front end's call): both read; the defaults again refuse them.
  set_input_limits(input_limits_of_at_least(8));
  EXPECT_TRUE(load_source(big).ok());
  EXPECT_TRUE(load_source_from_string(text, dir + "/main.glsl").ok());
  set_input_limits(InputLimits{});
  EXPECT_FALSE(load_source(big).ok());
  ASSERT_EQ(system(("rm -rf '" + dir + "'").c_str()), 0);
}

// A diamond (each file includes the next one twice) is 2^depth expansions of a few bytes: within
// the size limits, but 31 levels read for about a minute. Every expansion counts against
// kMaxIncludes; the #include that crosses it is named.
TEST(SourceBounds, IncludeExpansionsAreCountedAndADiamondEndsAtTheLimit) {
  const std::string dir =
      ::testing::TempDir() + "toyrun_source_diamond_" + std::to_string(getpid());
  ASSERT_EQ(system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()), 0);
  const auto write = [&](const std::string& name, const std::string& text) {
    FILE* f = fopen((dir + "/" + name).c_str(), "wb");
    ASSERT_NE(f, nullptr);
    fputs(text.c_str(), f);
    fclose(f);
  };
  write("leaf.glsl", "float leaf;\n");
  std::string flat;
  for (int i = 0; i < kMaxIncludes; ++i) flat += "#include \"leaf.glsl\"\n";
  EXPECT_TRUE(load_source_from_string(flat, dir + "/main.glsl").ok());  // exactly the limit
  flat += "// one more:\n#include \"leaf.glsl\"\n";
  auto over = load_source_from_string(flat, dir + "/main.glsl");
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.error().kind, ErrorKind::kInput);
  EXPECT_EQ(over.error().message, "too many includes");
  EXPECT_EQ(first_diag(over).file, dir + "/main.glsl");
  EXPECT_EQ(first_diag(over).line, kMaxIncludes + 2);
  EXPECT_EQ(first_diag(over).column, 10);
  EXPECT_EQ(first_diag(over).message,
            "more than 4096 #include expansions (a file included again counts again)");

  for (int i = 1; i < 31; ++i) {
    std::string line = "#include \"d";
    line.append(std::to_string(i + 1)).append(".glsl\"\n");
    std::string name = "d";
    name.append(std::to_string(i)).append(".glsl");
    write(name, line + line);
  }
  write("d31.glsl", "float d;\n");
  auto diamond = load_source_from_string("#include \"d1.glsl\"\n", dir + "/main.glsl");
  ASSERT_FALSE(diamond.ok());
  EXPECT_EQ(diamond.error().message, "too many includes");
  // Counted depth first (main's #include is the first, d1 .. d30's first ones the next 30, then
  // each file finished adds its second #include and that one's subtree), the 4097th is d29's
  // second #include.
  EXPECT_EQ(first_diag(diamond).file, dir + "/d29.glsl");
  EXPECT_EQ(first_diag(diamond).line, 2);
  ASSERT_EQ(system(("rm -rf '" + dir + "'").c_str()), 0);
}

// The caller's time limit (render's --timeout) holds while includes load: past the deadline the
// #include being read is a timeout naming its place.
TEST(SourceBounds, IncludesStopAtTheCallersDeadline) {
  const std::string dir =
      ::testing::TempDir() + "toyrun_source_deadline_" + std::to_string(getpid());
  ASSERT_EQ(system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()), 0);
  FILE* f = fopen((dir + "/a.glsl").c_str(), "wb");
  ASSERT_NE(f, nullptr);
  fputs("float a;\n", f);
  fclose(f);
  const std::string text = "float x;\n#include \"a.glsl\"\n";
  LoadOptions late;
  late.deadline = Clock::now() - std::chrono::seconds(1);
  late.time_limit_s = 2;
  auto r = load_source_from_string(text, dir + "/main.glsl", late);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kTimeout);
  EXPECT_EQ(r.error().message, "the includes did not load within 2 s");
  EXPECT_EQ(first_diag(r).file, dir + "/main.glsl");
  EXPECT_EQ(first_diag(r).line, 2);
  EXPECT_EQ(first_diag(r).message,
            "#include \"a.glsl\": the includes did not load within the 2 s time limit");
  LoadOptions in_time;
  in_time.deadline = Clock::now() + std::chrono::hours(1);
  in_time.time_limit_s = 3600;
  EXPECT_TRUE(load_source_from_string(text, dir + "/main.glsl", in_time).ok());
  EXPECT_TRUE(load_source_from_string("float x;\n", dir + "/main.glsl", late).ok());  // no include
  ASSERT_EQ(system(("rm -rf '" + dir + "'").c_str()), 0);
}

TEST(SourceBounds, RaisedLimitsNeverFallBelowTheDefaults) {
  const InputLimits one = input_limits_of_at_least(1);
  EXPECT_EQ(one.source_file, kMaxSourceFileBytes);
  EXPECT_EQ(one.source_total, kMaxSourceTotalBytes);
  EXPECT_EQ(one.manifest, kMaxManifestBytes);
  EXPECT_EQ(one.image_file, kMaxImageFileBytes);
  const InputLimits big = input_limits_of_at_least(1024);
  EXPECT_EQ(big.source_file, 1024 * kMiB);
  EXPECT_EQ(big.source_total, 4096 * kMiB);
  EXPECT_EQ(big.manifest, 1024 * kMiB);
  EXPECT_EQ(big.image_file, 1024 * kMiB);
}

TEST(SourceBounds, AnIncludeInsideIfZeroIsNotResolved) {
  auto r = from_text(
      "#if 0\n#include \"missing.glsl\"\n#else\nfloat a;\n#endif\n"
      "#if 1\nfloat b;\n#else\n#include \"missing_too.glsl\"\n#endif\n");
  ASSERT_TRUE(r.ok()) << (r.ok() ? "" : first_diag(r).message);
  EXPECT_EQ(line_of(r->code, 2), "");  // the skipped include leaves its line empty
  EXPECT_EQ(line_of(r->code, 4), "float a;");
  expect_loc(*r, 7, "shaders/toy.glsl", 7);
  // #else of #if 0 is compiled: an include there is resolved (and missing here).
  auto live = from_text("#if 0\n#else\n#include \"missing.glsl\"\n#endif\n");
  ASSERT_FALSE(live.ok());
  EXPECT_EQ(first_diag(live).line, 3);
  // Any other condition is not evaluated: its includes are resolved.
  auto unknown = from_text("#ifdef NOPE\n#include \"missing.glsl\"\n#endif\n");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(first_diag(unknown).line, 2);
  // Nested: an #if inside #if 0 keeps the outer branch skipped.
  auto nested = from_text("#if 0\n#ifdef X\n#endif\n#include \"missing.glsl\"\n#endif\n");
  EXPECT_TRUE(nested.ok());
}

// The loader reads directives as glsl_scan does: a directive in a block comment, or on a line
// continued from a #define, is none; an `#if 0` followed by a comment is still literal.
TEST(SourceBounds, DirectivesAreGlslScansDirectives) {
  auto commented = from_text("/* a\n#include \"missing.glsl\"\n*/ float a;\n");
  ASSERT_TRUE(commented.ok()) << first_diag(commented).message;
  EXPECT_EQ(line_of(commented->code, 2), "#include \"missing.glsl\"");
  auto continued = from_text("#define A 1 \\\n#include \"missing.glsl\"\nfloat a;\n");
  ASSERT_TRUE(continued.ok()) << first_diag(continued).message;
  auto with_comment = from_text(
      "#if 0 /* off */\n#include \"missing.glsl\"\n#endif\n"
      "#if 1 // on\nfloat b;\n#else\n#include \"missing.glsl\"\n#endif\n");
  ASSERT_TRUE(with_comment.ok()) << first_diag(with_comment).message;
  auto live = from_text("#if 0 /* off */\n#else /* on */\n#include \"missing.glsl\"\n#endif\n");
  ASSERT_FALSE(live.ok());
  EXPECT_EQ(first_diag(live).line, 3);
  // A directive after a comment closed on its line is not first on the line: left alone.
  auto after = from_text("/* x */ #include \"missing.glsl\"\nfloat a;\n");
  ASSERT_TRUE(after.ok()) << first_diag(after).message;
}

// A user's #line would move every later error off the file's lines (onto "<prelude>" for
// #line 0): it is left out with a warning at its place, and the lines stay the file's.
TEST(SourceBounds, LineDirectivesAreIgnoredWithAWarningAtTheirPlace) {
  for (const char* directive : {"#line 0", "  #line 2147483647", "# line 5 3"}) {
    auto r = from_text(std::string("float a;\n") + directive +
                       "\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(x); }\n");
    ASSERT_TRUE(r.ok()) << directive;
    ASSERT_EQ(r->warnings.size(), 1u) << directive;
    const Diagnostic& w = r->warnings[0];
    EXPECT_EQ(w.file, "shaders/toy.glsl");
    EXPECT_EQ(w.line, 2);
    EXPECT_EQ(w.message,
              "#line is ignored: toyrun numbers the lines itself, so that every error points at "
              "this file's own lines");
    EXPECT_EQ(line_of(r->code, 2), "") << directive;
    expect_loc(*r, 3, "shaders/toy.glsl", 3);
  }
}
}  // namespace
}  // namespace toyrun
