#include "toyrun/contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "toyrun/clock.hpp"
#include "toyrun/image_io.hpp"
#include "toyrun/session.hpp"
#include "toyrun/strict_number.hpp"

namespace toyrun {
namespace {

struct Glyph {
  char c;
  std::array<uint8_t, kGlyphHeight> rows;  // bit 4 is the leftmost column
};

constexpr Glyph kFont[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
    {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
    {'#', {0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
    {'s', {0x00, 0x00, 0x0E, 0x10, 0x0E, 0x01, 0x1E}},
    {'f', {0x06, 0x09, 0x08, 0x1C, 0x08, 0x08, 0x08}},
    {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
    {' ', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},
};
constexpr std::array<uint8_t, kGlyphHeight> kBox = {0x1F, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1F};
constexpr std::array<uint8_t, 4> kSheetBackground = {32, 32, 32, 255};

const std::array<uint8_t, kGlyphHeight>& glyph(char c) {
  for (const Glyph& g : kFont) {
    if (g.c == c) return g.rows;
  }
  return kBox;
}

void fill(Image& image, int x0, int y0, int w, int h, std::array<uint8_t, 4> color) {
  for (int y = std::max(0, y0); y < std::min(image.height, y0 + h); ++y) {
    uint8_t* row = image.row(y);
    for (int x = std::max(0, x0); x < std::min(image.width, x0 + w); ++x) {
      std::memcpy(row + 4 * x, color.data(), 4);
    }
  }
}

}  // namespace

std::vector<int> FrameSteps::frames() const {
  std::vector<int> out;
  for (int64_t f = first; f <= last; f += step) out.push_back(static_cast<int>(f));
  return out;
}

Result<FrameSteps> parse_frame_steps(const std::string& text) {
  const auto bad = [&] {
    return make_error(ErrorKind::kUsage, text +
                                             ": expected FIRST:LAST[:STEP] with 0 <= FIRST <= "
                                             "LAST <= " +
                                             std::to_string(kMaxFrameIndex) + " and STEP >= 1");
  };
  const size_t a = text.find(':');
  if (a == std::string::npos) return bad();
  const size_t b = text.find(':', a + 1);
  const std::string_view all(text);
  auto first = parse_integer(all.substr(0, a), 0, kMaxFrameIndex);
  auto last = parse_integer(
      all.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1), 0, kMaxFrameIndex);
  auto step = b == std::string::npos ? Result<int64_t>(int64_t{1})
                                     : parse_integer(all.substr(b + 1), 1, kMaxFrameIndex);
  if (!first || !last || !step || *last < *first) return bad();
  return FrameSteps{static_cast<int>(*first), static_cast<int>(*last), static_cast<int>(*step)};
}

Result<SheetLayout> sheet_layout(int tiles, int tile_width, int tile_height) {
  SheetLayout l;
  l.columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(tiles)))));
  l.rows = std::max(1, (tiles + l.columns - 1) / l.columns);
  l.tile_width = tile_width;
  l.tile_height = tile_height;
  l.font_scale = tile_width >= 240 ? 2 : 1;
  l.label_height = kGlyphHeight * l.font_scale + 4;
  const int64_t w = static_cast<int64_t>(l.columns) * tile_width;
  const int64_t h = static_cast<int64_t>(l.rows) * (tile_height + l.label_height);
  if (w > kMaxSheetSide || h > kMaxSheetSide) {
    return make_error(ErrorKind::kUsage,
                      std::to_string(tiles) + " tiles of " + std::to_string(tile_width) + "x" +
                          std::to_string(tile_height) + " make a sheet of " + std::to_string(w) +
                          "x" + std::to_string(h) + ", more than " + std::to_string(kMaxSheetSide) +
                          " a side: use a larger step or a smaller TargetOptions.width/height");
  }
  return l;
}

std::string sheet_label(int frame, double time) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "#%d %.3fs", frame, time);
  return buf;
}

int text_width(const std::string& text, int scale) {
  if (text.empty()) return 0;
  return (static_cast<int>(text.size()) * kGlyphAdvance - 1) * scale;
}

void draw_text(Image& image, int x, int y, const std::string& text, int scale,
               std::array<uint8_t, 4> color) {
  for (size_t i = 0; i < text.size(); ++i) {
    const auto& rows = glyph(text[i]);
    const int gx = x + static_cast<int>(i) * kGlyphAdvance * scale;
    for (int r = 0; r < kGlyphHeight; ++r) {
      for (int c = 0; c < kGlyphWidth; ++c) {
        if (rows[r] & (0x10 >> c)) fill(image, gx + c * scale, y + r * scale, scale, scale, color);
      }
    }
  }
}

Image make_sheet(const SheetLayout& layout) {
  Image sheet = Image::make(layout.width(), layout.height(), PixelFormat::kRGBA8);
  fill(sheet, 0, 0, sheet.width, sheet.height, kSheetBackground);
  return sheet;
}

void place_tile(Image& sheet, const SheetLayout& layout, int k, const Image& tile,
                const std::string& label) {
  const int x0 = layout.tile_x(k), y0 = layout.tile_y(k);
  const int w = std::min(tile.width, layout.tile_width),
            h = std::min(tile.height, layout.tile_height);
  for (int y = 0; y < h; ++y) {
    std::memcpy(sheet.row(y0 + y) + 4 * static_cast<size_t>(x0), tile.row(y),
                4 * static_cast<size_t>(w));
  }
  // The label, clipped to its own strip: a long one never spills into the next tile.
  Image strip = Image::make(layout.tile_width, layout.label_height, PixelFormat::kRGBA8);
  fill(strip, 0, 0, strip.width, strip.height, kSheetBackground);
  draw_text(strip, 2, 2, label, layout.font_scale);
  for (int y = 0; y < strip.height; ++y) {
    std::memcpy(sheet.row(y0 + layout.tile_height + y) + 4 * static_cast<size_t>(x0), strip.row(y),
                strip.row_bytes());
  }
}

Result<ContactSheetStats> render_contact_sheet(const RenderSpec& spec_in, const FrameSteps& steps,
                                               const std::string& path) {
  const auto t_start = Clock::now();
  if (spec_in.target.float_target) {
    return make_error(ErrorKind::kUsage,
                      "a contact sheet is a PNG (RGBA8): no TargetOptions.float_target");
  }
  if (!path.ends_with(".png")) {
    return make_error(ErrorKind::kUsage, path + ": a contact sheet is written as .png");
  }
  RenderSpec spec = spec_in;
  spec.frames = FrameRange{steps.first, steps.last};
  spec.frame.reset();
  spec.time.reset();
  if (Status s = check_frame_inputs(spec); !s) return std::move(s).error();
  if (Status s = check_output_path(path); !s) return std::move(s).error();
  const std::vector<int> frames = steps.frames();
  auto layout =
      sheet_layout(static_cast<int>(frames.size()), spec.target.width, spec.target.height);
  if (!layout) return std::move(layout).error();

  ContactSheetStats st;
  auto scene = load_spec_scene(spec);
  if (!scene) return std::move(scene).error();
  st.warnings = scene->warnings;
  auto session = Session::open(spec.context);
  if (!session) return std::move(session).error();
  Renderer& renderer = session->renderer();
  auto report = renderer.load(*scene, spec.timeout_s);
  if (!report) return std::move(report).error();
  st.warnings.insert(st.warnings.end(), report->warnings.begin(), report->warnings.end());
  if (Status s = renderer.set_target(spec.target); !s) return std::move(s).error();
  auto simulated = simulate_frames_before(renderer, spec);
  if (!simulated) return std::move(simulated).error();
  st.frames_simulated = *simulated;
  // Buffers that read their last frame make every frame between two tiles part of the history.
  const bool history = renderer.usage().feedback;

  Image sheet = make_sheet(*layout);
  Image tile;
  for (size_t k = 0; k < frames.size(); ++k) {
    if (history && k > 0) {
      for (int f = frames[k - 1] + 1; f < frames[k]; ++f) {
        apply_frame_keyboard(renderer, spec, f);
        if (Status s = renderer.simulate(frame_input(spec, f), spec.timeout_s); !s) {
          return std::move(s).error();
        }
        ++st.frames_simulated;
      }
    }
    const FrameInput input = frame_input(spec, frames[k]);
    auto t0 = Clock::now();
    apply_frame_keyboard(renderer, spec, frames[k]);
    if (Status s = renderer.draw(input, spec.timeout_s); !s) return std::move(s).error();
    if (Status s = renderer.read_pixels_into(PixelFormat::kRGBA8, tile); !s) {
      return std::move(s).error();
    }
    st.draw_ms += ms_since(t0);
    ++st.frames_drawn;
    place_tile(sheet, *layout, static_cast<int>(k), tile,
               sheet_label(frames[k], input.timing.time));
  }
  auto t0 = Clock::now();
  if (Status s = write_image(path, sheet); !s) return std::move(s).error();
  st.encode_ms = ms_since(t0);
  st.tiles = static_cast<int>(frames.size());
  st.width = sheet.width;
  st.height = sheet.height;
  st.total_ms = ms_since(t_start);
  return st;
}

}  // namespace toyrun
