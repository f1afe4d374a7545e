#include "viscon/physics/release_detector.h"

#include <algorithm>
#include <cmath>

#include "viscon/common/error.h"

namespace viscon::physics {

ReleaseDetector::ReleaseDetector(double threshold, int window, const std::deque<Vec2>& history)
    : threshold_(threshold), window_(window) {
  VISCON_CHECK(threshold >= 0.0 && window >= 1, "release detector: threshold < 0 or window < 1");
  const std::size_t keep = std::min(history.size(), static_cast<std::size_t>(window));
  for (auto it = history.end() - static_cast<std::ptrdiff_t>(keep); it != history.end(); ++it)
    push(*it);
  touched_ = filtered().norm() > threshold_;
}

void ReleaseDetector::push(const Vec2& force) {
  samples_.push_back(force);
  if (static_cast<int>(samples_.size()) > window_) samples_.pop_front();
}

bool ReleaseDetector::update(const Vec2& force) {
  push(force);
  const bool above = filtered().norm() > threshold_;
  touched_ = touched_ || above;
  return touched_ && !above;
}

Vec2 ReleaseDetector::filtered() const {
  // Summed afresh (a few tens of samples): a window of zeros reads exactly zero.
  Vec2 sum = Vec2::Zero();
  for (const Vec2& f : samples_) sum += f;
  return samples_.empty() ? sum : Vec2(sum / static_cast<double>(samples_.size()));
}

int ReleaseDetector::windowFor(double travel, double speed, double h, int max_window) {
  const double n = std::floor(travel / (2.0 * speed * h));
  if (!(n >= 1.0)) return 1;
  return static_cast<int>(std::min(n, static_cast<double>(std::max(max_window, 1))));
}

}  // namespace viscon::physics
