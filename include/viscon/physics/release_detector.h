// The release predicate of the physics world (StopOn::kRelease, docs/simulation.md): the
// sensed contact force, filtered, drops to the contact threshold after it has been above it
// during this step.
#pragma once

#include <deque>

#include "viscon/common/types.h"

namespace viscon::physics {

/// A moving mean of the sensed contact force over the last `window` physics steps, and the
/// release predicate on it: it fires at the first sample where the filtered force is at or
/// below `threshold` once the filtered force has been above it since the detector was made
/// (the history it is made with counts, so a step that starts in contact may fire at its
/// first sample).
///
/// Delay: a force that is zero from sample k on leaves the mean at zero from sample
/// k + window − 1 on, so the predicate fires at most `window` samples after the last sample
/// in contact (earlier when the force was small). At speeds up to v the robot travels at
/// most window · h · v between the last sample in contact and the firing (h: the physics
/// step), and so at most that far past the true lift-off, which lies between that sample
/// and the next.
class ReleaseDetector {
 public:
  /// `threshold` in newtons (≥ 0), `window` ≥ 1 samples; `history`: the forces sensed before
  /// this step, oldest first (the last `window` of them are kept).
  ReleaseDetector(double threshold, int window, const std::deque<Vec2>& history = {});

  /// Feeds the force sensed after one physics step; true when the predicate fires (and from
  /// then on while the filtered force stays at or below the threshold).
  bool update(const Vec2& force);
  /// The mean of the last `window` samples (zero before any).
  Vec2 filtered() const;
  /// Has the filtered force been above the threshold (this step, or in the history)?
  bool touched() const { return touched_; }
  int window() const { return window_; }

  /// The fewest samples a window may have: MuJoCo's soft contacts drop out for single
  /// physics steps while a robot slides along a face (measured on the ledge of
  /// tests/sim/data/ledge.yaml), and a mean over 4 samples rides through such a dropout.
  static constexpr int kMinWindow = 4;

  /// The longest window whose delay keeps the travel between losing contact and the firing
  /// within half of `travel` at `speed` (window · h · speed ≤ travel / 2), with physics step
  /// `h`, capped at `max_window` samples: max(1, min(max_window, ⌊travel / (2 speed h)⌋)).
  /// Half, as a margin for a robot that moves faster than its commanded speed for a moment
  /// as a contact lets go. A result below kMinWindow means the travel is too short to
  /// sense: the physics executor rejects such a step.
  static int windowFor(double travel, double speed, double h, int max_window);

 private:
  void push(const Vec2& force);

  double threshold_;
  int window_;
  std::deque<Vec2> samples_;
  bool touched_ = false;
};

}  // namespace viscon::physics
