// A self-contained HTML report (DESIGN §9): headings, text, tables and figures inlined as
// SVG, in one file with no external resources.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "viscon/viz/canvas.h"

namespace viscon {

/// One table cell: its text (escaped when written) and an optional machine-readable key
/// and value, written as the cell's `data-key` and `data-value` attributes so that tests
/// and scripts can find a number at full precision without parsing the layout.
struct HtmlCell {
  HtmlCell(std::string t = {}) : text(std::move(t)) {}  // NOLINT: a cell from its text
  HtmlCell(const char* t) : text(t) {}                  // NOLINT
  HtmlCell(std::string t, std::string k, std::string v = {})
      : text(std::move(t)), key(std::move(k)), value(std::move(v)) {}
  std::string text;
  std::string key;
  std::string value;
};

struct HtmlTable {
  std::string caption;  ///< empty: none
  std::vector<std::string> header;
  std::vector<std::vector<HtmlCell>> rows;
};

/// Builds the page in order of the calls and writes it as one HTML5 file. Figures are
/// Cairo's SVG documents inlined into the page; since every figure's glyphs and clip
/// paths carry the same generated ids, each figure's ids are prefixed with its own figure
/// id so that references resolve inside their figure only.
///
/// With the browser check on (default), the page carries a short script that records
/// script errors and failed loads from the start of parsing, and after the load event
/// writes {"figures": [{"id", "width", "height"}...], "errors": [...]} (rendered CSS
/// pixels of each figure's drawing) as JSON into `<pre id="viscon-browser-check">`, so a
/// headless browser's DOM dump shows what was rendered.
class HtmlReport {
 public:
  explicit HtmlReport(std::string title, bool browser_check = true);

  /// A heading of `level` 1–4 (clamped) with an anchor id (empty: none).
  void heading(const std::string& text, int level = 2, const std::string& id = {});
  /// A paragraph of plain text (escaped).
  void paragraph(const std::string& text);
  /// Markup written as it is (trusted: the caller escapes what it interpolates).
  void rawHtml(const std::string& html);
  void table(const HtmlTable& table);
  /// The canvas's SVG inlined in a <figure> with `id` (letters, digits, '-' and '_' only,
  /// unique in the report: InputError otherwise) and a caption (escaped).
  void figure(const Canvas& canvas, const std::string& id, const std::string& caption);
  /// The same for an SVG document given as text.
  void figureSvg(const std::string& svg, const std::string& id, const std::string& caption);

  /// Number of figures added.
  std::size_t figureCount() const { return figure_ids_.size(); }
  /// The whole page.
  std::string html() const;
  /// Writes html() to `path` (InputError naming it when it cannot be written).
  void write(const std::string& path) const;

 private:
  std::string title_;
  bool browser_check_;
  std::string body_;
  std::vector<std::string> figure_ids_;
};

/// `text` with &, <, >, " and ' replaced by character references.
std::string escapeHtml(std::string_view text);
/// `svg` ready to inline in HTML: the XML declaration removed, every `id="X"` renamed
/// `id="PREFIX-X"` and every reference to it (`href="#X"`, `url(#X)`) renamed with it.
std::string inlineSvg(std::string_view svg, std::string_view prefix);

}  // namespace viscon
