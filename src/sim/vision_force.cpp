#include "vision_force.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace viscon::sim_detail {

namespace {

// Arc length on edge e's line where the ray from c in direction d meets it, when it does in
// front of the camera (NaN when it does not, or when they are parallel).
double rayOnLine(const BoundaryEdge& e, const Vec2& c, const Vec2& d) {
  const double den = cross2(d, e.tangent);
  if (den == 0.0) return std::numeric_limits<double>::quiet_NaN();
  const double u = cross2(d, c - e.a) / den;
  if (!((e.a + u * e.tangent - c).dot(d) > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return u;
}

}  // namespace

ServoOutcome runVisionForce(const ModelWorld& world, const ImageModel& image, const Vec2& target,
                            const Vec2& start, const Contact& contact, double eta_px, double tilt,
                            double friction, bool record) {
  ServoOutcome out;
  out.point = start;
  out.contact = contact;
  if (record) out.path.push_back(start);
  const auto finish = [&](ServoOutcome::Kind kind) {
    out.kind = kind;
    if (record && out.path.back() != out.point) out.path.push_back(out.point);
    return out;
  };
  if (contact.free()) return finish(ServoOutcome::kNotInContact);
  if (std::isnan(image.image(start))) return finish(ServoOutcome::kOutOfView);
  // The servo nulls the sensed error: it stops where the true image is target − η.
  const double stop_xi = image.image(target) - eta_px * image.pixel();
  const Vec2 c = image.centre(), d = image.rayDirectionAt(stop_xi);
  // Pressed into the edge by more than the friction cone allows, the tangential command sticks.
  if (tilt >= 0.5 * std::numbers::pi - std::atan(friction)) return finish(ServoOutcome::kStopped);
  const auto& edges = world.edges();
  const auto edge = [&](int e) -> const BoundaryEdge& {
    return edges[static_cast<std::size_t>(e)];
  };
  const double tol = world.tolerance(), step = 1e-4 * world.diagonal();
  // Does |error| decrease from edge e's point at arc length u moving in `sense`? Where the
  // stop ray meets the line in front of the camera the error vanishes there; elsewhere the
  // image along the line is monotone, so a short step tells.
  const auto decreases = [&](int e, double u, int sense, double zero) {
    if (!std::isnan(zero)) return sense > 0 ? zero > u + tol : zero < u - tol;
    const BoundaryEdge& E = edge(e);
    const double h = std::min(step, 0.5 * world.edgeLength(e));
    const double here = std::abs(image.image(E.a + u * E.tangent) - stop_xi);
    const double ahead = std::abs(image.image(E.a + (u + sense * h) * E.tangent) - stop_xi);
    return ahead < here;
  };
  for (int guard = 0; guard < 4 * static_cast<int>(edges.size()) + 4; ++guard) {
    if (world.touchesBounds(out.contact)) return finish(ServoOutcome::kBounds);
    // The edge to slide along, and the sense in which the image error decreases.
    int e = out.contact.edge, sense = 0;
    double u = 0.0, zero = 0.0;
    if (out.contact.atVertex()) {
      const int A = out.contact.edge, B = out.contact.next;
      const double on_b = rayOnLine(edge(B), c, d), on_a = rayOnLine(edge(A), c, d);
      if (decreases(B, 0.0, 1, on_b)) {
        e = B, sense = 1, u = 0.0, zero = on_b;
      } else if (decreases(A, world.edgeLength(A), -1, on_a)) {
        e = A, sense = -1, u = world.edgeLength(A), zero = on_a;
      } else {
        return finish(ServoOutcome::kStopped);  // the error is least at this corner
      }
    } else {
      u = (out.point - edge(e).a).dot(edge(e).tangent);
      zero = rayOnLine(edge(e), c, d);
      if (decreases(e, u, 1, zero))
        sense = 1;
      else if (decreases(e, u, -1, zero))
        sense = -1;
      else
        return finish(ServoOutcome::kStopped);
    }
    const double length = world.edgeLength(e);
    if (!std::isnan(zero) && zero >= 0.0 && zero <= length) {
      out.point = edge(e).a + zero * edge(e).tangent;
      out.contact = {e, -1};
      if (zero == 0.0) out.contact = {world.previousEdge(e), e};
      if (zero == length) out.contact = {e, world.nextEdge(e)};
      if (std::isnan(image.image(out.point))) return finish(ServoOutcome::kOutOfView);
      return finish(ServoOutcome::kStopped);
    }
    // Slide to the corner ahead; the chain continues only across a concave corner.
    const bool forward = sense > 0;
    out.point = forward ? edge(e).b : edge(e).a;
    out.contact = forward ? Contact{e, world.nextEdge(e)} : Contact{world.previousEdge(e), e};
    if (record) out.path.push_back(out.point);
    if (std::isnan(image.image(out.point))) return finish(ServoOutcome::kOutOfView);
    if (world.touchesBounds(out.contact)) return finish(ServoOutcome::kBounds);
    if (world.cornerTurn(out.contact.edge) < 0) return finish(ServoOutcome::kLostContact);
  }
  return finish(ServoOutcome::kStopped);
}

}  // namespace viscon::sim_detail
