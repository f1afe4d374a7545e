// A chain of straight edges (an object outline made of several segments).
#pragma once

#include <string>
#include <vector>

#include "viscon/common/types.h"
#include "viscon/surfaces/segment_feature.h"

namespace viscon {

/// A polyline feature through points P_0 .. P_{n-1} (world coordinates, metres), n >= 2.
/// The parameter tau runs over [0, n - 1]; on piece i (tau in [i, i + 1]):
///   X(tau) = P_i + (tau - i) (P_{i+1} - P_i),   dX/dtau = P_{i+1} - P_i.
/// At an interior vertex tau = i the derivative is that of the piece that starts there
/// (the right derivative); at tau = n - 1 it is that of the last piece. Outside [0, n - 1]
/// point() extends the first and last pieces along their lines.
class PolylineFeature {
 public:
  /// Throws InputError with fewer than 2 points, a non-finite point, or two consecutive
  /// points that coincide (|P_{i+1} - P_i| <= 1e-12 max(|P_i|, |P_{i+1}|)).
  explicit PolylineFeature(std::vector<Vec3> points);

  const std::vector<Vec3>& points() const { return points_; }
  /// Number of straight pieces, n - 1.
  int pieceCount() const { return static_cast<int>(points_.size()) - 1; }
  /// Piece i as a segment, i in [0, pieceCount()); its tau 0..1 is this curve's i..i+1.
  SegmentFeature piece(int i) const;
  /// The piece that holds tau: floor(tau) clamped to [0, pieceCount() - 1].
  int pieceIndex(double tau) const;

  static constexpr double tauMin() { return 0.0; }
  double tauMax() const { return static_cast<double>(pieceCount()); }

  /// X(tau), metres (see the class comment).
  Vec3 point(double tau) const;
  /// dX/dtau on the piece pieceIndex(tau), metres per unit tau.
  Vec3 derivative(double tau) const;
  /// "polyline of n points starting at (x, y, z)", for messages.
  std::string describe() const;

 private:
  std::vector<Vec3> points_;
};

}  // namespace viscon
