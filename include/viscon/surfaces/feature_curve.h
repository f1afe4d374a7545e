// Any object feature curve X(tau) that can generate a 3-D visual constraint surface.
#pragma once

#include <string>
#include <utility>
#include <variant>

#include "viscon/common/types.h"
#include "viscon/surfaces/ellipse_arc_feature.h"
#include "viscon/surfaces/polyline_feature.h"
#include "viscon/surfaces/segment_feature.h"

namespace viscon {

/// The feature curve X(tau) of paper eq. (2): a segment, a polyline or an elliptical arc
/// (occluding contours are built as one of these, see occluding_contour.h). A value type
/// that holds one of the three and forwards to it; the visual surface uses the kind to
/// pick a closed form (plane for straight pieces, quadric cone for arcs).
class FeatureCurve {
 public:
  enum class Kind { kSegment, kPolyline, kEllipseArc };

  FeatureCurve(SegmentFeature segment) : curve_(std::move(segment)) {}     // NOLINT
  FeatureCurve(PolylineFeature polyline) : curve_(std::move(polyline)) {}  // NOLINT
  FeatureCurve(EllipseArcFeature arc) : curve_(std::move(arc)) {}          // NOLINT

  Kind kind() const { return static_cast<Kind>(curve_.index()); }
  /// The held curve, or nullptr when it is of another kind.
  const SegmentFeature* segment() const { return std::get_if<SegmentFeature>(&curve_); }
  const PolylineFeature* polyline() const { return std::get_if<PolylineFeature>(&curve_); }
  const EllipseArcFeature* ellipseArc() const { return std::get_if<EllipseArcFeature>(&curve_); }

  /// The parameter range [tauMin(), tauMax()] of the feature (see each kind).
  double tauMin() const;
  double tauMax() const;
  /// X(tau), world metres.
  Vec3 point(double tau) const;
  /// dX/dtau, world metres per unit tau.
  Vec3 derivative(double tau) const;
  /// The held curve's describe(), for messages.
  std::string describe() const;

 private:
  std::variant<SegmentFeature, PolylineFeature, EllipseArcFeature> curve_;
};

}  // namespace viscon
