// Test helper: light structural checks of an SVG document written by Cairo.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace viscon::test {

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Occurrences of `needle` in `text`.
inline int countOf(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size()))
    ++n;
  return n;
}

/// Filled or stroked shapes: <path> and <rect> elements (Cairo writes a pixel-aligned
/// rectangle, such as the page background of a whole-point page, as a <rect>).
inline int countShapes(const std::string& svg) {
  return countOf(svg, "<path") + countOf(svg, "<rect");
}

/// True when every '<' opens a tag closed by '>', and the elements opened (not self-closed
/// "<x/>", not "<?...?>") are closed in order: a minimal well-formedness check.
inline bool tagsBalanced(const std::string& svg) {
  std::string stack;  // names joined by '\n'
  std::size_t at = 0;
  while ((at = svg.find('<', at)) != std::string::npos) {
    const std::size_t end = svg.find('>', at);
    if (end == std::string::npos) return false;
    const std::string tag = svg.substr(at + 1, end - at - 1);
    at = end + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag.back() == '/') continue;
    const std::size_t name_end = tag.find_first_of(" \t\n/");
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      const std::size_t nl = stack.rfind('\n');
      const std::string top = nl == std::string::npos ? stack : stack.substr(nl + 1);
      if (top != name) return false;
      stack.erase(nl == std::string::npos ? 0 : nl);
    } else {
      if (!stack.empty()) stack.push_back('\n');
      stack.append(tag, 0, name_end);
    }
  }
  return stack.empty();
}

}  // namespace viscon::test
