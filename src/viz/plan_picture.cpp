#include "viscon/viz/plan_picture.h"

#include <algorithm>
#include <limits>
#include <numbers>
#include <string>

namespace viscon {

namespace {

std::vector<std::pair<Vec2, Vec2>> toPairs(const std::vector<Segment>& segments) {
  std::vector<std::pair<Vec2, Vec2>> out;
  out.reserve(segments.size());
  for (const Segment& s : segments) out.emplace_back(s.a, s.b);
  return out;
}

double pointSegmentDistance(const Vec2& p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (s.a + t * d)).norm();
}

// Distance between two segments that do not cross (end points against segments suffices
// for drawing; crossing segments give a small value anyway).
double segmentDistance(const Segment& u, const Segment& v) {
  return std::min({pointSegmentDistance(u.a, v), pointSegmentDistance(u.b, v),
                   pointSegmentDistance(v.a, u), pointSegmentDistance(v.b, u)});
}

// Where `step` starts, drawn from the expected set of the step before it: the middle of the
// previous expected segment nearest to where `step` ends (its own expected set), so the
// cone sits where the motion it commands mostly happens; without segments, the middle of
// the bounding box of the previous expected region.
Vec2 startOf(const PlanStep& previous, const PlanStep& step, const Vec2& fallback) {
  const std::vector<Segment>& from = previous.expected_segments;
  if (!from.empty()) {
    const Segment* best = &from.front();
    double best_d = std::numeric_limits<double>::infinity();
    for (const Segment& s : from) {
      double d = -(s.b - s.a).norm();  // no target: the longest piece
      if (!step.expected_segments.empty()) {
        d = std::numeric_limits<double>::infinity();
        for (const Segment& e : step.expected_segments) d = std::min(d, segmentDistance(s, e));
      }
      if (d < best_d) {
        best_d = d;
        best = &s;
      }
    }
    return 0.5 * (best->a + best->b);
  }
  if (!previous.expected_region.empty()) {
    const Box box = previous.expected_region.boundingBox();
    return 0.5 * (box.lo() + box.hi());
  }
  return fallback;
}

}  // namespace

std::vector<PreimageDrawing> planPreimages(const Plan& plan) {
  std::vector<PreimageDrawing> out;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    PreimageDrawing d;
    d.step = static_cast<int>(i + 1);
    if (!s.preimage.empty()) d.region = s.preimage.polygons();
    d.segments = toPairs(s.preimage_segments);
    if (!d.region.empty() || !d.segments.empty()) out.push_back(std::move(d));
  }
  return out;
}

std::vector<ExpectedSetDrawing> planExpectedSets(const Plan& plan) {
  std::vector<ExpectedSetDrawing> out;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    ExpectedSetDrawing e;
    e.step = static_cast<int>(i + 1);
    e.segments = toPairs(s.expected_segments);
    if (!s.expected_region.empty()) e.region = s.expected_region.polygons();
    if (!e.segments.empty() || !e.region.empty()) out.push_back(std::move(e));
  }
  return out;
}

std::vector<VelocityConeDrawing> planCones(const Scene& scene, const Plan& plan, double length) {
  std::vector<VelocityConeDrawing> out;
  const double theta = scene.uncertainty.control_cone_deg * std::numbers::pi / 180.0;
  Vec2 apex = scene.uncertainty.start_center;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    if (i > 0) apex = startOf(plan.steps[i - 1], s, apex);
    if (s.action == PlanStep::Action::kVisualCompliant) continue;
    if (!(s.velocity.norm() > 0)) continue;
    VelocityConeDrawing c;
    c.apex = apex;
    c.velocity = s.velocity;
    c.half_angle = s.action == PlanStep::Action::kMove ? theta : 0.0;
    c.length = length;
    c.label = "v";
    c.label.append(std::to_string(i + 1));
    out.push_back(c);
  }
  return out;
}

PlanDrawReport drawPlan(Canvas& canvas, const Scene& scene, const Plan& plan,
                        const PlanDrawOptions& options) {
  PlanDrawReport report;
  if (plan.steps.empty()) return report;
  if (options.preimages) {
    const std::vector<PreimageDrawing> pre = planPreimages(plan);
    drawPreimages(canvas, pre, options.palette);
    report.preimages = static_cast<int>(pre.size());
  }
  if (options.expected) {
    const std::vector<ExpectedSetDrawing> sets = planExpectedSets(plan);
    drawExpectedSets(canvas, sets, options.palette);
    report.expected_sets = static_cast<int>(sets.size());
  }
  if (options.cones) {
    const double size =
        options.cone_fraction * std::max(scene.bounds.width(), scene.bounds.height());
    const std::vector<VelocityConeDrawing> cones = planCones(scene, plan, size);
    drawVelocityCones(canvas, cones, options.palette);
    report.cones = static_cast<int>(cones.size());
  }
  return report;
}

}  // namespace viscon
