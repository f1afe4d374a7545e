#include "viscon/viz/html_report.h"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

#include "viscon/common/error.h"
#include "viz/svg_probe.h"

namespace viscon {
namespace {

Canvas smallCanvas(const std::string& label) {
  Canvas c(PageTransform(Box(Vec2(0, 0), Vec2(2, 1)), 300, 160));
  c.setTitle(label);  // text: glyph symbols with generated ids
  c.polygon(std::vector<Vec2>{Vec2(0.2, 0.2), Vec2(1.8, 0.2), Vec2(1.0, 0.9)},
            Style::filled(Color::hex(0x4895ef)));
  return c;
}

std::vector<std::string> matches(const std::string& text, const std::regex& re) {
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1].str());
  return out;
}

TEST(HtmlReport, EscapesText) {
  EXPECT_EQ(escapeHtml("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
  HtmlReport r("T<1>");
  r.paragraph("x < y");
  const std::string html = r.html();
  EXPECT_NE(html.find("<title>T&lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<p>x &lt; y</p>"), std::string::npos);
}

TEST(HtmlReport, FigureIdsAreUniqueAndReferencesStayInTheirFigure) {
  HtmlReport r("two figures");
  r.figure(smallCanvas("first"), "figA", "first");
  r.figure(smallCanvas("second"), "figB", "second");
  EXPECT_EQ(r.figureCount(), 2u);
  const std::string html = r.html();
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  const std::vector<std::string> ids = matches(html, std::regex(" id=\"([^\"]+)\""));
  const std::set<std::string> unique(ids.begin(), ids.end());
  EXPECT_EQ(unique.size(), ids.size()) << "duplicate ids in the page";
  // Every id inside a figure's drawing carries its figure's prefix.
  int prefixed = 0;
  for (const std::string& id : ids) {
    if (id == "figA" || id == "figB" || id == "viscon-browser-check") continue;
    EXPECT_TRUE(id.rfind("figA-", 0) == 0 || id.rfind("figB-", 0) == 0) << id;
    ++prefixed;
  }
  EXPECT_GE(prefixed, 2);
  // References (Cairo writes them for clips and patterns) resolve inside their own figure.
  const std::size_t b_start = html.find("<figure class=\"viscon-figure\" id=\"figB\"");
  ASSERT_NE(b_start, std::string::npos);
  const std::string a_part = html.substr(0, b_start), b_part = html.substr(b_start);
  for (const auto& [part, prefix] :
       {std::pair{a_part, std::string("figA-")}, std::pair{b_part, std::string("figB-")}}) {
    for (const std::string& ref : matches(part, std::regex("(?:href=\"#|url\\(#)([^\")]+)"))) {
      EXPECT_TRUE(unique.count(ref)) << "dangling reference #" << ref;
      EXPECT_EQ(ref.rfind(prefix, 0), 0u) << ref;
    }
  }
  const std::size_t body = html.find("<body>"), body_end = html.find("</body>") + 7;
  EXPECT_TRUE(test::tagsBalanced(html.substr(body, body_end - body)));
}

TEST(HtmlReport, InlineSvgRenamesIdsAndReferences) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<svg><defs><g id=\"glyph0-1\"/></defs>"
      "<use xlink:href=\"#glyph0-1\"/><path clip-path=\"url(#clip1)\"/></svg>";
  EXPECT_EQ(inlineSvg(svg, "f"),
            "<svg><defs><g id=\"f-glyph0-1\"/></defs><use xlink:href=\"#f-glyph0-1\"/>"
            "<path clip-path=\"url(#f-clip1)\"/></svg>");
}

TEST(HtmlReport, TablesCarryKeysAndValues) {
  HtmlReport r("t", false);
  HtmlTable t;
  t.caption = "steps";
  t.header = {"a", "b"};
  t.rows = {{HtmlCell("1"), HtmlCell("2 steps", "plan.x.steps", "2")}};
  r.table(t);
  const std::string html = r.html();
  EXPECT_NE(html.find("<td data-key=\"plan.x.steps\" data-value=\"2\">2 steps</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<caption>steps</caption>"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);  // no browser check asked for
}

TEST(HtmlReport, BrowserCheckComesFirstAndPageIsSelfContained) {
  HtmlReport r("checked");
  r.figure(smallCanvas("x"), "fig1", "");
  const std::string html = r.html();
  const std::size_t script = html.find("<script>");
  ASSERT_NE(script, std::string::npos);
  EXPECT_LT(script, html.find("<style>"));
  EXPECT_NE(html.find("<pre id=\"viscon-browser-check\"></pre>"), std::string::npos);
  for (const char* external : {"src=\"http", "href=\"http", "<link", "<img", "@import"})
    EXPECT_EQ(html.find(external), std::string::npos) << external;
}

TEST(HtmlReport, RejectsBadAndRepeatedFigureIds) {
  HtmlReport r("ids");
  EXPECT_THROW(r.figureSvg("<svg/>", "has space", ""), InputError);
  EXPECT_THROW(r.figureSvg("<svg/>", "", ""), InputError);
  r.figureSvg("<svg/>", "ok-1", "");
  EXPECT_THROW(r.figureSvg("<svg/>", "ok-1", ""), InputError);
}

TEST(HtmlReport, WriteNamesAnUnwritablePath) {
  HtmlReport r("w");
  try {
    r.write("/nonexistent-folder/report.html");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/report.html"), std::string::npos);
  }
}

}  // namespace
}  // namespace viscon
