// What a servo task's controller sees before the motion: P̂'s marker, the feature's image
// line and the goal mark — the exact images (kinematic world) or what the vision pipeline
// extracts from a rendered frame (physics world).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "servo_run.h"
#include "viscon/surfaces/segment_feature.h"
#include "viscon/vision/edge_extractor.h"

namespace viscon::servo_detail {

namespace {

Observation missing(std::string why) {
  Observation ob;
  ob.ok = false;
  ob.why = std::move(why);
  return ob;
}

Vec3 pixelToWorld(const Camera& camera, const Vec2& uv, double depth) {
  return camera.unprojectAtDepth(camera.fromPixel(uv), depth);
}

}  // namespace

Observation TaskRun::observe(const JointVector& q, bool want_goal) {
  return psim_ ? observeRendered(q, want_goal) : observeExact(q);
}

// The kinematic world: the true camera's exact images.
Observation TaskRun::observeExact(const JointVector& q) const {
  Observation ob;
  KinematicsWorkspace ws(su_.arm);
  const Vec3 p = su_.arm.pointPosition(q, task_.point_in_tool, ws);
  const auto uv = cam_.projectToPixel(p);
  if (!uv || !cam_.inFieldOfView(p)) return missing("P̂ is not in the camera's view at the start");
  ob.marker = *uv;
  if (su_.edge)
    ob.edge_from = *cam_.projectToPixel(su_.edge->from),
    ob.edge_to = *cam_.projectToPixel(su_.edge->to);
  const auto g = cam_.projectToPixel(task_.cell.goalMark());
  if (g) ob.goal = *g;
  return ob;
}

// The physics world: the frame rendered with the arm at q, read by the vision pipeline. The
// feature is looked for where the controller's model of the camera and the nominal cell
// predict it; its ends' distance from the true edge's image goes to the report.
Observation TaskRun::observeRendered(const JointVector& q, bool want_goal) {
  Observation ob;
  const physics::Frame& f = psim_->look(q);
  const vision::ImageView view{f.width, f.height, f.rgb.data()};
  const vision::MarkerResult m = vision::extractMarker(view);
  if (!m.ok())
    return missing(std::string("P̂'s marker is not visible at the start (") +
                   std::string(vision::toString(m.status)) + ")");
  ob.marker = m.centroid;
  if (su_.edge) {
    const Camera& model_cam = su_.model.camera;
    const auto a = model_cam.projectToPixel(su_.edge->from),
               b = model_cam.projectToPixel(su_.edge->to);
    if (!a || !b) return missing("the feature is behind the controller's camera");
    vision::EdgeOptions eo;
    eo.exclude.push_back(
        {m.centroid, 4.0 * std::sqrt(std::max(m.area, 1.0) / std::numbers::pi) + 4});
    const vision::EdgeResult e = vision::extractEdge(view, *a, *b, eo);
    if (!e.ok())
      return missing("feature '" + task_.feature + "' not found in the image (" +
                     std::string(vision::toString(e.status)) + ")");
    ob.edge_from = e.from, ob.edge_to = e.to, ob.edge_points = e.samples;
    const auto ta = cam_.projectToPixel(su_.edge->from), tb = cam_.projectToPixel(su_.edge->to);
    report_.edge_error_px = std::max(
        report_.edge_error_px, std::max(std::abs(e.distance(*ta)), std::abs(e.distance(*tb))));
  }
  if (want_goal) {
    vision::MarkerOptions go;
    go.colour = vision::MarkColour::kGreen;
    const vision::MarkerResult g = vision::extractMarker(view, go);
    if (!g.ok()) return missing("the goal mark is not visible");
    ob.goal = g.centroid;
  }
  return ob;
}

// The observed feature as a surface of the controller's camera: its image curve is the
// observed line; its points are that line back-projected at the model's depth of the edge.
VisualSurface TaskRun::observedSurface(const Observation& ob) const {
  const Camera& model_cam = su_.model.camera;
  const double d0 = model_cam.depth(su_.edge->from), d1 = model_cam.depth(su_.edge->to);
  return VisualSurface(model_cam, SegmentFeature(pixelToWorld(model_cam, ob.edge_from, d0),
                                                 pixelToWorld(model_cam, ob.edge_to, d1)));
}

}  // namespace viscon::servo_detail
