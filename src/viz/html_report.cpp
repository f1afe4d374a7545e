#include "viscon/viz/html_report.h"

#include <algorithm>
#include <fstream>

#include "viscon/common/error.h"

namespace viscon {

namespace {

// Records errors from the first moment of parsing (capture phase: failed resource loads
// do not bubble), then reports each figure's rendered size once the page has loaded.
constexpr std::string_view kCheckScript = R"(<script>
window.__visconErrors = [];
window.addEventListener('error', function (e) {
  var what = e.message || ('failed to load ' + ((e.target && (e.target.src || e.target.href)) || 'a resource'));
  window.__visconErrors.push(what);
}, true);
window.addEventListener('unhandledrejection', function (e) { window.__visconErrors.push('unhandled rejection: ' + e.reason); });
window.addEventListener('load', function () {
  var out = {figures: [], errors: window.__visconErrors};
  document.querySelectorAll('figure.viscon-figure').forEach(function (f) {
    var d = f.querySelector('svg, img');
    var r = d ? d.getBoundingClientRect() : {width: 0, height: 0};
    out.figures.push({id: f.id, width: Math.round(r.width), height: Math.round(r.height)});
  });
  var pre = document.getElementById('viscon-browser-check');
  pre.textContent = JSON.stringify(out);
});
</script>
)";

constexpr std::string_view kStyle = R"(<style>
body { font-family: "DejaVu Sans", "Liberation Sans", Arial, sans-serif; color: #212529;
       max-width: 1100px; margin: 24px auto; padding: 0 16px; line-height: 1.45; }
h1 { font-size: 1.7em; margin-bottom: 0.2em; } h2 { margin-top: 1.8em; border-bottom: 1px solid #dee2e6; }
table { border-collapse: collapse; margin: 0.8em 0 1.2em; font-size: 0.92em; }
caption { caption-side: top; text-align: left; font-weight: bold; padding-bottom: 0.3em; }
th, td { border: 1px solid #ced4da; padding: 4px 9px; text-align: left; vertical-align: top; }
th { background: #f1f3f5; } tr:nth-child(even) td { background: #f8f9fa; }
figure.viscon-figure { margin: 1em 0 1.6em; }
figure.viscon-figure svg { display: block; max-width: 100%; height: auto; border: 1px solid #e9ecef; }
figcaption { font-size: 0.9em; color: #495057; margin-top: 0.4em; }
.viscon-note { color: #6c757d; } pre#viscon-browser-check { display: none; }
</style>
)";

bool validId(const std::string& id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_';
  });
}

// Replaces every `pattern` in `text` by `pattern` followed by `insert`.
std::string insertAfter(std::string text, std::string_view pattern, std::string_view insert) {
  std::size_t at = 0;
  while ((at = text.find(pattern, at)) != std::string::npos) {
    at += pattern.size();
    text.insert(at, insert);
    at += insert.size();
  }
  return text;
}

}  // namespace

std::string escapeHtml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string inlineSvg(std::string_view svg, std::string_view prefix) {
  std::string s(svg);
  if (s.rfind("<?xml", 0) == 0) {
    const std::size_t end = s.find("?>");
    s.erase(0, end == std::string::npos ? s.size() : end + 2);
    while (!s.empty() && (s.front() == '\n' || s.front() == '\r')) s.erase(0, 1);
  }
  const std::string p = std::string(prefix) + "-";
  s = insertAfter(std::move(s), " id=\"", p);
  s = insertAfter(std::move(s), "href=\"#", p);  // href and xlink:href
  s = insertAfter(std::move(s), "url(#", p);
  return s;
}

HtmlReport::HtmlReport(std::string title, bool browser_check)
    : title_(std::move(title)), browser_check_(browser_check) {}

// Appends an element `<tag attributes>text</tag>`; appending piece by piece (rather than
// "literal" + string) also avoids a GCC 12 -Wrestrict false positive.
void HtmlReport::heading(const std::string& text, int level, const std::string& id) {
  const char digit = static_cast<char>('0' + std::clamp(level, 1, 4));
  body_.append("<h").push_back(digit);
  if (!id.empty()) body_.append(" id=\"").append(escapeHtml(id)).append("\"");
  body_.append(">").append(escapeHtml(text)).append("</h").push_back(digit);
  body_.append(">\n");
}

void HtmlReport::paragraph(const std::string& text) {
  body_.append("<p>").append(escapeHtml(text)).append("</p>\n");
}

void HtmlReport::rawHtml(const std::string& html) {
  body_.append(html).append("\n");
}

void HtmlReport::table(const HtmlTable& t) {
  body_.append("<table>\n");
  if (!t.caption.empty())
    body_.append("<caption>").append(escapeHtml(t.caption)).append("</caption>\n");
  if (!t.header.empty()) {
    body_.append("<tr>");
    for (const std::string& h : t.header)
      body_.append("<th>").append(escapeHtml(h)).append("</th>");
    body_.append("</tr>\n");
  }
  for (const auto& row : t.rows) {
    body_.append("<tr>");
    for (const HtmlCell& c : row) {
      body_.append("<td");
      if (!c.key.empty()) body_.append(" data-key=\"").append(escapeHtml(c.key)).append("\"");
      if (!c.value.empty()) body_.append(" data-value=\"").append(escapeHtml(c.value)).append("\"");
      body_.append(">").append(escapeHtml(c.text)).append("</td>");
    }
    body_.append("</tr>\n");
  }
  body_.append("</table>\n");
}

void HtmlReport::figure(const Canvas& canvas, const std::string& id, const std::string& caption) {
  figureSvg(canvas.svg(), id, caption);
}

void HtmlReport::figureSvg(const std::string& svg, const std::string& id,
                           const std::string& caption) {
  if (!validId(id))
    throw InputError("report figure id '" + id + "': expected letters, digits, '-' or '_'");
  if (std::find(figure_ids_.begin(), figure_ids_.end(), id) != figure_ids_.end())
    throw InputError("report figure id '" + id + "': already used");
  figure_ids_.push_back(id);
  body_ += "<figure class=\"viscon-figure\" id=\"" + id + "\">\n";
  body_ += inlineSvg(svg, id);
  if (!caption.empty()) body_ += "<figcaption>" + escapeHtml(caption) + "</figcaption>\n";
  body_ += "</figure>\n";
}

std::string HtmlReport::html() const {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<title>" + escapeHtml(title_) + "</title>\n";
  if (browser_check_) out += kCheckScript;
  out += kStyle;
  out += "</head>\n<body>\n";
  out += body_;
  if (browser_check_) out += "<pre id=\"viscon-browser-check\"></pre>\n";
  out += "</body>\n</html>\n";
  return out;
}

void HtmlReport::write(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot open for writing the HTML report");
  const std::string text = html();
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw InputError(path + ": cannot write the HTML report");
}

}  // namespace viscon
