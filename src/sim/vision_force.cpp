// Goal-driven vision + force in the model world: control/'s PlanarVisionForceLaw integrated
// exactly, edge by edge — the law's sliding sense on each contact edge, to where the image
// error vanishes on it or to the corner ahead.
#include "vision_force.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "viscon/control/vision_force_law.h"

namespace viscon::sim_detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Arc length on edge e's line where the ray from c in direction d meets it, when it does in
// front of the camera (NaN when it does not, or when they are parallel).
double rayOnLine(const BoundaryEdge& e, const Vec2& c, const Vec2& d) {
  const double den = cross2(d, e.tangent);
  if (den == 0.0) return kNaN;
  const double u = cross2(d, c - e.a) / den;
  if (!((e.a + u * e.tangent - c).dot(d) > 0.0)) return kNaN;
  return u;
}

// One run of the servo (runVisionForce).
class VisionForceRun {
 public:
  VisionForceRun(const ModelWorld& world, const ImageModel& image, const Vec2& target,
                 double eta_px, bool record)
      : world_(world),
        image_(image),
        record_(record),
        // The servo nulls the sensed error: it stops where the true image is target − η.
        stop_xi_(image.image(target) - eta_px * image.pixel()),
        c_(image.centre()),
        d_(image.rayDirectionAt(stop_xi_)) {}

  ServoOutcome run(const Vec2& start, const Contact& contact, double tilt, double friction);

 private:
  const BoundaryEdge& edge(int e) const { return world_.edges()[static_cast<std::size_t>(e)]; }
  // The law's sense along edge e (arc length u) in which the image error decreases, given
  // the arc length `zero` where it vanishes on e's line (NaN: nowhere in front of the
  // camera); 0 within the world's tolerance of that point (the error is nulled there).
  int sense(int e, double u, double zero) const;
  // Which edge to slide along from the current contact and in which sense (0: stop here).
  void choose(int& e, int& sense, double& u, double& zero) const;
  // Slides along e in `sense`; false when the run ends (`out_.kind` set).
  bool slide(int e, int sense, double zero);
  ServoOutcome finish(ServoOutcome::Kind kind);

  const ModelWorld& world_;
  const ImageModel& image_;
  bool record_;
  double stop_xi_;
  Vec2 c_, d_;  // the camera centre and the stop ray's direction
  ServoOutcome out_;
};

int VisionForceRun::sense(int e, double u, double zero) const {
  if (!std::isnan(zero) && std::abs(zero - u) <= world_.tolerance()) return 0;
  const BoundaryEdge& E = edge(e);
  const Vec2 x = E.a + u * E.tangent;
  return PlanarVisionForceLaw::slideSense(stop_xi_ - image_.image(x), image_.imageRate(x, E.tangent));
}

void VisionForceRun::choose(int& e, int& s, double& u, double& zero) const {
  e = out_.contact.edge;
  s = 0;
  if (out_.contact.atVertex()) {
    // At a corner: along the next edge forward, else back along the edge ending here.
    const int A = out_.contact.edge, B = out_.contact.next;
    const double on_b = rayOnLine(edge(B), c_, d_), on_a = rayOnLine(edge(A), c_, d_);
    const double end_a = world_.edgeLength(A);
    if (sense(B, 0.0, on_b) > 0) {
      e = B, s = 1, u = 0.0, zero = on_b;
    } else if (sense(A, end_a, on_a) < 0) {
      e = A, s = -1, u = end_a, zero = on_a;
    }
    return;
  }
  u = (out_.point - edge(e).a).dot(edge(e).tangent);
  zero = rayOnLine(edge(e), c_, d_);
  s = sense(e, u, zero);
}

bool VisionForceRun::slide(int e, int s, double zero) {
  const double length = world_.edgeLength(e);
  if (!std::isnan(zero) && zero >= 0.0 && zero <= length) {
    out_.point = edge(e).a + zero * edge(e).tangent;
    out_.contact = {e, -1};
    if (zero == 0.0) out_.contact = {world_.previousEdge(e), e};
    if (zero == length) out_.contact = {e, world_.nextEdge(e)};
    finish(std::isnan(image_.image(out_.point)) ? ServoOutcome::kOutOfView : ServoOutcome::kStopped);
    return false;
  }
  // Slide to the corner ahead; the chain continues only across a concave corner.
  const bool forward = s > 0;
  out_.point = forward ? edge(e).b : edge(e).a;
  out_.contact = forward ? Contact{e, world_.nextEdge(e)} : Contact{world_.previousEdge(e), e};
  if (record_) out_.path.push_back(out_.point);
  if (std::isnan(image_.image(out_.point))) return finish(ServoOutcome::kOutOfView), false;
  if (world_.touchesBounds(out_.contact)) return finish(ServoOutcome::kBounds), false;
  if (world_.cornerTurn(out_.contact.edge) < 0) return finish(ServoOutcome::kLostContact), false;
  return true;
}

ServoOutcome VisionForceRun::finish(ServoOutcome::Kind kind) {
  out_.kind = kind;
  if (record_ && out_.path.back() != out_.point) out_.path.push_back(out_.point);
  return out_;
}

ServoOutcome VisionForceRun::run(const Vec2& start, const Contact& contact, double tilt,
                                 double friction) {
  out_.point = start;
  out_.contact = contact;
  if (record_) out_.path.push_back(start);
  if (contact.free()) return finish(ServoOutcome::kNotInContact);
  if (std::isnan(image_.image(start))) return finish(ServoOutcome::kOutOfView);
  // Pressed into the edge by more than the friction cone allows, the tangential command sticks.
  if (PlanarVisionForceLaw::sticksAtOnce(tilt, friction)) return finish(ServoOutcome::kStopped);
  const int edges = static_cast<int>(world_.edges().size());
  for (int guard = 0; guard < 4 * edges + 4; ++guard) {
    if (world_.touchesBounds(out_.contact)) return finish(ServoOutcome::kBounds);
    int e = -1, s = 0;
    double u = 0.0, zero = 0.0;
    choose(e, s, u, zero);
    if (s == 0) return finish(ServoOutcome::kStopped);  // the error is least here
    if (!slide(e, s, zero)) return out_;
  }
  return finish(ServoOutcome::kStopped);
}

}  // namespace

ServoOutcome runVisionForce(const ModelWorld& world, const ImageModel& image, const Vec2& target,
                            const Vec2& start, const Contact& contact, double eta_px, double tilt,
                            double friction, bool record) {
  return VisionForceRun(world, image, target, eta_px, record).run(start, contact, tilt, friction);
}

}  // namespace viscon::sim_detail
