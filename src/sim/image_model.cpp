#include "image_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "viscon/common/error.h"

namespace viscon::sim_detail {

namespace {

Camera2D cameraOf(const Scene& scene) {
  if (!scene.camera) throw InputError("scene '" + scene.name + "': vision needs a camera");
  const SceneCamera& c = *scene.camera;
  return Camera2D::fromCentre(c.center, c.look, c.focal_length,
                              LineSensor::fromSize(c.width, c.pixels));
}

}  // namespace

ImageModel::ImageModel(const Scene& scene)
    : camera_(cameraOf(scene)),
      p_hat_(scene.robot.point),
      bounds_(Vec2(scene.bounds.xmin, scene.bounds.ymin),
              Vec2(scene.bounds.xmax, scene.bounds.ymax), "world.bounds"),
      diagonal_((bounds_.hi() - bounds_.lo()).norm()) {
  for (const SceneObstacle& o : scene.obstacles)
    obstacles_.emplace_back(o.polygon, "obstacle " + o.name);
  for (const SceneFeature& f : scene.features) {
    const Projection p = camera_.project(f.point);
    names_.push_back(f.name);
    image_.push_back(p.ok() ? p.image.xi : std::numeric_limits<double>::quiet_NaN());
  }
}

int ImageModel::feature(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  return it == names_.end() ? -1 : static_cast<int>(it - names_.begin());
}

double ImageModel::offsetPx(int feature, const Vec2& q) const {
  const Projection p = camera_.project(q + p_hat_);
  if (!p.ok()) return std::numeric_limits<double>::quiet_NaN();
  return (p.image.xi - image_[static_cast<std::size_t>(feature)]) / camera_.sensor().pixel_width;
}

double ImageModel::image(const Vec2& q) const {
  const Vec2 P = q + p_hat_;
  if (!camera_.inFieldOfView(P)) return std::numeric_limits<double>::quiet_NaN();
  const Projection p = camera_.project(P);
  return p.ok() ? p.image.xi : std::numeric_limits<double>::quiet_NaN();
}

double ImageModel::imageRate(const Vec2& q, const Vec2& d) const {
  const Vec2 P = q + p_hat_;
  if (!camera_.inFieldOfView(P)) return std::numeric_limits<double>::quiet_NaN();
  return (camera_.imageJacobian(P) * d)(0, 0);
}

Vec2 ImageModel::rayDirection(int feature, double offset_px) const {
  return camera_.rayDirection(image_[static_cast<std::size_t>(feature)] +
                              offset_px * camera_.sensor().pixel_width);
}

std::optional<Segment> ImageModel::raySegment(int feature, double offset_px) const {
  const Vec2 c = camera_.centre();
  const Vec2 dir = rayDirection(feature, offset_px);
  // Where the ray crosses obstacle edges; the first interval inside an obstacle blocks it.
  const double far = 2.0 * diagonal_ + (c - bounds_.lo()).norm() + (c - bounds_.hi()).norm();
  std::vector<double> hits{0.0, far};
  for (const Polygon& o : obstacles_)
    for (std::size_t i = 0; i < o.size(); ++i)
      if (const auto t = rayHitsSegment(c, dir, Segment{o.vertex(i), o.vertex(i + 1)}))
        hits.push_back(*t);
  std::sort(hits.begin(), hits.end());
  double block = far;
  for (std::size_t i = 0; i + 1 < hits.size(); ++i) {
    if (hits[i + 1] - hits[i] < 1e-12 * diagonal_) continue;
    const Vec2 mid = c + 0.5 * (hits[i] + hits[i + 1]) * dir;
    bool inside = false;
    for (const Polygon& o : obstacles_) inside = inside || o.locate(mid) == Containment::kInside;
    if (inside) {
      block = hits[i];
      break;
    }
  }
  const double near = std::max(camera_.focalLength() * 1.001, 1e-6 * diagonal_);
  if (block <= near) return std::nullopt;
  const Vec2 a = c + near * dir - p_hat_, d = (block - near) * dir;
  // Clip a + t d, t in [0, 1], to the bounds (Liang–Barsky).
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 2; ++k) {
    const double lo = bounds_.lo()[k], hi = bounds_.hi()[k];
    if (d[k] == 0.0) {
      if (a[k] < lo || a[k] > hi) return std::nullopt;
      continue;
    }
    double ta = (lo - a[k]) / d[k], tb = (hi - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return std::nullopt;
  }
  return Segment{a + t0 * d, a + t1 * d};
}

}  // namespace viscon::sim_detail
