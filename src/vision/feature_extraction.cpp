// The marker and edge extraction of the vision pipeline, on OpenCV (core, imgproc).
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/vision/edge_extractor.h"
#include "viscon/vision/marker_extractor.h"

namespace viscon::vision {

void ImageView::validate(const char* what) const {
  if (width <= 0 || height <= 0 || rgb == nullptr)
    throw InputError(std::string(what) + ": expected a non-empty RGB image, got " +
                     std::to_string(width) + "x" + std::to_string(height));
}

namespace {

cv::Mat wrap(const ImageView& image) {
  // OpenCV does not write through this header: every use below only reads it.
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb));
}

double median(std::vector<float>& v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

bool MarkerOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(min_contrast) || !(min_contrast > 0) || min_contrast >= 255)
    return fail("MarkerOptions.min_contrast: expected a number in (0, 255)");
  if (min_pixels < 1) return fail("MarkerOptions.min_pixels: expected >= 1");
  if (!std::isfinite(search_radius_px) || search_radius_px < 0)
    return fail("MarkerOptions.search_radius_px: expected a finite number >= 0");
  if (predicted && !predicted->allFinite())
    return fail("MarkerOptions.predicted: expected finite pixel coordinates");
  return true;
}

std::string_view toString(MarkerStatus status) {
  switch (status) {
    case MarkerStatus::kFound:
      return "found";
    case MarkerStatus::kNotFound:
      return "not found";
    case MarkerStatus::kAtImageBorder:
      return "at the image border";
  }
  return "unknown";
}

MarkerResult extractMarker(const ImageView& image, const MarkerOptions& options) {
  image.validate("extractMarker image");
  std::string why;
  if (!options.isValid(&why)) throw InputError(why);
  MarkerResult result;

  cv::Rect roi(0, 0, image.width, image.height);
  if (options.predicted && options.search_radius_px > 0) {
    const double r = options.search_radius_px;
    const cv::Rect want(static_cast<int>(std::floor(options.predicted->x() - r)),
                        static_cast<int>(std::floor(options.predicted->y() - r)),
                        static_cast<int>(std::ceil(2 * r)) + 1,
                        static_cast<int>(std::ceil(2 * r)) + 1);
    roi &= want;
    if (roi.empty()) return result;
  }
  const cv::Mat rgb = wrap(image)(roi);
  std::vector<cv::Mat> ch;
  cv::split(rgb, ch);
  const int c = options.colour == MarkColour::kRed     ? 0
                : options.colour == MarkColour::kGreen ? 1
                                                       : 2;
  cv::Mat others;
  cv::max(ch[(c + 1) % 3], ch[(c + 2) % 3], others);
  cv::Mat d;  // D = colour − max(other two), signed
  cv::subtract(ch[static_cast<std::size_t>(c)], others, d, cv::noArray(), CV_32F);

  cv::Mat mask = d > options.min_contrast;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = -1, best_area = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area > best_area) best = i, best_area = area;
  }
  if (best < 0 || best_area < options.min_pixels) return result;
  result.pixels = best_area;

  // The blob with a rim; the ring outside it gives the background level.
  const int x0 = stats.at<int>(best, cv::CC_STAT_LEFT), y0 = stats.at<int>(best, cv::CC_STAT_TOP);
  const int w = stats.at<int>(best, cv::CC_STAT_WIDTH), h = stats.at<int>(best, cv::CC_STAT_HEIGHT);
  const cv::Rect win = cv::Rect(x0 - 5, y0 - 5, w + 10, h + 10) & cv::Rect(0, 0, d.cols, d.rows);
  const cv::Mat blob = labels(win) == best;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3));
  cv::Mat rim, outer, inner;
  cv::dilate(blob, rim, kernel, cv::Point(-1, -1), 2);
  cv::dilate(blob, outer, kernel, cv::Point(-1, -1), 4);
  cv::erode(blob, inner, kernel);
  if (cv::countNonZero(inner) == 0) inner = blob;
  const cv::Mat ring = outer & ~rim;
  std::vector<float> fg, bg;
  const cv::Mat dw = d(win);
  for (int y = 0; y < dw.rows; ++y)
    for (int x = 0; x < dw.cols; ++x) {
      if (inner.at<std::uint8_t>(y, x)) fg.push_back(dw.at<float>(y, x));
      if (ring.at<std::uint8_t>(y, x)) bg.push_back(dw.at<float>(y, x));
    }
  const double d_fg = median(fg);
  const double d_bg = bg.empty() ? 0.0 : std::min(median(bg), options.min_contrast);
  const double scale = d_fg - d_bg > 1e-6 ? 1.0 / (d_fg - d_bg) : 0.0;
  double sw = 0, su = 0, sv = 0;
  for (int y = 0; y < dw.rows; ++y)
    for (int x = 0; x < dw.cols; ++x) {
      if (!rim.at<std::uint8_t>(y, x)) continue;
      const double wt = std::clamp((dw.at<float>(y, x) - d_bg) * scale, 0.0, 1.0);
      sw += wt;
      su += wt * (x + win.x + roi.x);
      sv += wt * (y + win.y + roi.y);
    }
  if (!(sw > 0)) return result;
  result.area = sw;
  result.centroid = Vec2(su / sw, sv / sw);
  const int gx0 = x0 + roi.x, gy0 = y0 + roi.y;
  const bool at_border = gx0 <= 0 || gy0 <= 0 || gx0 + w >= image.width || gy0 + h >= image.height;
  result.status = at_border ? MarkerStatus::kAtImageBorder : MarkerStatus::kFound;
  return result;
}

bool EdgeOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(search_px) || !(search_px > 0))
    return fail("EdgeOptions.search_px: expected a finite number > 0");
  if (!std::isfinite(sample_step_px) || !(sample_step_px > 0))
    return fail("EdgeOptions.sample_step_px: expected a finite number > 0");
  if (!std::isfinite(end_margin_px) || end_margin_px < 0)
    return fail("EdgeOptions.end_margin_px: expected a finite number >= 0");
  if (!std::isfinite(min_gradient) || !(min_gradient > 0))
    return fail("EdgeOptions.min_gradient: expected a finite number > 0");
  if (!std::isfinite(inlier_px) || !(inlier_px > 0))
    return fail("EdgeOptions.inlier_px: expected a finite number > 0");
  if (min_points < 2) return fail("EdgeOptions.min_points: expected >= 2");
  return true;
}

std::string_view toString(EdgeStatus status) {
  switch (status) {
    case EdgeStatus::kFound:
      return "found";
    case EdgeStatus::kOutOfView:
      return "out of view";
    case EdgeStatus::kTooFewPoints:
      return "too few edge points";
  }
  return "unknown";
}

double EdgeResult::distance(const Vec2& uv) const {
  return cross2(direction, uv - point);
}

namespace {

// Bilinear sample of a CV_32F image; false outside the interior.
bool sample(const cv::Mat& m, double x, double y, double& out) {
  if (!(x >= 0 && y >= 0 && x <= m.cols - 1.001 && y <= m.rows - 1.001)) return false;
  const int ix = static_cast<int>(x), iy = static_cast<int>(y);
  const double fx = x - ix, fy = y - iy;
  const float* r0 = m.ptr<float>(iy);
  const float* r1 = m.ptr<float>(iy + 1);
  out =
      (1 - fy) * ((1 - fx) * r0[ix] + fx * r0[ix + 1]) + fy * ((1 - fx) * r1[ix] + fx * r1[ix + 1]);
  return true;
}

struct Fit {
  Vec2 point, direction;
};

Fit fitLine(const std::vector<Vec2>& pts, int dist) {
  std::vector<cv::Point2f> cv_pts;
  cv_pts.reserve(pts.size());
  for (const Vec2& p : pts)
    cv_pts.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  // fitLine works in float; recentre first so that float keeps sub-millipixel precision.
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    cv_pts[i] = cv::Point2f(static_cast<float>(pts[i].x() - mean.x()),
                            static_cast<float>(pts[i].y() - mean.y()));
  cv::Vec4f line;
  cv::fitLine(cv_pts, line, dist, 0, 0.01, 0.01);
  return {mean + Vec2(line[2], line[3]), Vec2(line[0], line[1]).normalized()};
}

}  // namespace

EdgeResult extractEdge(const ImageView& image, const Vec2& predicted_from, const Vec2& predicted_to,
                       const EdgeOptions& options) {
  image.validate("extractEdge image");
  requireFinite(predicted_from, "extractEdge predicted_from");
  requireFinite(predicted_to, "extractEdge predicted_to");
  std::string why;
  if (!options.isValid(&why)) throw InputError(why);
  EdgeResult result;
  const Vec2 along = predicted_to - predicted_from;
  const double length = along.norm();
  if (!(length > 2 * options.end_margin_px + options.sample_step_px)) {
    result.status = EdgeStatus::kTooFewPoints;
    return result;
  }
  const Vec2 t = along / length;
  const Vec2 n = rotateCcw90(t);

  // Gradient of the grey image over the band's bounding box only.
  const double pad = options.search_px + 3;
  const double xmin = std::min(predicted_from.x(), predicted_to.x()) - pad;
  const double xmax = std::max(predicted_from.x(), predicted_to.x()) + pad;
  const double ymin = std::min(predicted_from.y(), predicted_to.y()) - pad;
  const double ymax = std::max(predicted_from.y(), predicted_to.y()) + pad;
  const cv::Rect box =
      cv::Rect(static_cast<int>(std::floor(xmin)), static_cast<int>(std::floor(ymin)),
               static_cast<int>(std::ceil(xmax - xmin)) + 1,
               static_cast<int>(std::ceil(ymax - ymin)) + 1) &
      cv::Rect(0, 0, image.width, image.height);
  if (box.width < 3 || box.height < 3) {
    result.status = EdgeStatus::kOutOfView;
    return result;
  }
  cv::Mat grey, gx, gy;
  cv::cvtColor(wrap(image)(box), grey, cv::COLOR_RGB2GRAY);
  grey.convertTo(grey, CV_32F);
  // Sobel's 3×3 kernel sums to 8× the central difference slope; scale back to grey levels/px.
  cv::Sobel(grey, gx, CV_32F, 1, 0, 3, 0.125);
  cv::Sobel(grey, gy, CV_32F, 0, 1, 3, 0.125);

  // One profile per sample: g(k) = ∇I · n at offsets k = −search..search (1 px steps).
  const int half = static_cast<int>(std::ceil(options.search_px));
  struct Peak {
    Vec2 uv;
    double g;
  };
  std::vector<Peak> peaks;
  bool any_inside = false;
  for (double s = options.end_margin_px; s <= length - options.end_margin_px;
       s += options.sample_step_px) {
    const Vec2 base = predicted_from + s * t;
    std::vector<double> g(static_cast<std::size_t>(2 * half + 1), 0.0);
    std::vector<bool> valid(g.size(), false);
    for (int k = -half; k <= half; ++k) {
      const Vec2 p = base + k * n;
      double ax = 0, ay = 0;
      const double lx = p.x() - box.x, ly = p.y() - box.y;
      if (!sample(gx, lx, ly, ax) || !sample(gy, lx, ly, ay)) continue;
      bool excluded = false;
      for (const ImageDisc& e : options.exclude)
        if ((p - e.centre).norm() < e.radius) excluded = true;
      if (excluded) continue;
      const auto i = static_cast<std::size_t>(k + half);
      g[i] = ax * n.x() + ay * n.y();
      valid[i] = true;
      any_inside = true;
    }
    // The strongest step with a full parabola around it.
    int best = -1;
    for (std::size_t i = 1; i + 1 < g.size(); ++i) {
      if (!valid[i] || !valid[i - 1] || !valid[i + 1]) continue;
      if (std::abs(g[i]) < options.min_gradient) continue;
      if (std::abs(g[i]) < std::abs(g[i - 1]) || std::abs(g[i]) < std::abs(g[i + 1])) continue;
      if (best < 0 || std::abs(g[i]) > std::abs(g[static_cast<std::size_t>(best)]))
        best = static_cast<int>(i);
    }
    if (best < 0) continue;
    const auto b = static_cast<std::size_t>(best);
    const double y0 = std::abs(g[b - 1]), y1 = std::abs(g[b]), y2 = std::abs(g[b + 1]);
    const double den = y0 - 2 * y1 + y2;
    const double off = std::abs(den) > 1e-12 ? std::clamp(0.5 * (y0 - y2) / den, -0.5, 0.5) : 0.0;
    peaks.push_back({base + (best - half + off) * n, g[b]});
  }
  if (!any_inside) {
    result.status = EdgeStatus::kOutOfView;
    return result;
  }
  // Keep the dominant polarity (dark-to-bright or bright-to-dark across the edge).
  int positive = 0;
  for (const Peak& p : peaks) positive += p.g > 0 ? 1 : 0;
  const bool sign = 2 * positive >= static_cast<int>(peaks.size());
  std::vector<Vec2> pts;
  for (const Peak& p : peaks)
    if ((p.g > 0) == sign) pts.push_back(p.uv);
  if (static_cast<int>(pts.size()) < options.min_points) return result;

  Fit fit = fitLine(pts, cv::DIST_HUBER);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Vec2> inliers;
    for (const Vec2& p : pts)
      if (std::abs(cross2(fit.direction, p - fit.point)) <= options.inlier_px) inliers.push_back(p);
    if (static_cast<int>(inliers.size()) < options.min_points) return result;
    pts = std::move(inliers);
    fit = fitLine(pts, cv::DIST_L2);
  }
  if (fit.direction.dot(t) < 0) fit.direction = -fit.direction;
  double ss = 0;
  for (const Vec2& p : pts) ss += std::pow(cross2(fit.direction, p - fit.point), 2);
  result.status = EdgeStatus::kFound;
  result.point = fit.point;
  result.direction = fit.direction;
  result.rms_px = std::sqrt(ss / static_cast<double>(pts.size()));
  result.points = static_cast<int>(pts.size());
  result.from = fit.point + (predicted_from - fit.point).dot(fit.direction) * fit.direction;
  result.to = fit.point + (predicted_to - fit.point).dot(fit.direction) * fit.direction;
  result.samples = std::move(pts);
  return result;
}

}  // namespace viscon::vision
