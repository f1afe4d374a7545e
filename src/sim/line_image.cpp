// The planar vision pipeline: extraction of the marker and edges from one image row, and the
// ray-casting renderer of the model world.
#include "viscon/sim/line_image.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "viscon/common/error.h"

namespace viscon {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Run {
  int first = 0, last = 0;  // pixel indices, inclusive
};

// Least-squares line through points[first..last]: centroid and unit direction.
struct FittedLine {
  Vec2 point = Vec2::Zero();
  Vec2 direction = Vec2(1, 0);
};

FittedLine fitLine(const std::vector<Vec2>& points, int first, int last) {
  FittedLine f;
  const int n = last - first + 1;
  Vec2 c = Vec2::Zero();
  for (int i = first; i <= last; ++i) c += points[static_cast<std::size_t>(i)];
  c /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (int i = first; i <= last; ++i) {
    const Vec2 d = points[static_cast<std::size_t>(i)] - c;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  f.point = c;
  f.direction = Vec2(std::cos(angle), std::sin(angle));  // the principal axis
  const Vec2 span = points[static_cast<std::size_t>(last)] - points[static_cast<std::size_t>(first)];
  if (n == 2 && span.norm() > 0) f.direction = span.normalized();
  if (f.direction.dot(span) < 0) f.direction = -f.direction;
  return f;
}

// Split-and-merge of the hit points of one run into straight faces (pixel ranges).
void splitFaces(const std::vector<Vec2>& points, const std::vector<double>& depth, int first,
                int last, double tolerance, std::vector<Run>& faces) {
  if (last - first < 2) {
    faces.push_back({first, last});
    return;
  }
  const Vec2 a = points[static_cast<std::size_t>(first)];
  const Vec2 b = points[static_cast<std::size_t>(last)];
  const Vec2 t = (b - a).normalized();
  int worst = -1;
  double worst_excess = 0.0;
  for (int i = first + 1; i < last; ++i) {
    const Vec2 d = points[static_cast<std::size_t>(i)] - a;
    const double off = std::abs(t.x() * d.y() - t.y() * d.x());
    const double excess = off / (tolerance * std::max(1.0, depth[static_cast<std::size_t>(i)]));
    if (excess > 1.0 && excess > worst_excess) {
      worst_excess = excess;
      worst = i;
    }
  }
  if (worst < 0) {
    faces.push_back({first, last});
    return;
  }
  splitFaces(points, depth, first, worst, tolerance, faces);
  // The corner pixel starts the second half unless it clearly belongs to the first.
  splitFaces(points, depth, worst, last, tolerance, faces);
}

}  // namespace

void LineImage::resize(int n) {
  const auto size = static_cast<std::size_t>(std::max(n, 0));
  depth.assign(size, static_cast<float>(kInf));
  intensity.assign(size, 0.0f);
  marker.assign(size, 0.0f);
}

std::vector<Segment> obstacleEdges(const Scene& scene) {
  std::vector<Segment> s;
  for (const SceneObstacle& o : scene.obstacles)
    for (std::size_t i = 0; i < o.polygon.size(); ++i)
      s.push_back({o.polygon[i], o.polygon[(i + 1) % o.polygon.size()]});
  return s;
}

Camera2D sceneCamera(const Scene& scene) {
  if (!scene.camera) throw InputError("scene '" + scene.name + "': vision needs a camera");
  const SceneCamera& c = *scene.camera;
  return Camera2D::fromCentre(c.center, c.look, c.focal_length,
                              LineSensor::fromSize(c.width, c.pixels));
}

namespace {

// One reading of a line image (readLineImage): the marker, then the obstacle pixels' hit
// points, their runs without depth jumps, and the edges — creases between the straight faces
// inside a run, jumps between runs, silhouette ends against the background.
class LineReader {
 public:
  LineReader(const Camera2D& camera, const LineImage& image, const LineReadingOptions& options)
      : camera_(camera), image_(image), options_(options), n_(image.pixels()) {}
  LineReading read();

 private:
  void readMarker(LineReading& r);
  void maskMarkerNeighbours();
  void hitPoints();
  void findRuns();
  bool jumpsAfter(const Run& run, int k) const;
  LineEdge jumpEdge(int near_last, int far_first, bool near_on_left, double near_depth) const;
  std::vector<Run> faces(const Run& run) const;
  void creases(const Run& run, LineReading& r) const;
  double creasePixel(const Run& a, const Run& b) const;
  void silhouettes(LineReading& r) const;
  double spacing(int i) const {  // distance between hit points i and i + 1
    return (points_[at(i + 1)] - points_[at(i)]).norm();
  }
  static std::size_t at(int i) { return static_cast<std::size_t>(i); }

  const Camera2D& camera_;
  const LineImage& image_;
  const LineReadingOptions& options_;
  int n_;
  std::vector<char> masked_;  // 1: the marker, 2: next to it
  std::vector<Vec2> points_;
  std::vector<double> depth_;
  std::vector<char> valid_;
  std::vector<Run> runs_;
};

LineReading LineReader::read() {
  LineReading r;
  if (static_cast<int>(image_.intensity.size()) != n_ || static_cast<int>(image_.marker.size()) != n_)
    throw InputError("line image: depth, intensity and marker rows differ in length");
  readMarker(r);
  if (!options_.edges) return r;
  maskMarkerNeighbours();
  hitPoints();
  findRuns();
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const Run& run = runs_[k];
    creases(run, r);
    // The jump to the next run (or the end of what is seen).
    if (k + 1 < runs_.size()) {
      const Run& next = runs_[k + 1];
      if (next.first != run.last + 1) continue;  // a gap (marker or background): no edge here
      const double dl = depth_[at(run.last)];
      const double dr = depth_[at(next.first)];
      const bool near_left = dl < dr;
      r.edges.push_back(jumpEdge(near_left ? run.last : next.first,
                                 near_left ? next.first : run.last, near_left, std::min(dl, dr)));
    }
  }
  silhouettes(r);
  std::sort(r.edges.begin(), r.edges.end(),
            [](const LineEdge& a, const LineEdge& b) { return a.px < b.px; });
  return r;
}

// The marker: coverage-weighted centroid, unless it touches an end of the image.
void LineReader::readMarker(LineReading& r) {
  double sum = 0.0, moment = 0.0;
  bool at_end = false;
  masked_.assign(at(n_), 0);
  for (int i = 0; i < n_; ++i) {
    const double m = image_.marker[at(i)];
    if (!(m > options_.marker_threshold)) continue;
    masked_[at(i)] = 1;
    sum += m;
    moment += m * i;
    if (i == 0 || i == n_ - 1) at_end = true;
  }
  r.marker_coverage = sum;
  if (sum >= 0.25 && !at_end) r.marker_px = moment / sum;
}

// A pixel next to the marker may hold a sliver of it below the threshold: do not read
// edges there either.
void LineReader::maskMarkerNeighbours() {
  for (int i = 0; i < n_; ++i)
    if (masked_[at(i)] == 1) {
      if (i > 0 && !masked_[at(i - 1)]) masked_[at(i - 1)] = 2;
      if (i + 1 < n_ && !masked_[at(i + 1)]) masked_[at(i + 1)] = 2;
    }
}

// Hit points of the obstacle pixels.
void LineReader::hitPoints() {
  points_.assign(at(n_), Vec2::Zero());
  depth_.assign(at(n_), kInf);
  valid_.assign(at(n_), 0);
  for (int i = 0; i < n_; ++i) {
    const double z = image_.depth[at(i)];
    if (masked_[at(i)] || !std::isfinite(z) || !(z > 0)) continue;
    depth_[at(i)] = z;
    points_[at(i)] = camera_.unprojectAtDepth(camera_.fromPixel(i), z);
    valid_[at(i)] = 1;
  }
}

// Is there a depth jump between the hit points k and k + 1 of `run` (k = run.last)?
bool LineReader::jumpsAfter(const Run& run, int k) const {
  const double gap = spacing(k);
  double expected = kInf;
  if (k - 1 >= run.first) expected = spacing(k - 1);
  if (k + 2 < n_ && valid_[at(k + 2)]) expected = std::min(expected, spacing(k + 1));
  if (!std::isfinite(expected))
    // Too few neighbours to compare: a jump when the depth changes by more than 1 %.
    return std::abs(depth_[at(k + 1)] - depth_[at(k)]) > 0.01 * depth_[at(k)];
  return gap > std::max(options_.jump_ratio * expected, options_.jump_min);
}

// Runs of valid pixels without depth jumps.
void LineReader::findRuns() {
  for (int i = 0; i < n_;) {
    if (!valid_[at(i)]) {
      ++i;
      continue;
    }
    Run run{i, i};
    while (run.last + 1 < n_ && valid_[at(run.last + 1)] && !jumpsAfter(run, run.last)) ++run.last;
    runs_.push_back(run);
    i = run.last + 1;
  }
}

// A jump edge between a run's near end and the far side: sub-pixel by intensity coverage of
// the pixels strictly between the two pure sides.
LineEdge LineReader::jumpEdge(int near_last, int far_first, bool near_on_left,
                              double near_depth) const {
  LineEdge e;
  e.kind = LineEdge::kJump;
  e.depth = near_depth;
  const int left = near_on_left ? near_last : far_first;
  const int right = near_on_left ? far_first : near_last;
  e.px = 0.5 * (left + right);
  if (left - 1 >= 0 && right + 1 < n_ && valid_[at(left - 1)] && valid_[at(right + 1)] &&
      right - left <= 3) {
    const double il = image_.intensity[at(left - 1)];
    const double ir = image_.intensity[at(right + 1)];
    if (std::abs(il - ir) >= 0.04) {
      double covered = 0.0;  // of the left side's surface, over pixels left..right
      for (int k = left; k <= right; ++k)
        covered += std::clamp((image_.intensity[at(k)] - ir) / (il - ir), 0.0, 1.0);
      e.px = left - 0.5 + covered;
    }
  }
  return e;
}

// The straight faces inside a run. A split lands on the corner pixel, which may straddle
// the corner and split off a sliver of one or two pixels: such a sliver between two faces
// is not a face.
std::vector<Run> LineReader::faces(const Run& run) const {
  std::vector<Run> faces;
  splitFaces(points_, depth_, run.first, run.last, options_.line_tolerance, faces);
  for (std::size_t f = 1; f + 1 < faces.size();) {
    if (faces[f].last - faces[f].first < 2) {
      faces[f + 1].first = faces[f].last;
      faces.erase(faces.begin() + static_cast<std::ptrdiff_t>(f));
    } else {
      ++f;
    }
  }
  if (faces.size() >= 2 && faces.front().last - faces.front().first < 2) {
    faces[1].first = faces.front().first;
    faces.erase(faces.begin());
  }
  if (faces.size() >= 2 && faces.back().last - faces.back().first < 2) {
    faces[faces.size() - 2].last = faces.back().last;
    faces.pop_back();
  }
  return faces;
}

// The creases between a run's faces.
void LineReader::creases(const Run& run, LineReading& r) const {
  const std::vector<Run> f = faces(run);
  for (std::size_t i = 0; i + 1 < f.size(); ++i)
    r.edges.push_back({creasePixel(f[i], f[i + 1]), LineEdge::kCrease, depth_[at(f[i].last)]});
}

// The crease between faces a and b: the image of the two fitted lines' intersection, fitted
// without the shared corner pixel (it may straddle the corner); the middle of the corner
// pixels when a face is too short to fit or the intersection falls outside them.
double LineReader::creasePixel(const Run& a, const Run& b) const {
  const double middle = 0.5 * (a.last + b.first);
  const int a_last = std::max(a.first, a.last - 1);
  const int b_first = std::min(b.last, b.first + 1);
  if (a_last - a.first < 1 || b.last - b_first < 1) return middle;
  const FittedLine la = fitLine(points_, a.first, a_last);
  const FittedLine lb = fitLine(points_, b_first, b.last);
  const double cross = la.direction.x() * lb.direction.y() - la.direction.y() * lb.direction.x();
  if (!(std::abs(cross) > 1e-6)) return middle;
  const Vec2 w = lb.point - la.point;
  const double s = (w.x() * lb.direction.y() - w.y() * lb.direction.x()) / cross;
  const Vec2 corner = la.point + s * la.direction;
  if (const auto u = camera_.projectToPixel(corner); u && *u > a.first - 1.0 && *u < b.last + 1.0)
    return *u;
  return middle;
}

// Silhouette ends against the background (not against the marker or the image's ends).
void LineReader::silhouettes(LineReading& r) const {
  for (const Run& run : runs_) {
    if (run.first > 0 && !masked_[at(run.first - 1)] && !valid_[at(run.first - 1)])
      r.edges.push_back(jumpEdge(run.first, run.first - 1, false, depth_[at(run.first)]));
    if (run.last + 1 < n_ && !masked_[at(run.last + 1)] && !valid_[at(run.last + 1)])
      r.edges.push_back(jumpEdge(run.last, run.last + 1, true, depth_[at(run.last)]));
  }
}

}  // namespace

LineReading readLineImage(const Camera2D& camera, const LineImage& image,
                          const LineReadingOptions& options) {
  return LineReader(camera, image, options).read();
}

std::optional<double> measureFeature(const LineReading& reading, double predicted_px,
                                     double search_px) {
  std::optional<double> best;
  for (const LineEdge& e : reading.edges)
    if (std::abs(e.px - predicted_px) <= search_px &&
        (!best || std::abs(e.px - predicted_px) < std::abs(*best - predicted_px)))
      best = e.px;
  return best;
}

LineRenderer::LineRenderer(const Scene& scene, double marker_radius, int supersample)
    : camera_(sceneCamera(scene)),
      p_hat_(scene.robot.point),
      radius_(marker_radius),
      supersample_(supersample),
      shooter_([&] {
        std::vector<Segment> s = obstacleEdges(scene);
        if (s.empty()) s.push_back({Vec2(1e30, 1e30), Vec2(2e30, 1e30)});  // hit by no ray
        return s;
      }()) {
  if (!(std::isfinite(marker_radius) && marker_radius > 0))
    throw InputError("line renderer: the marker radius must be finite and > 0");
  if (supersample < 1 || supersample > 64)
    throw InputError("line renderer: supersample must be in [1, 64]");
  edges_ = shooter_.segments();
  // A light from above the camera's left shoulder, fixed to the camera.
  light_ = (camera_.axisK() + 0.6 * camera_.axisI()).normalized();
}

void LineRenderer::render(const Vec2& q, LineImage& image) const {
  const Vec2 marker = q + p_hat_;
  renderImpl(&marker, image);
}

void LineRenderer::renderScene(LineImage& image) const {
  renderImpl(nullptr, image);
}

void LineRenderer::renderImpl(const Vec2* marker, LineImage& image) const {
  const int n = camera_.sensor().pixels;
  image.resize(n);
  const Vec2 c = camera_.centre();
  const Vec2 k = -camera_.axisK();  // the viewing direction
  for (int i = 0; i < n; ++i) {
    double grey = 0.0, cover = 0.0;
    for (int s = 0; s < supersample_; ++s) {
      const double u = i - 0.5 + (s + 0.5) / supersample_;
      const Vec2 d = camera_.rayDirection(camera_.fromPixel(u));
      double t_obstacle = kInf;
      std::size_t hit_edge = 0;
      if (const auto hit = shooter_.shoot(c, d)) {
        t_obstacle = hit->t;
        hit_edge = hit->segment;
      }
      double t_marker = kInf;
      if (marker) {
        // |c + t d − m|² = r²: nearest root in front.
        const Vec2 w = c - *marker;
        const double b = w.dot(d);
        const double disc = b * b - (w.squaredNorm() - radius_ * radius_);
        if (disc >= 0) {
          const double t = -b - std::sqrt(disc);
          if (t > 0) t_marker = t;
        }
      }
      if (t_marker < t_obstacle) {
        cover += 1.0;
      } else if (std::isfinite(t_obstacle)) {
        const Segment& e = edges_[hit_edge];
        const Vec2 t = (e.b - e.a).normalized();
        grey += 0.25 + 0.6 * std::abs(Vec2(-t.y(), t.x()).dot(light_));
      }
      if (s == supersample_ / 2) {  // the depth of the pixel's centre ray
        const double t = std::min(t_marker, t_obstacle);
        image.depth[static_cast<std::size_t>(i)] =
            std::isfinite(t) ? static_cast<float>(t * d.dot(k)) : static_cast<float>(kInf);
      }
    }
    image.marker[static_cast<std::size_t>(i)] = static_cast<float>(cover / supersample_);
    image.intensity[static_cast<std::size_t>(i)] = static_cast<float>(grey / supersample_);
  }
}

}  // namespace viscon
