// A contact sheet: frames FIRST, FIRST+STEP, ... <= LAST of a sequence drawn as a grid of tiles,
// each with its frame index and time stamp in a strip below it (a built-in 5x7 bitmap font).
// The tiles are the frames' pixels unchanged: tile k equals the single render of its frame.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "toyrun/image.hpp"
#include "toyrun/render_spec.hpp"
#include "toyrun/result.hpp"

namespace toyrun {

struct FrameSteps {
  int first = 0, last = 0, step = 1;  // inclusive; step >= 1
  std::vector<int> frames() const;    // first, first + step, ... <= last
};
// "A:B:STEP" or "A:B" (step 1), 0 <= A <= B <= kMaxFrameIndex, 1 <= STEP. Errors name the text.
Result<FrameSteps> parse_frame_steps(const std::string& text);

inline constexpr int kMaxSheetSide = 16384;  // either side of the sheet, in pixels

struct SheetLayout {
  int columns = 1, rows = 1;
  int tile_width = 0, tile_height = 0;
  int label_height = 0;  // the strip below each tile
  int font_scale = 1;
  int width() const { return columns * tile_width; }
  int height() const { return rows * (tile_height + label_height); }
  // The top-left pixel of tile k.
  int tile_x(int k) const { return (k % columns) * tile_width; }
  int tile_y(int k) const { return (k / columns) * (tile_height + label_height); }
};
// A near-square grid (columns = ceil(sqrt(tiles))) of tiles of the given size. A sheet wider or
// taller than kMaxSheetSide is ErrorKind::kUsage naming the sizes.
Result<SheetLayout> sheet_layout(int tiles, int tile_width, int tile_height);

// "#12 0.200s": the frame index and its iTime.
std::string sheet_label(int frame, double time);

// The built-in font: 5x7 glyphs for digits, '.', ':', '#', '-', '+', 's', 'f', 'e' and space
// (other characters draw as a box). Draws white text with its top-left corner at (x, y),
// clipped to the image; `image` is RGBA8.
inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;
void draw_text(Image& image, int x, int y, const std::string& text, int scale,
               std::array<uint8_t, 4> color = {255, 255, 255, 255});
int text_width(const std::string& text, int scale);

// A sheet of `layout`'s size, dark grey where no tile or text is.
Image make_sheet(const SheetLayout& layout);
// Copies `tile` (RGBA8, the layout's tile size) into slot k and writes its label below it.
void place_tile(Image& sheet, const SheetLayout& layout, int k, const Image& tile,
                const std::string& label);

struct ContactSheetStats {
  int tiles = 0, frames_drawn = 0, frames_simulated = 0;
  int width = 0, height = 0;
  double total_ms = 0, draw_ms = 0, encode_ms = 0;
  std::vector<Diagnostic> warnings;
};

// `toyrun render --contact-sheet`: loads spec.shader, draws `steps` with the spec's fixed
// timestep (a scene whose buffers carry state also runs the frames between the tiles, buffers
// only) and writes the sheet to `path` (a .png, atomically). spec.frames and spec.frame are
// ignored; a float target is ErrorKind::kUsage.
Result<ContactSheetStats> render_contact_sheet(const RenderSpec& spec, const FrameSteps& steps,
                                               const std::string& path);

}  // namespace toyrun
