// PNG frames with the vision pipeline's extractions drawn on them, on OpenCV (imgproc,
// imgcodecs).
#include "viscon/vision/frame_overlay.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "viscon/common/error.h"

namespace viscon::vision {

namespace {
// Sub-pixel drawing: OpenCV's fixed-point coordinates with 4 fractional bits.
constexpr int kShift = 4;
cv::Point fixedPoint(const Vec2& uv) {
  return cv::Point(static_cast<int>(std::lround(uv.x() * (1 << kShift))),
                   static_cast<int>(std::lround(uv.y() * (1 << kShift))));
}
}  // namespace

void writeOverlayPng(const std::string& path, const ImageView& image, const Overlay& overlay) {
  image.validate("writeOverlayPng image");
  cv::Mat bgr;
  cv::cvtColor(cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb)),
               bgr, cv::COLOR_RGB2BGR);
  const cv::Scalar yellow(0, 255, 255), cyan(255, 255, 0), magenta(255, 0, 255),
      white(255, 255, 255);
  for (const Overlay::Line& l : overlay.lines)
    cv::line(bgr, fixedPoint(l.from), fixedPoint(l.to), cyan, 1, cv::LINE_AA, kShift);
  for (const Vec2& p : overlay.points)
    cv::circle(bgr, fixedPoint(p), 1 << kShift, cyan, cv::FILLED, cv::LINE_AA, kShift);
  for (const Vec2& p : overlay.targets) {
    const Vec2 d(5, 5);
    cv::rectangle(bgr, fixedPoint(p - d), fixedPoint(p + d), magenta, 1, cv::LINE_AA, kShift);
  }
  for (const Vec2& p : overlay.markers) {
    cv::circle(bgr, fixedPoint(p), 9 << kShift, yellow, 1, cv::LINE_AA, kShift);
    cv::line(bgr, fixedPoint(p - Vec2(4, 0)), fixedPoint(p + Vec2(4, 0)), yellow, 1, cv::LINE_AA,
             kShift);
    cv::line(bgr, fixedPoint(p - Vec2(0, 4)), fixedPoint(p + Vec2(0, 4)), yellow, 1, cv::LINE_AA,
             kShift);
  }
  if (!overlay.caption.empty())
    cv::putText(bgr, overlay.caption, cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.45, white, 1,
                cv::LINE_AA);
  bool written = false;
  try {
    written = cv::imwrite(path, bgr);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) throw InputError(path + ": cannot write the PNG frame");
}

}  // namespace viscon::vision
