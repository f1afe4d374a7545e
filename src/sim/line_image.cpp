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

LineReading readLineImage(const Camera2D& camera, const LineImage& image,
                          const LineReadingOptions& options) {
  LineReading r;
  const int n = image.pixels();
  if (static_cast<int>(image.intensity.size()) != n || static_cast<int>(image.marker.size()) != n)
    throw InputError("line image: depth, intensity and marker rows differ in length");
  // The marker: coverage-weighted centroid.
  double sum = 0.0, moment = 0.0;
  bool at_end = false;
  std::vector<char> masked(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const double m = image.marker[static_cast<std::size_t>(i)];
    if (!(m > options.marker_threshold)) continue;
    masked[static_cast<std::size_t>(i)] = 1;
    sum += m;
    moment += m * i;
    if (i == 0 || i == n - 1) at_end = true;
  }
  r.marker_coverage = sum;
  if (sum >= 0.25 && !at_end) r.marker_px = moment / sum;
  if (!options.edges) return r;
  // A pixel next to the marker may hold a sliver of it below the threshold: do not read
  // edges there either.
  for (int i = 0; i < n; ++i)
    if (masked[static_cast<std::size_t>(i)] == 1) {
      if (i > 0 && !masked[static_cast<std::size_t>(i - 1)]) masked[static_cast<std::size_t>(i - 1)] = 2;
      if (i + 1 < n && !masked[static_cast<std::size_t>(i + 1)]) masked[static_cast<std::size_t>(i + 1)] = 2;
    }

  // Hit points of the obstacle pixels.
  std::vector<Vec2> points(static_cast<std::size_t>(n), Vec2::Zero());
  std::vector<double> depth(static_cast<std::size_t>(n), kInf);
  std::vector<char> valid(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const double z = image.depth[static_cast<std::size_t>(i)];
    if (masked[static_cast<std::size_t>(i)] || !std::isfinite(z) || !(z > 0)) continue;
    depth[static_cast<std::size_t>(i)] = z;
    points[static_cast<std::size_t>(i)] = camera.unprojectAtDepth(camera.fromPixel(i), z);
    valid[static_cast<std::size_t>(i)] = 1;
  }
  // Runs of valid pixels without depth jumps.
  std::vector<Run> runs;
  const auto spacing = [&](int i) {  // distance between hit points i and i + 1
    return (points[static_cast<std::size_t>(i + 1)] - points[static_cast<std::size_t>(i)]).norm();
  };
  for (int i = 0; i < n;) {
    if (!valid[static_cast<std::size_t>(i)]) {
      ++i;
      continue;
    }
    Run run{i, i};
    while (run.last + 1 < n && valid[static_cast<std::size_t>(run.last + 1)]) {
      const int k = run.last;
      const double gap = spacing(k);
      double expected = kInf;
      if (k - 1 >= run.first) expected = spacing(k - 1);
      if (k + 2 < n && valid[static_cast<std::size_t>(k + 2)])
        expected = std::min(expected, spacing(k + 1));
      if (!std::isfinite(expected)) {
        // Too few neighbours to compare: a jump when the depth changes by more than 1 %.
        if (std::abs(depth[static_cast<std::size_t>(k + 1)] - depth[static_cast<std::size_t>(k)]) >
            0.01 * depth[static_cast<std::size_t>(k)])
          break;
      } else if (gap > std::max(options.jump_ratio * expected, options.jump_min)) {
        break;
      }
      ++run.last;
    }
    runs.push_back(run);
    i = run.last + 1;
  }
  // Edges.
  const auto jumpEdge = [&](int near_last, int far_first, bool near_on_left, double near_depth) {
    // Sub-pixel by intensity coverage of the pixels strictly between the two pure sides.
    LineEdge e;
    e.kind = LineEdge::kJump;
    e.depth = near_depth;
    const int left = near_on_left ? near_last : far_first;
    const int right = near_on_left ? far_first : near_last;
    e.px = 0.5 * (left + right);
    if (left - 1 >= 0 && right + 1 < n && valid[static_cast<std::size_t>(left - 1)] &&
        valid[static_cast<std::size_t>(right + 1)] && right - left <= 3) {
      const double il = image.intensity[static_cast<std::size_t>(left - 1)];
      const double ir = image.intensity[static_cast<std::size_t>(right + 1)];
      if (std::abs(il - ir) >= 0.04) {
        double covered = 0.0;  // of the left side's surface, over pixels left..right
        for (int k = left; k <= right; ++k)
          covered += std::clamp((image.intensity[static_cast<std::size_t>(k)] - ir) / (il - ir), 0.0, 1.0);
        e.px = left - 0.5 + covered;
      }
    }
    return e;
  };
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& run = runs[k];
    // Faces inside the run, and creases between them.
    std::vector<Run> faces;
    splitFaces(points, depth, run.first, run.last, options.line_tolerance, faces);
    // A split lands on the corner pixel, which may straddle the corner and split off a
    // sliver of one or two pixels: such a sliver between two faces is not a face.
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
    for (std::size_t f = 0; f + 1 < faces.size(); ++f) {
      const Run& a = faces[f];
      const Run& b = faces[f + 1];
      // Fit each face without the shared corner pixel (it may straddle the corner).
      const int a_last = std::max(a.first, a.last - 1);
      const int b_first = std::min(b.last, b.first + 1);
      if (a_last - a.first < 1 || b.last - b_first < 1) {
        r.edges.push_back({0.5 * (a.last + b.first), LineEdge::kCrease, depth[static_cast<std::size_t>(a.last)]});
        continue;
      }
      const FittedLine la = fitLine(points, a.first, a_last);
      const FittedLine lb = fitLine(points, b_first, b.last);
      const double cross = la.direction.x() * lb.direction.y() - la.direction.y() * lb.direction.x();
      double px = 0.5 * (a.last + b.first);
      if (std::abs(cross) > 1e-6) {
        const Vec2 w = lb.point - la.point;
        const double s = (w.x() * lb.direction.y() - w.y() * lb.direction.x()) / cross;
        const Vec2 corner = la.point + s * la.direction;
        if (const auto u = camera.projectToPixel(corner);
            u && *u > a.first - 1.0 && *u < b.last + 1.0)
          px = *u;
      }
      r.edges.push_back({px, LineEdge::kCrease, depth[static_cast<std::size_t>(a.last)]});
    }
    // The jump to the next run (or the end of what is seen).
    if (k + 1 < runs.size()) {
      const Run& next = runs[k + 1];
      if (next.first != run.last + 1) continue;  // a gap (marker or background): no edge here
      const double dl = depth[static_cast<std::size_t>(run.last)];
      const double dr = depth[static_cast<std::size_t>(next.first)];
      const bool near_left = dl < dr;
      r.edges.push_back(jumpEdge(near_left ? run.last : next.first, near_left ? next.first : run.last,
                                 near_left, std::min(dl, dr)));
    }
  }
  // Silhouette ends against the background (not against the marker or the image's ends).
  for (const Run& run : runs) {
    if (run.first > 0 && !masked[static_cast<std::size_t>(run.first - 1)] &&
        !valid[static_cast<std::size_t>(run.first - 1)])
      r.edges.push_back(jumpEdge(run.first, run.first - 1, false, depth[static_cast<std::size_t>(run.first)]));
    if (run.last + 1 < n && !masked[static_cast<std::size_t>(run.last + 1)] &&
        !valid[static_cast<std::size_t>(run.last + 1)])
      r.edges.push_back(jumpEdge(run.last, run.last + 1, true, depth[static_cast<std::size_t>(run.last)]));
  }
  std::sort(r.edges.begin(), r.edges.end(),
            [](const LineEdge& a, const LineEdge& b) { return a.px < b.px; });
  return r;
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
