#include "viscon/sim/velocity_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void requireConeCoordinate(double s, const std::string& what) {
  if (!(s >= -1.0 && s <= 1.0))
    throw InputError(what + ": expected a cone coordinate in [-1, 1], got " + format(s));
}

std::vector<double> checkedTimes(std::vector<double> times, const std::string& what) {
  for (std::size_t i = 0; i < times.size(); ++i) {
    const std::string name = what + " switch time " + std::to_string(i);
    requirePositive(times[i], name);
    if (i > 0 && !(times[i] > times[i - 1]))
      throw InputError(name + ": expected times in strictly increasing order, got " +
                       format(times[i]) + " after " + format(times[i - 1]));
  }
  return times;
}

std::string join(const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    out += format(values[i]);
  }
  return out;
}

}  // namespace

double coneCoordinateToward(const Vec2& v, double theta, const Vec2& target) {
  if (theta == 0.0) return 0.0;
  const double alpha = std::atan2(cross2(v, target), v.dot(target));
  return std::clamp(alpha / theta, -1.0, 1.0);
}

double nextTimeAfter(const std::vector<double>& times, double time) {
  const auto it = std::upper_bound(times.begin(), times.end(), time);
  return it == times.end() ? kInf : *it;
}

ConstantPolicy::ConstantPolicy(double s) : s_(s) {
  requireConeCoordinate(s, "constant policy");
}

double ConstantPolicy::nextSwitch(double) {
  return kInf;
}

std::string ConstantPolicy::describe() const {
  return "constant s=" + format(s_);
}

SwitchingPolicy::SwitchingPolicy(double first, double second, std::vector<double> switch_times)
    : first_(first),
      second_(second),
      times_(checkedTimes(std::move(switch_times), "switching policy")) {
  requireConeCoordinate(first, "switching policy first direction");
  requireConeCoordinate(second, "switching policy second direction");
}

double SwitchingPolicy::choose(const PolicyEvent& event) {
  // The number of switches at or before event.time decides which direction holds.
  const auto passed = std::upper_bound(times_.begin(), times_.end(), event.time) - times_.begin();
  return passed % 2 == 0 ? first_ : second_;
}

double SwitchingPolicy::nextSwitch(double time) {
  return nextTimeAfter(times_, time);
}

std::string SwitchingPolicy::describe() const {
  return "switching s=" + format(first_) + "/" + format(second_) + " at t=" + join(times_);
}

RandomPolicy::RandomPolicy(std::uint64_t seed, double mean_duration)
    : seed_(seed), mean_(mean_duration), rng_(seed) {
  requirePositive(mean_duration, "random policy mean duration");
}

void RandomPolicy::setSeed(std::uint64_t seed) {
  seed_ = seed;
  reset();
}

void RandomPolicy::reset() {
  rng_.seed(seed_);
  end_ = 0.0;
  advanceTo(0.0);
}

void RandomPolicy::advanceTo(double time) {
  // Draw pieces until the current one covers `time`; the first call draws the first piece.
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::exponential_distribution<double> duration(1.0 / mean_);
  while (end_ <= time) {
    value_ = coordinate(rng_);
    end_ += duration(rng_);
  }
}

double RandomPolicy::choose(const PolicyEvent& event) {
  advanceTo(event.time);
  return value_;
}

double RandomPolicy::nextSwitch(double time) {
  advanceTo(time);
  return end_;
}

std::string RandomPolicy::describe() const {
  return "random seed=" + std::to_string(seed_) + " mean duration=" + format(mean_);
}

ReactivePolicy::ReactivePolicy(Chooser chooser, std::vector<double> switch_times, std::string name)
    : chooser_(std::move(chooser)),
      times_(checkedTimes(std::move(switch_times), "reactive policy")),
      name_(std::move(name)) {
  if (!chooser_) throw InputError("reactive policy: expected a callback, got an empty one");
}

double ReactivePolicy::nextSwitch(double time) {
  return nextTimeAfter(times_, time);
}

ChoiceSequencePolicy::ChoiceSequencePolicy(std::vector<double> choices,
                                           std::vector<double> switch_times)
    : choices_(std::move(choices)),
      times_(checkedTimes(std::move(switch_times), "choice sequence policy")) {
  if (choices_.empty()) throw InputError("choice sequence policy: expected at least one choice");
  for (std::size_t i = 0; i < choices_.size(); ++i)
    requireConeCoordinate(choices_[i], "choice sequence policy choice " + std::to_string(i));
}

double ChoiceSequencePolicy::choose(const PolicyEvent& event) {
  ++decisions_;
  const std::size_t k = static_cast<std::size_t>(std::max(event.decision, 0));
  return choices_[std::min(k, choices_.size() - 1)];
}

double ChoiceSequencePolicy::nextSwitch(double time) {
  return nextTimeAfter(times_, time);
}

std::string ChoiceSequencePolicy::describe() const {
  std::string out = "choices s=" + join(choices_);
  if (!times_.empty()) out += " decide also at t=" + join(times_);
  return out;
}

}  // namespace viscon
