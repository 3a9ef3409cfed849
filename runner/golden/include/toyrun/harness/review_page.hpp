// The review page of a golden run: a static HTML page (no server; it works from file://) with
// one row per case, failures first, each failure with its actual image, golden and heatmap, an
// A/B flip, a nearest-neighbour zoom that reads the pixel under the cursor in both images, the
// command that updates the golden, and filters by status and by name. Written by
// `toyrun test --html DIR`, `toyrun report html REPORT.json -o DIR` and `toyrun compare --html`.
//
// DIR/index.html, DIR/review.css and DIR/review.js (runner/harness/review/, built in), and per
// case with images DIR/img/N/{actual,golden,diff}.png plus DIR/img/N/pixels.js (the same PNGs
// as data: URLs, which the zoom reads: a canvas that drew a file:// image cannot be read). The
// images are copied (EXR and other formats converted to 8-bit PNG, clamped to [0, 1]), so the
// folder is self-contained and can be archived or moved as a whole.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "toyrun/image.hpp"
#include "toyrun/result.hpp"

namespace toyrun {

// An image of a case: a file to copy (or convert), or pixels already in memory (compare's
// heatmap). Neither: the case has no such image.
struct ReviewImage {
  std::string path;
  std::optional<Image> pixels;

  bool present() const { return !path.empty() || pixels.has_value(); }
};

struct ReviewCheck {
  std::string text;  // "rmse 0.01902 > max 0.01", as the summary table writes it
  bool ok = true;
};

struct ReviewCase {
  std::string name;
  std::string result = "error";  // pass, fail, error, updated (the report's words)
  double time_ms = 0;
  std::string headline;  // the failed check, or the first message; for a pass the worst check
  std::vector<std::string> messages;
  std::vector<ReviewCheck> checks;
  ReviewImage actual, golden, diff;
  std::string update_command;  // empty: none
};

struct ReviewPage {
  std::string title = "toyrun review";
  std::string summary;  // one line: counts, wall time, where the report came from
  std::vector<ReviewCase> cases;
};

// The cases of a `toyrun test --json` report (golden_report.cpp). Image paths come from each
// case's "artifacts_relative" (relative to the report's folder) or, in reports without it, from
// "artifacts" as written (relative to the folder the run was started in). `report_path` names
// the file in errors and locates the relative paths. Errors: ErrorKind::kInput naming the file
// and the field.
Result<ReviewPage> review_from_report_json(const std::string& json_text,
                                           const std::string& report_path);

// The page's HTML alone, the cases in the order given. `image_dirs[i]` is the folder (relative
// to the page) of case i's images, empty when it has none. Every text is HTML-escaped.
std::string review_html(const ReviewPage& page, const std::vector<std::string>& image_dirs);

struct ReviewWriteResult {
  int cases = 0, images = 0;
  std::vector<std::string> warnings;  // images that could not be read: the page says so too
};

// Writes the page into `out_dir` (created if needed; files are written atomically). A missing
// or unreadable image is a warning and a note on the page, not an error; an unwritable folder is
// an error naming it.
Result<ReviewWriteResult> write_review_page(const ReviewPage& page, const std::string& out_dir);

// The order write_review_page puts the cases in: fail, error, updated, pass, each group in the
// given order. Indices into page.cases.
std::vector<size_t> review_order(const ReviewPage& page);

std::string html_escape(const std::string& text);
// One word for a POSIX shell: as it is when it holds only safe characters, else single-quoted
// (' written as '\''). The update commands of the report and the page use it.
std::string shell_quote(const std::string& s);
std::string base64_encode(const std::string& bytes);

}  // namespace toyrun
