#include "viscon/viz/canvas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "viscon/common/error.h"
#include "viz/png_probe.h"
#include "viz/svg_probe.h"
#include "viz/test_paths.h"

namespace viscon {
namespace {

using test::colourDistance;
using test::countOf;
using test::PngProbe;

std::string outPath(const std::string& name) { return test::outPath("viscon_viz_canvas_test", name); }

// A 4 m x 2 m world on a 420 x 220 point page with 10-point margins: 100 points/m.
Canvas makeCanvas() {
  Canvas c(PageTransform(Box(Vec2(0, 0), Vec2(4, 2)), 420, 220, Margins{10, 10, 10, 10}));
  c.setScaleBar(false);
  return c;
}

const Color kRed = Color::hex(0xd62828);
const Color kBlue = Color::hex(0x1d3557);
const Color kGreen = Color::hex(0x2b9348);
const Color kWhite = Color::hex(0xffffff);

// Pixel of world point w in a PNG written at `ppp` pixels per point.
PngProbe::Rgba sample(const PngProbe& png, const Canvas& c, const Vec2& w, double ppp) {
  const Vec2 p = c.transform().toPage(w) * ppp;
  return png.pixel(int(p.x()), int(p.y()));
}

TEST(Canvas, SvgAndPngComeFromTheSameCommands) {
  Canvas c = makeCanvas();
  // A square with a square hole (even-odd), a disc, a line and a cone.
  c.polygon(
      std::vector<std::vector<Vec2>>{
          {Vec2(0.2, 0.2), Vec2(1.8, 0.2), Vec2(1.8, 1.8), Vec2(0.2, 1.8)},
          {Vec2(0.7, 0.7), Vec2(1.3, 0.7), Vec2(1.3, 1.3), Vec2(0.7, 1.3)}},
      Style::filled(kRed));
  c.circle(Vec2(3, 1), 0.5, Style::filled(kBlue));
  c.line(Vec2(2.1, 0.1), Vec2(2.1, 1.9), Style::stroked(kGreen, 4));
  c.cone(Vec2(2.3, 0.2), Vec2(1, 0), 0.3, 0.4, Style::filled(kGreen));
  EXPECT_EQ(c.commandCount(), 4u);

  const std::string svg_path = outPath("same.svg"), png_path = outPath("same.png");
  c.writeSvg(svg_path);
  c.writePng(png_path, 2.0);

  // SVG: the page size in points, one shape per command plus the white page, the fills
  // (not the line) with the even-odd rule, and balanced tags.
  const std::string svg = test::readText(svg_path);
  EXPECT_NE(svg.find("width=\"420pt\" height=\"220pt\""), std::string::npos);
  EXPECT_EQ(test::countShapes(svg), 1 + 4);
  EXPECT_EQ(countOf(svg, "fill-rule:evenodd"), 3);
  EXPECT_TRUE(test::tagsBalanced(svg));
  EXPECT_NE(svg.rfind("</svg>"), std::string::npos);

  // PNG: 2 pixels per point, and the colours at the shapes' positions.
  const PngProbe png(png_path);
  EXPECT_EQ(png.width(), 840);
  EXPECT_EQ(png.height(), 440);
  EXPECT_EQ(c.pngSize(2.0), std::make_pair(840, 440));
  EXPECT_LE(colourDistance(sample(png, c, Vec2(0.4, 1.0), 2), kRed), 2);     // ring
  EXPECT_LE(colourDistance(sample(png, c, Vec2(1.0, 1.0), 2), kWhite), 2);   // the hole
  EXPECT_LE(colourDistance(sample(png, c, Vec2(3.0, 1.0), 2), kBlue), 2);    // disc centre
  EXPECT_LE(colourDistance(sample(png, c, Vec2(3.0, 1.45), 2), kBlue), 2);   // inside r
  EXPECT_LE(colourDistance(sample(png, c, Vec2(3.0, 1.56), 2), kWhite), 2);  // outside r
  EXPECT_LE(colourDistance(sample(png, c, Vec2(2.1, 1.0), 2), kGreen), 2);   // line
  EXPECT_LE(colourDistance(sample(png, c, Vec2(2.6, 0.2), 2), kGreen), 2);   // cone axis
  EXPECT_LE(colourDistance(sample(png, c, Vec2(2.6, 0.42), 2), kWhite), 2);  // beyond 0.3 rad
}

TEST(Canvas, TranslucentFillsCompositeOverTheBackground) {
  Canvas c = makeCanvas();
  const Color fill = Color::hex(0x2a9d8f, 0.3);
  c.circle(Vec2(1, 1), 0.5, Style::filled(fill));
  const std::string png_path = outPath("alpha.png");
  c.writePng(png_path, 1.0);
  const PngProbe png(png_path);
  EXPECT_LE(colourDistance(sample(png, c, Vec2(1, 1), 1), fill.over(kWhite)), 2);
}

TEST(Canvas, LayersOrderThePaintingNotTheCalls) {
  Canvas c = makeCanvas();
  c.setLayer(layer::kMarkers);
  c.circle(Vec2(1, 1), 0.3, Style::filled(kBlue));
  c.setLayer(layer::kBackground);
  c.polygon({Vec2(0.5, 0.5), Vec2(1.5, 0.5), Vec2(1.5, 1.5), Vec2(0.5, 1.5)}, Style::filled(kRed));
  const std::string png_path = outPath("layers.png");
  c.writePng(png_path, 1.0);
  const PngProbe png(png_path);
  // The disc was drawn first but lies on the higher layer, so it is on top.
  EXPECT_LE(colourDistance(sample(png, c, Vec2(1, 1), 1), kBlue), 2);
  EXPECT_LE(colourDistance(sample(png, c, Vec2(0.6, 0.6), 1), kRed), 2);
}

TEST(Canvas, TextArrowsLegendTitleAndScaleBarAreDrawnAsPaths) {
  Canvas c = makeCanvas();
  c.text(Vec2(1, 1), "A", TextStyle{});  // halo + glyphs: 2 paths
  TextStyle no_halo;
  no_halo.halo = 0;
  c.text(Vec2(2, 1), "c*", no_halo, "init");                            // one path for both runs
  c.arrow(Vec2(0.5, 0.5), Vec2(1.5, 0.5), Style::stroked(kBlue, 1.5));  // shaft + head
  const std::string plain = outPath("text.svg");
  c.writeSvg(plain);
  EXPECT_EQ(test::countShapes(test::readText(plain)), 1 + 5);

  c.addLegendEntry({"obstacle", Style::filled(kRed), LegendSymbol::kSwatch});
  c.addLegendEntry({"obstacle", Style::filled(kBlue), LegendSymbol::kSwatch});  // repeated
  c.addLegendEntry({"ray", Style::stroked(kGreen), LegendSymbol::kLine});
  EXPECT_EQ(c.legend().size(), 2u);
  c.setTitle("title");
  c.setScaleBar(true);
  const std::string decorated = outPath("decorated.svg");
  c.writeSvg(decorated);
  // + legend box 1, 2 symbols, 2 labels (no halo) + scale bar 1 and its label 2; the title
  // needs 20 points of top margin, and this page has 10.
  EXPECT_EQ(test::countShapes(test::readText(decorated)), 1 + 5 + 5 + 3);
  Canvas titled(PageTransform(Box(Vec2(0, 0), Vec2(4, 2)), 420, 240, Margins{10, 10, 30, 10}));
  titled.setScaleBar(false);
  titled.setTitle("title");
  titled.writeSvg(decorated);
  EXPECT_EQ(test::countShapes(test::readText(decorated)), 1 + 1);
  EXPECT_DOUBLE_EQ(c.scaleBarLength(), 1.0);  // 4 m wide: 1 m is in [0.4, 1]
}

TEST(Canvas, WriteErrorsNameThePath) {
  Canvas c = makeCanvas();
  c.line(Vec2(0, 0), Vec2(1, 1), Style::stroked(kBlue));
  const std::string bad = "/nonexistent-folder/x/picture.svg";
  try {
    c.writeSvg(bad);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(c.writePng("/nonexistent-folder/x/picture.png"), InputError);
  EXPECT_THROW(c.writePng(outPath("zero.png"), 0.0), InputError);
}

TEST(Canvas, RejectsDegenerateCones) {
  Canvas c = makeCanvas();
  EXPECT_THROW(c.cone(Vec2(0, 0), Vec2(0, 0), 0.2, 1, Style::filled(kRed)), InputError);
  EXPECT_THROW(c.cone(Vec2(0, 0), Vec2(1, 0), std::numbers::pi, 1, Style::filled(kRed)),
               InputError);
  EXPECT_THROW(c.cone(Vec2(0, 0), Vec2(1, 0), 0.2, 0, Style::filled(kRed)), InputError);
}

}  // namespace
}  // namespace viscon
