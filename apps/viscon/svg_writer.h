// A minimal SVG document builder for the command line's pictures. Coordinates are SVG user
// units (x right, y down).
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "viscon/common/types.h"

namespace viscon::app {

class SvgWriter {
 public:
  SvgWriter(double width, double height);

  void line(const Vec2& a, const Vec2& b, const std::string& stroke, double width,
            const std::string& dash = "");
  void polyline(const std::vector<Vec2>& points, const std::string& stroke, double width);
  void polygon(const std::vector<Vec2>& points, const std::string& fill, double opacity,
               const std::string& stroke = "none");
  void circle(const Vec2& c, double r, const std::string& fill);
  void text(const Vec2& at, const std::string& text, double size,
            const std::string& fill = "#222", const std::string& anchor = "start");

  /// The complete document.
  std::string str() const;
  /// Writes the document; throws InputError when the file cannot be written.
  void save(const std::string& path) const;

 private:
  double width_, height_;
  std::ostringstream body_;
};

}  // namespace viscon::app
