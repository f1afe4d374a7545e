#include "viscon/sim/cone_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "viscon/common/check.h"

namespace viscon {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

ConePolicy::ConePolicy(SplitMix64& rng, const Vec2& v, double theta, double scale)
    : v_(v), theta_(theta) {
  const double u = rng.uniform();
  s_ = rng.uniform() < 0.5 ? -1.0 : 1.0;
  if (u < 0.15) {
    kind_ = kConstant;
    s_ = rng.uniform(-1.0, 1.0);
  } else if (u < 0.35) {
    kind_ = kConstant;  // a cone extreme
  } else if (u < 0.6) {
    kind_ = kSwitching;
    switches_ = 1 + static_cast<int>(rng.next() % 4);
    for (int i = 0; i < switches_; ++i)
      times_[static_cast<std::size_t>(i)] = rng.uniform(0.0, scale);
    std::sort(times_.begin(), times_.begin() + switches_);
    // Equal draws are vanishingly rare; keep the times strictly increasing.
    for (int i = 1; i < switches_; ++i)
      times_[static_cast<std::size_t>(i)] =
          std::max(times_[static_cast<std::size_t>(i)],
                   std::nextafter(times_[static_cast<std::size_t>(i - 1)], kInf));
    if (times_[0] <= 0.0) times_[0] = 1e-9 * scale;
  } else if (u < 0.85) {
    kind_ = kRandom;
    seed_ = rng.next();
    // Mean piece durations from 0.5 % to 50 % of the scale, log-uniform.
    mean_ = scale * 0.005 * std::pow(100.0, rng.uniform());
  } else {
    kind_ = kPush;
  }
}

void ConePolicy::reset() {
  if (kind_ != kRandom) return;
  rng_ = SplitMix64(seed_);
  start_ = end_ = 0.0;
  advanceTo(0.0);
}

void ConePolicy::advanceTo(double time) {
  while (end_ <= time) {
    value_ = rng_.uniform(-1.0, 1.0);
    start_ = end_;
    end_ += -mean_ * std::log1p(-rng_.uniform());  // exponential, mean mean_
  }
}

double ConePolicy::coordinateAt(double time, const Vec2& inward) {
  switch (kind_) {
    case kConstant:
      return s_;
    case kSwitching: {
      const auto passed =
          std::upper_bound(times_.begin(), times_.begin() + switches_, time) - times_.begin();
      return passed % 2 == 0 ? s_ : -s_;
    }
    case kRandom:
      advanceTo(time);
      return value_;
    case kPush:
      if (inward.isZero() || theta_ == 0.0) return s_;
      return coneCoordinateToward(v_, theta_, inward);
  }
  return 0.0;
}

double ConePolicy::choose(const PolicyEvent& event) {
  return coordinateAt(event.time, event.inward);
}

double ConePolicy::nextSwitch(double time) {
  switch (kind_) {
    case kSwitching:
      for (int i = 0; i < switches_; ++i)
        if (times_[static_cast<std::size_t>(i)] > time) return times_[static_cast<std::size_t>(i)];
      return kInf;
    case kRandom:
      advanceTo(time);
      return end_;
    default:
      return kInf;
  }
}

double ConePolicy::lastScheduledSwitch() const {
  switch (kind_) {
    case kSwitching:
      return times_[static_cast<std::size_t>(switches_ - 1)];
    case kRandom:
      return kInf;
    default:
      return 0.0;
  }
}

double ConePolicy::sinceChange(double time) {
  switch (kind_) {
    case kSwitching: {
      double last = 0.0;
      for (int i = 0; i < switches_ && times_[static_cast<std::size_t>(i)] <= time; ++i)
        last = times_[static_cast<std::size_t>(i)];
      return time - last;
    }
    case kRandom:
      advanceTo(time);
      return time - start_;
    default:
      return time;
  }
}

std::string ConePolicy::describe() const {
  switch (kind_) {
    case kConstant:
      return "constant s=" + format(s_);
    case kSwitching: {
      std::string out = "switching s=" + format(s_) + "/" + format(-s_) + " at t=";
      for (int i = 0; i < switches_; ++i) {
        if (i > 0) out += ',';
        out += format(times_[static_cast<std::size_t>(i)]);
      }
      return out;
    }
    case kRandom:
      return "random seed=" + std::to_string(seed_) + " mean duration=" + format(mean_);
    case kPush:
      return "push into contacts, else s=" + format(s_);
  }
  return "?";
}

}  // namespace viscon
