#include "toyrun/image_io.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <spng.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "oiio_plugin_abi.h"
#include "temp_file.hpp"

extern char** environ;

namespace toyrun {
namespace {

namespace fs = std::filesystem;

class ImageIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "toyrun_image_io_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  std::vector<std::string> entries(const std::string& sub = "") const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(fs::path(dir_) / sub)) {
      names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  static std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::string dir_;
};

// A PNG of any color type, encoded by spng directly (not by write_image).
std::string encode_png(uint32_t w, uint32_t h, uint8_t color_type, uint8_t depth,
                       const std::vector<uint8_t>& data, const spng_plte* plte = nullptr,
                       const spng_trns* trns = nullptr) {
  spng_ctx* ctx = spng_ctx_new(SPNG_CTX_ENCODER);
  spng_set_option(ctx, SPNG_ENCODE_TO_BUFFER, 1);
  spng_ihdr ihdr{w, h, depth, color_type, 0, 0, 0};
  EXPECT_EQ(spng_set_ihdr(ctx, &ihdr), 0);
  if (plte != nullptr) {
    EXPECT_EQ(spng_set_plte(ctx, const_cast<spng_plte*>(plte)), 0);
  }
  if (trns != nullptr) {
    EXPECT_EQ(spng_set_trns(ctx, const_cast<spng_trns*>(trns)), 0);
  }
  int r = spng_encode_image(ctx, data.data(), data.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
  EXPECT_EQ(r, 0) << spng_strerror(r);
  size_t len = 0;
  void* buf = spng_get_png_buffer(ctx, &len, &r);
  std::string out(static_cast<const char*>(buf), len);
  free(buf);
  spng_ctx_free(ctx);
  return out;
}

Image pattern_rgba8(int w, int h) {
  Image image = Image::make(w, h, PixelFormat::kRGBA8);
  for (size_t i = 0; i < image.bytes.size(); ++i) {
    image.bytes[i] = static_cast<uint8_t>((i * 2654435761u) >> 13);
  }
  return image;
}

// Paths no image can be written to are refused before a render spends time on them.
TEST_F(ImageIoTest, OutputPathsWithoutAFormatOrThatAreFoldersAreRefusedUpFront) {
  EXPECT_TRUE(check_output_path(path("ok.png")).ok());
  EXPECT_TRUE(check_output_path(path("ok.exr")).ok());
  Status none = check_output_path(path("noext"));
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind, ErrorKind::kInput);
  EXPECT_NE(none.error().message.find("no file extension to choose an image format"),
            std::string::npos)
      << none.error().message;
  fs::create_directories(path("folder.png"));
  Status folder = check_output_path(path("folder.png"));
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message.find("folder.png': it is a folder"), std::string::npos)
      << folder.error().message;
}

// A PID that was a process a moment ago and is none now.
pid_t dead_pid() {
  pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return pid;
}

// What a writer killed with SIGKILL leaves is removed by the next write into the folder; the
// temporary files of live writers, recent ones (a writer elsewhere sharing the folder) and
// names of another form stay.
TEST_F(ImageIoTest, LeftoversOfDeadWritersAreRemovedAndOthersKept) {
  const std::string dead = std::to_string(dead_pid());
  const std::string alive = std::to_string(getppid());
  const std::vector<std::string> names = {
      ".a.png.tmp." + dead + ".0badf00d",   // dead and old: removed
      ".a.png.tmp." + alive + ".12345678",  // its writer lives
      ".b.exr.tmp." + dead + ".cafe0123",   // dead but modified just now
      "a.png.tmp." + dead + ".0badf00d",    // no leading dot: not a temp name
      ".a.png.tmp." + dead + ".0badf00",    // 7 hex digits
      ".a.png.tmp.x" + dead + ".0badf00d"};
  for (const std::string& n : names) std::ofstream(path(n)) << "partial";
  const auto old = fs::file_time_type::clock::now() - std::chrono::minutes(5);
  for (size_t i = 0; i < names.size(); ++i) {
    if (i != 2) fs::last_write_time(path(names[i]), old);
  }
  EXPECT_EQ(remove_stale_temps(dir_), 1);
  std::vector<std::string> expected(names.begin() + 1, names.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(entries(), expected);

  // The writer does it by itself, once per folder: a second dead leftover appears after the
  // first write and stays.
  const std::string sub = path("out");
  fs::create_directories(sub);
  std::ofstream(sub + "/.f.png.tmp." + dead + ".0badf00d") << "partial";
  fs::last_write_time(sub + "/.f.png.tmp." + dead + ".0badf00d", old);
  ASSERT_TRUE(write_file_atomic(sub + "/report.json", "{}"));
  EXPECT_EQ(entries("out"), std::vector<std::string>{"report.json"});
  std::ofstream(sub + "/.g.png.tmp." + dead + ".0badf00d") << "partial";
  fs::last_write_time(sub + "/.g.png.tmp." + dead + ".0badf00d", old);
  ASSERT_TRUE(write_file_atomic(sub + "/report.json", "{}"));
  EXPECT_EQ(entries("out").size(), 2u);
}

// Signals belong to the front end: writing installs no handler, and the function a front end's
// handler calls removes a temporary file being written (the output itself never appears).
TEST_F(ImageIoTest, WritingInstallsNoSignalHandlerAndPendingTempsCanBeRemoved) {
  ASSERT_TRUE(write_file_atomic(path("a.json"), "{}"));
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction now {};
    ASSERT_EQ(sigaction(sig, nullptr, &now), 0);
    EXPECT_EQ(now.sa_handler, SIG_DFL) << sig;
  }
  Result<TempFile> staged = stage_bytes(path("b.png"), "xyz", 3);
  ASSERT_TRUE(staged);
  EXPECT_TRUE(fs::exists(staged->path));
  remove_pending_temp_files();
  EXPECT_FALSE(fs::exists(staged->path));
  EXPECT_EQ(entries(), std::vector<std::string>{"a.json"});
  remove_temp(*staged);  // untracks it; the file is gone already
}

TEST_F(ImageIoTest, PngRoundTripKeepsExactBytes) {
  Image image = pattern_rgba8(37, 23);
  ASSERT_TRUE(write_image(path("a.png"), image).ok());
  Result<Image> back = read_image(path("a.png"));
  ASSERT_TRUE(back.ok()) << back.error().format();
  EXPECT_EQ(back->format, PixelFormat::kRGBA8);
  EXPECT_EQ(back->width, 37);
  EXPECT_EQ(back->height, 23);
  EXPECT_EQ(back->bytes, image.bytes);
  EXPECT_EQ(entries(), std::vector<std::string>{"a.png"});

  Result<Image> as_float = read_image(path("a.png"), ReadAs::kRGBA32F);
  ASSERT_TRUE(as_float.ok());
  ASSERT_EQ(as_float->format, PixelFormat::kRGBA32F);
  EXPECT_EQ(as_float->floats()[100], image.bytes[100] / 255.0f);
}

TEST_F(ImageIoTest, PngWriteOfFloatImageIsQuantized) {
  Image f = Image::make(4, 2, PixelFormat::kRGBA32F);
  for (int i = 0; i < 32; ++i) f.floats()[i] = i / 31.0f * 1.2f - 0.1f;  // some out of range
  ASSERT_TRUE(write_image(path("f.png"), f).ok());
  Result<Image> back = read_image(path("f.png"));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->format, PixelFormat::kRGBA8);
  EXPECT_EQ(back->bytes, f.to_rgba8().bytes);
}

TEST_F(ImageIoTest, PngGrayRgbPaletteAnd16BitAreExpanded) {
  std::ofstream(path("rgb.png"), std::ios::binary)
      << encode_png(2, 1, SPNG_COLOR_TYPE_TRUECOLOR, 8, {10, 20, 30, 200, 100, 0});
  std::ofstream(path("gray.png"), std::ios::binary)
      << encode_png(3, 1, SPNG_COLOR_TYPE_GRAYSCALE, 8, {0, 77, 255});
  spng_plte plte{};
  plte.n_entries = 2;
  plte.entries[0] = {1, 2, 3, 0};
  plte.entries[1] = {250, 251, 252, 0};
  spng_trns trns{};
  trns.n_type3_entries = 1;
  trns.type3_alpha[0] = 40;
  std::ofstream(path("palette.png"), std::ios::binary)
      << encode_png(2, 1, SPNG_COLOR_TYPE_INDEXED, 8, {1, 0}, &plte, &trns);
  // 16-bit gray samples 0x8000 and 0xffff (spng takes SPNG_FMT_PNG samples in host order).
  const uint16_t gray16[2] = {0x8000, 0xffff};
  std::vector<uint8_t> gray16_bytes(4);
  std::memcpy(gray16_bytes.data(), gray16, 4);
  std::ofstream(path("gray16.png"), std::ios::binary)
      << encode_png(2, 1, SPNG_COLOR_TYPE_GRAYSCALE, 16, gray16_bytes);

  Result<Image> rgb = read_image(path("rgb.png"));
  ASSERT_TRUE(rgb.ok()) << rgb.error().format();
  EXPECT_EQ(rgb->bytes, (std::vector<uint8_t>{10, 20, 30, 255, 200, 100, 0, 255}));
  Result<Image> gray = read_image(path("gray.png"));
  ASSERT_TRUE(gray.ok());
  EXPECT_EQ(gray->bytes, (std::vector<uint8_t>{0, 0, 0, 255, 77, 77, 77, 255, 255, 255, 255, 255}));
  Result<Image> pal = read_image(path("palette.png"));
  ASSERT_TRUE(pal.ok()) << pal.error().format();
  EXPECT_EQ(pal->bytes, (std::vector<uint8_t>{250, 251, 252, 255, 1, 2, 3, 40}));

  Result<Image> g16 = read_image(path("gray16.png"));  // kNative: 16 bits become float
  ASSERT_TRUE(g16.ok());
  ASSERT_EQ(g16->format, PixelFormat::kRGBA32F);
  EXPECT_FLOAT_EQ(g16->at(0, 0, 0), 32768.0f / 65535.0f);
  EXPECT_FLOAT_EQ(g16->at(0, 0, 2), 32768.0f / 65535.0f);
  EXPECT_EQ(g16->at(0, 0, 3), 1.0f);
  EXPECT_EQ(g16->at(1, 0, 1), 1.0f);
  Result<Image> g16_8 = read_image(path("gray16.png"), ReadAs::kRGBA8);
  ASSERT_TRUE(g16_8.ok());
  ASSERT_EQ(g16_8->format, PixelFormat::kRGBA8);
  // 32768 / 65535 * 255 = 127.502 rounds to 128.
  EXPECT_EQ(g16_8->bytes, (std::vector<uint8_t>{128, 128, 128, 255, 255, 255, 255, 255}));
}

TEST_F(ImageIoTest, PngRowsAreTopRowFirst) {
  // Reading: a PNG whose first stored row is red decodes with y = 0 red.
  std::ofstream(path("in.png"), std::ios::binary)
      << encode_png(1, 2, SPNG_COLOR_TYPE_TRUECOLOR, 8, {255, 0, 0, 0, 0, 255});
  Result<Image> in = read_image(path("in.png"));
  ASSERT_TRUE(in.ok());
  EXPECT_EQ(in->at(0, 0, 0), 1.0f);
  EXPECT_EQ(in->at(0, 1, 2), 1.0f);

  // Writing: y = 0 red is the PNG's first row, checked by OpenImageIO through the plugin ABI.
  Image image = Image::make(3, 4, PixelFormat::kRGBA8);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 3; ++x) {
      uint8_t* p = image.row(y) + x * 4;
      p[y == 0 ? 0 : 2] = 255;
      p[3] = 255;
    }
  }
  ASSERT_TRUE(write_image(path("out.png"), image).ok());
  std::string plugin = (fs::read_symlink("/proc/self/exe").parent_path() / "libtoyrun_oiio.so");
  void* handle = dlopen(plugin.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(handle, nullptr) << dlerror();
  auto read = reinterpret_cast<ToyrunOiioReadFn>(dlsym(handle, "toyrun_oiio_read"));
  auto release = reinterpret_cast<ToyrunOiioFreeFn>(dlsym(handle, "toyrun_oiio_free"));
  ASSERT_NE(read, nullptr);
  ToyrunOiioImage raw{};
  char* error = nullptr;
  ASSERT_EQ(read(path("out.png").c_str(), kToyrunOiioWantRgba8, &raw, &error), 0) << error;
  ASSERT_EQ(raw.width, 3);
  ASSERT_EQ(raw.height, 4);
  const uint8_t* px = static_cast<const uint8_t*>(raw.data);
  EXPECT_EQ(std::vector<uint8_t>(px, px + 4), (std::vector<uint8_t>{255, 0, 0, 255}));
  EXPECT_EQ(std::vector<uint8_t>(px + 12, px + 16), (std::vector<uint8_t>{0, 0, 255, 255}));
  release(raw.data);
}

TEST_F(ImageIoTest, PngMissingAndCorruptFilesNameThePath) {
  Result<Image> missing = read_image(path("missing.png"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::kInput);
  EXPECT_EQ(missing.error().message,
            "cannot open '" + path("missing.png") + "': No such file or directory");

  std::string png = encode_png(2, 2, SPNG_COLOR_TYPE_GRAYSCALE, 8, {1, 2, 3, 4});
  std::ofstream(path("cut.png"), std::ios::binary) << png.substr(0, png.size() / 2);
  Result<Image> cut = read_image(path("cut.png"));
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().kind, ErrorKind::kInput);
  EXPECT_EQ(cut.error().message.rfind("unsupported or corrupt PNG '" + path("cut.png") + "': ", 0),
            0u)
      << cut.error().message;

  std::ofstream(path("text.png")) << "not a png at all";
  Result<Image> text = read_image(path("text.png"));
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().message.find(path("text.png")), std::string::npos);
}

// decode_png_bytes (the fuzz target's entry point) decodes what read_image reads from a file, and
// names the given name in its errors.
TEST_F(ImageIoTest, PngFromMemoryDecodesLikeAFile) {
  std::string png = encode_png(3, 1, SPNG_COLOR_TYPE_GRAYSCALE, 8, {0, 128, 255});
  Result<Image> image = decode_png_bytes(png, "mem.png");
  ASSERT_TRUE(image.ok()) << image.error().format();
  ASSERT_EQ(image->width, 3);
  ASSERT_EQ(image->height, 1);
  EXPECT_EQ(image->bytes,
            (std::vector<uint8_t>{0, 0, 0, 255, 128, 128, 128, 255, 255, 255, 255, 255}));

  Result<Image> cut = decode_png_bytes(png.substr(0, png.size() / 2), "mem.png");
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().kind, ErrorKind::kInput);
  EXPECT_EQ(cut.error().message.rfind("unsupported or corrupt PNG 'mem.png': ", 0), 0u)
      << cut.error().message;
  Result<Image> empty = decode_png_bytes("", "empty.png");
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("'empty.png'"), std::string::npos);
}

// Found by fuzz_png (tests/fuzz/regressions/fuzz_png): a header alone claiming 7428x3843 16-bit
// pixels made the decoder allocate 228 MB before it found no data. A file smaller than its rows
// at deflate's best ratio (1032:1) is refused before any pixel is allocated.
TEST_F(ImageIoTest, PngTooSmallForItsSizeIsRefusedBeforeDecoding) {
  const std::string header =
      slurp(std::string(TOYRUN_TEST_DATA_DIR) +
            "/../fuzz/regressions/fuzz_png/header_only_7428x3843_gray16.png");
  ASSERT_EQ(header.size(), 29u);
  Result<Image> image = decode_png_bytes(header, "h.png");
  ASSERT_FALSE(image.ok());
  EXPECT_EQ(image.error().message,
            "unsupported or corrupt PNG 'h.png': 7428x3843 pixels cannot fit in 29 bytes");
  // A real image that compresses well is still read: 2048x2048 of one gray value.
  std::string flat =
      encode_png(2048, 2048, SPNG_COLOR_TYPE_GRAYSCALE, 8, std::vector<uint8_t>(2048 * 2048, 77));
  ASSERT_LT(flat.size(), 2048u * 2048u / 100u);
  Result<Image> big = decode_png_bytes(flat, "flat.png");
  ASSERT_TRUE(big.ok()) << big.error().format();
  EXPECT_EQ(big->bytes[4 * 2048 * 1000], 77);
}

TEST_F(ImageIoTest, AtomicWriteReplacesAndLeavesNoTemporaries) {
  ASSERT_TRUE(write_file_atomic(path("out.txt"), "first").ok());
  ASSERT_TRUE(write_file_atomic(path("out.txt"), "second, longer").ok());
  EXPECT_EQ(slurp(path("out.txt")), "second, longer");
  ASSERT_TRUE(write_file_atomic(path("empty.txt"), "").ok());
  EXPECT_EQ(fs::file_size(path("empty.txt")), 0u);
  EXPECT_EQ(entries(), (std::vector<std::string>{"empty.txt", "out.txt"}));
}

// A golden and its record: both or neither. RLIMIT_FSIZE makes the record's write fail as a
// full disk does (EFBIG for ENOSPC) after the image was written; then a folder in the image's
// place. Neither old file changes, no temporary is left.
TEST_F(ImageIoTest, AnImageAndItsFileAreWrittenAsOneUnit) {
  const Image image = pattern_rgba8(4, 4);
  ASSERT_TRUE(write_image_with_file(path("g.png"), image, path("g.json"), "old record"));
  EXPECT_EQ(slurp(path("g.json")), "old record");
  const std::string old_png = slurp(path("g.png"));
  Image other = pattern_rgba8(4, 4);
  other.bytes[0] ^= 0xff;  // another image
  ASSERT_TRUE(write_image(path("probe.png"), other));
  ASSERT_LT(fs::file_size(path("probe.png")), 4000u);  // the PNG fits under the limit below
  fs::remove(path("probe.png"));

  struct rlimit old_limit {};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old_limit;
  small.rlim_cur = 4000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  Status full = write_image_with_file(path("g.png"), other, path("g.json"), std::string(8000, 'x'));
  setrlimit(RLIMIT_FSIZE, &old_limit);
  signal(SIGXFSZ, old_handler);
  ASSERT_FALSE(full.ok());
  EXPECT_EQ(full.error().message, "cannot write '" + path("g.json") + "': File too large");
  EXPECT_EQ(slurp(path("g.png")), old_png);
  EXPECT_EQ(slurp(path("g.json")), "old record");
  EXPECT_EQ(entries(), (std::vector<std::string>{"g.json", "g.png"}));

  fs::create_directory(path("h.png"));
  Status folder = write_image_with_file(path("h.png"), other, path("g.json"), "new record");
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().message, "cannot write '" + path("h.png") + "': it is a folder");
  EXPECT_EQ(slurp(path("g.json")), "old record");
  EXPECT_EQ(entries(), (std::vector<std::string>{"g.json", "g.png", "h.png"}));
}

TEST_F(ImageIoTest, AtomicWriteFailureKeepsWhatWasThere) {
  // The target is a directory: rename fails, the directory and its content stay.
  fs::create_directory(path("taken"));
  std::ofstream(path("taken/inside.txt")) << "keep";
  Status s = write_file_atomic(path("taken"), "new");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kInput);
  EXPECT_NE(s.error().message.find(path("taken")), std::string::npos);
  EXPECT_EQ(entries(), std::vector<std::string>{"taken"});
  EXPECT_EQ(slurp(path("taken/inside.txt")), "keep");

  // A folder that does not exist.
  Status missing_dir = write_image(path("nope/a.png"), pattern_rgba8(2, 2));
  ASSERT_FALSE(missing_dir.ok());
  EXPECT_NE(missing_dir.error().message.find("No such file or directory"), std::string::npos);

  // The plugin fails (no writer for the extension): the old file is intact, no temp is left.
  std::ofstream(path("old.zzz")) << "old content";
  Status bad_format = write_image(path("old.zzz"), pattern_rgba8(2, 2));
  ASSERT_FALSE(bad_format.ok());
  EXPECT_NE(bad_format.error().message.find(path("old.zzz")), std::string::npos);
  EXPECT_EQ(slurp(path("old.zzz")), "old content");
  EXPECT_EQ(entries(), (std::vector<std::string>{"old.zzz", "taken"}));

  // A folder without write permission (root ignores permissions, so only checked as a user).
  if (geteuid() != 0) {
    fs::create_directory(path("ro"));
    std::ofstream(path("ro/a.png")) << "old";
    fs::permissions(path("ro"), fs::perms::owner_read | fs::perms::owner_exec);
    Status denied = write_image(path("ro/a.png"), pattern_rgba8(2, 2));
    EXPECT_FALSE(denied.ok());
    EXPECT_EQ(slurp(path("ro/a.png")), "old");
    EXPECT_EQ(entries("ro"), std::vector<std::string>{"a.png"});
  }
}

TEST_F(ImageIoTest, ExrFloatRoundTripKeepsNanAndInfinities) {
  const float inf = std::numeric_limits<float>::infinity();
  Image image = Image::make(3, 2, PixelFormat::kRGBA32F);
  const float values[24] = {std::nanf(""), inf,  -inf,  1.0f, 0.25f, -3.5f,
                            1e6f,          0.5f, 1e-3f, 2.0f, 3.0f,  0.0f};
  for (int i = 0; i < 24; ++i) image.floats()[i] = values[i] + (i >= 12 ? i : 0);
  ASSERT_TRUE(write_image(path("hdr.exr"), image).ok());
  EXPECT_TRUE(oiio_plugin_loaded());
  EXPECT_EQ(entries(), std::vector<std::string>{"hdr.exr"});
  Result<Image> back = read_image(path("hdr.exr"));
  ASSERT_TRUE(back.ok()) << back.error().format();
  ASSERT_EQ(back->format, PixelFormat::kRGBA32F);
  ASSERT_EQ(back->width, 3);
  ASSERT_EQ(back->height, 2);
  EXPECT_TRUE(std::isnan(back->floats()[0]));
  EXPECT_EQ(back->floats()[1], inf);
  EXPECT_EQ(back->floats()[2], -inf);
  for (int i = 3; i < 24; ++i) EXPECT_EQ(back->floats()[i], image.floats()[i]) << i;

  Result<Image> as8 = read_image(path("hdr.exr"), ReadAs::kRGBA8);
  ASSERT_TRUE(as8.ok());
  ASSERT_EQ(as8->format, PixelFormat::kRGBA8);
  EXPECT_EQ(as8->bytes[1], 255);  // +Inf clamps
  EXPECT_EQ(as8->bytes[4], 64);   // 0.25 * 255 = 63.75
}

TEST_F(ImageIoTest, PluginFormatsExpandGrayAndRgb) {
  std::ofstream(path("g.pgm"), std::ios::binary) << std::string("P5\n2 1\n255\n\x07\xf0", 13);
  std::ofstream(path("c.ppm"), std::ios::binary) << std::string("P6\n1 1\n255\n\x01\x02\x03", 14);
  Result<Image> g = read_image(path("g.pgm"));
  ASSERT_TRUE(g.ok()) << g.error().format();
  EXPECT_EQ(g->bytes, (std::vector<uint8_t>{7, 7, 7, 255, 240, 240, 240, 255}));
  Result<Image> c = read_image(path("c.ppm"));
  ASSERT_TRUE(c.ok()) << c.error().format();
  EXPECT_EQ(c->bytes, (std::vector<uint8_t>{1, 2, 3, 255}));

  Image image = pattern_rgba8(5, 3);
  ASSERT_TRUE(write_image(path("t.tif"), image).ok());
  Result<Image> t = read_image(path("t.tif"));
  ASSERT_TRUE(t.ok()) << t.error().format();
  EXPECT_EQ(t->bytes, image.bytes);  // straight alpha, not premultiplied

  Result<Image> missing = read_image(path("missing.jpg"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find(path("missing.jpg")), std::string::npos);
}

TEST_F(ImageIoTest, PluginWritesJpegWithoutAlphaAndHdrAsFloat) {
  Image flat = Image::make(16, 16, PixelFormat::kRGBA8);
  for (size_t i = 0; i < flat.bytes.size(); i += 4) {
    flat.bytes[i] = 200, flat.bytes[i + 1] = 100, flat.bytes[i + 2] = 50, flat.bytes[i + 3] = 128;
  }
  ASSERT_TRUE(write_image(path("a.jpg"), flat).ok());
  Result<Image> jpg = read_image(path("a.jpg"));
  ASSERT_TRUE(jpg.ok()) << jpg.error().format();
  EXPECT_NEAR(jpg->at(7, 7, 0), 200 / 255.0, 3 / 255.0);  // lossy, but a flat color survives
  EXPECT_NEAR(jpg->at(7, 7, 2), 50 / 255.0, 3 / 255.0);
  EXPECT_EQ(jpg->at(7, 7, 3), 1.0f);  // JPEG has no alpha

  Image hdr = Image::make(2, 1, PixelFormat::kRGBA32F);
  const float v[8] = {4.0f, 0.5f, 0.25f, 1.0f, 100.0f, 1.0f, 2.0f, 1.0f};
  std::memcpy(hdr.floats(), v, sizeof v);
  ASSERT_TRUE(write_image(path("a.hdr"), hdr).ok());
  Result<Image> back = read_image(path("a.hdr"));
  ASSERT_TRUE(back.ok()) << back.error().format();
  ASSERT_EQ(back->format, PixelFormat::kRGBA32F);
  EXPECT_NEAR(back->at(0, 0, 0), 4.0f, 4.0f / 128);  // RGBE: 8-bit mantissa
  EXPECT_NEAR(back->at(1, 0, 0), 100.0f, 100.0f / 128);
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.hdr", "a.jpg"}));
}

TEST(ImageIo, DirectFormatIsPngOnly) {
  EXPECT_TRUE(is_direct_format("a/b.png"));
  EXPECT_TRUE(is_direct_format("B.PNG"));
  EXPECT_FALSE(is_direct_format("a.png/b"));
  EXPECT_FALSE(is_direct_format("x.exr"));
  EXPECT_FALSE(is_direct_format("png"));
}

// Runs this binary again with one test and extra environment; returns its exit status, or -2
// when the child test did not run (no mark: the filter matched nothing).
int run_child(const std::string& filter, std::vector<std::string> env) {
  std::string exe = fs::read_symlink("/proc/self/exe").string();
  std::string flag = "--gtest_filter=" + filter;
  std::vector<char*> argv = {exe.data(), flag.data(), nullptr};
  const fs::path mark =
      fs::temp_directory_path() / ("toyrun_child_ran_" + std::to_string(getpid()));
  fs::remove(mark);
  env.push_back("TOYRUN_IMAGE_IO_CHILD=" + mark.string());
  for (char** e = environ; *e != nullptr; ++e) env.push_back(*e);
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), envp.data()) != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  const bool ran = fs::exists(mark);
  fs::remove(mark);
  if (!ran) return -2;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool is_child() { return std::getenv("TOYRUN_IMAGE_IO_CHILD") != nullptr; }

// A child test leaves this mark, so that a renamed child (a filter matching nothing, which
// gtest answers with exit 0) fails its parent instead of passing silently.
void mark_child_ran() {
  if (const char* path = std::getenv("TOYRUN_IMAGE_IO_CHILD")) std::ofstream(path) << "ran\n";
}

TEST(PngChild, PngNeverLoadsOpenImageIo) {
  if (!is_child()) GTEST_SKIP() << "runs inside PngPlugin.PngNeverLoadsOpenImageIo";
  mark_child_ran();
  std::string p =
      (fs::temp_directory_path() / ("toyrun_child_" + std::to_string(getpid()) + ".png")).string();
  ASSERT_TRUE(write_image(p, pattern_rgba8(8, 8)).ok());
  ASSERT_TRUE(read_image(p).ok());
  fs::remove(p);
  EXPECT_FALSE(oiio_plugin_loaded());
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) EXPECT_EQ(line.find("OpenImageIO"), std::string::npos) << line;
}

TEST(PngChild, MissingPluginIsReported) {
  if (!is_child()) GTEST_SKIP() << "runs inside PngPlugin.MissingPluginIsReported";
  mark_child_ran();
  std::string p =
      (fs::temp_directory_path() / ("toyrun_child_" + std::to_string(getpid()) + ".jpg")).string();
  std::ofstream(p) << "x";
  Result<Image> jpg = read_image(p);
  fs::remove(p);
  ASSERT_FALSE(jpg.ok());
  const std::string& m = jpg.error().message;
  EXPECT_NE(m.find(p), std::string::npos) << m;
  EXPECT_NE(m.find("could not be loaded"), std::string::npos) << m;
  EXPECT_NE(m.find("/nonexistent/libtoyrun_oiio.so"), std::string::npos) << m;
  EXPECT_FALSE(oiio_plugin_loaded());
}

TEST(PngPlugin, PngNeverLoadsOpenImageIo) {
  if (is_child()) GTEST_SKIP();
  EXPECT_EQ(run_child("PngChild.PngNeverLoadsOpenImageIo", {}), 0);
}

TEST(PngPlugin, MissingPluginIsReported) {
  if (is_child()) GTEST_SKIP();
  EXPECT_EQ(run_child("PngChild.MissingPluginIsReported",
                      {"TOYRUN_OIIO_PLUGIN=/nonexistent/libtoyrun_oiio.so"}),
            0);
}

TEST(PngPlugin, AChildThatDoesNotRunFails) {
  if (is_child()) GTEST_SKIP();
  EXPECT_EQ(run_child("PngChild.NoSuchTest", {}), -2);
}

}  // namespace
}  // namespace toyrun
