#include "trial_errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "viscon/common/check.h"

namespace viscon::sim_detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TrialPolicy::TrialPolicy(SplitMix64& rng, const ModelWorld& world, const Vec2& v, double theta,
                         double scale)
    : world_(&world), v_(v), theta_(theta) {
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

void TrialPolicy::reset() {
  if (kind_ != kRandom) return;
  rng_ = SplitMix64(seed_);
  end_ = 0.0;
  advanceTo(0.0);
}

void TrialPolicy::advanceTo(double time) {
  while (end_ <= time) {
    value_ = rng_.uniform(-1.0, 1.0);
    end_ += -mean_ * std::log1p(-rng_.uniform());  // exponential, mean mean_
  }
}

double TrialPolicy::choose(const PolicyEvent& event) {
  switch (kind_) {
    case kConstant:
      return s_;
    case kSwitching: {
      const auto passed =
          std::upper_bound(times_.begin(), times_.begin() + switches_, event.time) - times_.begin();
      return passed % 2 == 0 ? s_ : -s_;
    }
    case kRandom:
      advanceTo(event.time);
      return value_;
    case kPush: {
      if (event.edge < 0 || theta_ == 0.0) return s_;
      const auto& edges = world_->edges();
      Vec2 target = -edges[static_cast<std::size_t>(event.edge)].normal;
      if (event.next_edge >= 0) {
        const Vec2 both = target - edges[static_cast<std::size_t>(event.next_edge)].normal;
        if (both.norm() > 1e-9) target = both.normalized();
      }
      const double alpha = std::atan2(cross2(v_, target), v_.dot(target));
      return std::clamp(alpha / theta_, -1.0, 1.0);
    }
  }
  return 0.0;
}

double TrialPolicy::nextSwitch(double time) {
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

std::string TrialPolicy::describe() const {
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

Vec2 TrialNormalSensor::sense(const Vec2& a, const Vec2& b) {
  Vec2 n = a;
  if (a != b) {
    const double u = rng_.uniform();
    if (u < 0.4)
      n = a;
    else if (u < 0.8)
      n = b;
    else {
      const Vec2 m = (1.0 - (u - 0.8) / 0.2) * a + ((u - 0.8) / 0.2) * b;
      n = m.norm() > 1e-12 ? Vec2(m.normalized()) : a;
    }
  }
  return rotated(n, rng_.symmetric(delta_, 0.3));
}

}  // namespace viscon::sim_detail
