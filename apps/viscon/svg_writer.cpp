#include "svg_writer.h"

#include <fstream>

#include "viscon/common/error.h"

namespace viscon::app {

namespace {
std::string escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}
std::string points(const std::vector<Vec2>& pts) {
  std::ostringstream s;
  for (const Vec2& p : pts) s << p.x() << ',' << p.y() << ' ';
  return s.str();
}
}  // namespace

SvgWriter::SvgWriter(double width, double height) : width_(width), height_(height) {
  body_.precision(6);
}

void SvgWriter::line(const Vec2& a, const Vec2& b, const std::string& stroke, double width,
                     const std::string& dash) {
  body_ << "<line x1=\"" << a.x() << "\" y1=\"" << a.y() << "\" x2=\"" << b.x() << "\" y2=\""
        << b.y() << "\" stroke=\"" << stroke << "\" stroke-width=\"" << width << '"';
  if (!dash.empty()) body_ << " stroke-dasharray=\"" << dash << '"';
  body_ << "/>\n";
}

void SvgWriter::polyline(const std::vector<Vec2>& pts, const std::string& stroke,
                         double width) {
  body_ << "<polyline points=\"" << points(pts) << "\" fill=\"none\" stroke=\"" << stroke
        << "\" stroke-width=\"" << width << "\"/>\n";
}

void SvgWriter::polygon(const std::vector<Vec2>& pts, const std::string& fill, double opacity,
                        const std::string& stroke) {
  body_ << "<polygon points=\"" << points(pts) << "\" fill=\"" << fill << "\" fill-opacity=\""
        << opacity << "\" stroke=\"" << stroke << "\"/>\n";
}

void SvgWriter::circle(const Vec2& c, double r, const std::string& fill) {
  body_ << "<circle cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" r=\"" << r << "\" fill=\""
        << fill << "\"/>\n";
}

void SvgWriter::text(const Vec2& at, const std::string& t, double size, const std::string& fill,
                     const std::string& anchor) {
  body_ << "<text x=\"" << at.x() << "\" y=\"" << at.y() << "\" font-family=\"sans-serif\" "
        << "font-size=\"" << size << "\" fill=\"" << fill << "\" text-anchor=\"" << anchor
        << "\">" << escape(t) << "</text>\n";
}

std::string SvgWriter::str() const {
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ << "\" height=\""
    << height_ << "\" viewBox=\"0 0 " << width_ << ' ' << height_ << "\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << body_.str() << "</svg>\n";
  return s.str();
}

void SvgWriter::save(const std::string& path) const {
  std::ofstream f(path);
  if (!f) throw InputError("output file '" + path + "': cannot be opened for writing");
  f << str();
  if (!f) throw InputError("output file '" + path + "': write failed");
}

}  // namespace viscon::app
