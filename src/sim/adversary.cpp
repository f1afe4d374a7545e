#include "viscon/sim/adversary.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <utility>
#include <vector>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {

// The tree search's choices at a decision point.
enum Choice : char { kLeft, kRight, kPush };

// Reactive policy of the tree search: decision k takes choices[k] (the last one after the
// list), evaluated at the event: the extremes, or the cone direction nearest the inward
// normal of what the point touches (the centre in free space).
class TreePolicy final : public VelocityPolicy {
 public:
  // Keeps a copy of the motion, so a kept counterexample replays after the task that found
  // it is gone.
  TreePolicy(const MotionModel& motion, std::vector<Choice> choices, std::vector<double> times)
      : unit_velocity_(motion.unitVelocity()),
        theta_(motion.cone_half_angle),
        choices_(std::move(choices)),
        times_(std::move(times)) {}

  void reset() override { decisions_ = 0; }
  double choose(const PolicyEvent& event) override {
    decisions_ = std::max(decisions_, event.decision + 1);
    const std::size_t k = std::min(static_cast<std::size_t>(event.decision), choices_.size() - 1);
    switch (choices_[k]) {
      case kLeft:
        return 1.0;
      case kRight:
        return -1.0;
      case kPush:
        return push(event);
    }
    return 0.0;
  }
  double nextSwitch(double time) override { return nextTimeAfter(times_, time); }
  std::string describe() const override {
    static constexpr char kName[] = {'L', 'R', 'N'};
    std::string out = "reactive tree ";
    for (std::size_t i = 0; i < choices_.size(); ++i) {
      if (i > 0) out += ',';
      out += kName[choices_[i]];
    }
    if (!times_.empty()) {
      out += " deciding also at t=";
      for (std::size_t i = 0; i < times_.size(); ++i) {
        if (i > 0) out += ',';
        out += format(times_[i]);
      }
    }
    return out;
  }
  int decisions() const { return decisions_; }
  const std::vector<Choice>& choices() const { return choices_; }

 private:
  // The cone direction nearest the inward normal of what is touched; the centre in free
  // space.
  double push(const PolicyEvent& event) const {
    if (event.inward.isZero()) return 0.0;
    return coneCoordinateToward(unit_velocity_, theta_, event.inward);
  }

  Vec2 unit_velocity_;
  double theta_;
  std::vector<Choice> choices_;
  std::vector<double> times_;
  int decisions_ = 0;
};

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::vector<double> evenTimes(double total, int count) {
  std::vector<double> out;
  for (int k = 1; k <= count; ++k) out.push_back(total * k / (count + 1));
  return out;
}

// Runs policies until one fails or the budget is spent.
class Search {
 public:
  Search(const MotionTask& task, const Vec2& start, const AdversaryOptions& options)
      : task_(task), start_(start), options_(options) {}

  bool exhausted() const { return runs_ >= options_.max_runs; }
  const std::optional<Counterexample>& found() const { return found_; }
  std::optional<Counterexample> take() { return std::move(found_); }
  double longest() const { return longest_; }

  // Runs `policy`; keeps it when it fails. Returns true when the search should stop.
  bool attempt(std::unique_ptr<VelocityPolicy> policy) {
    ++runs_;
    Outcome out = task_.run(start_, *policy, options_.run);
    if (out.success()) {
      longest_ = std::max(longest_, out.time);
      return exhausted();
    }
    found_ = Counterexample{std::move(policy), std::move(out), runs_};
    return true;
  }
  // The same for a policy the caller keeps inspecting (the tree search): `policy` is copied
  // into the counterexample on failure.
  bool attempt(TreePolicy& policy) {
    ++runs_;
    Outcome out = task_.run(start_, policy, options_.run);
    if (out.success()) {
      longest_ = std::max(longest_, out.time);
      return exhausted();
    }
    found_ = Counterexample{std::make_unique<TreePolicy>(policy), std::move(out), runs_};
    return true;
  }

 private:
  const MotionTask& task_;
  Vec2 start_;
  const AdversaryOptions& options_;
  std::size_t runs_ = 0;
  double longest_ = 0.0;
  std::optional<Counterexample> found_;
};

}  // namespace

bool AdversaryOptions::isValid(std::string* why) const {
  const auto fail = [&](const std::string& message) {
    if (why) *why = message;
    return false;
  };
  if (interior_directions < 0 || switch_times < 0 || tree_depth < 0 || tree_switch_times < 0 ||
      random_policies < 0)
    return fail(
        "counts (interior_directions, switch_times, tree_depth, tree_switch_times, "
        "random_policies) must be >= 0");
  if (tree_depth > 16) return fail("tree_depth must be <= 16, got " + std::to_string(tree_depth));
  if (!(random_mean_fraction > 0.0) || !std::isfinite(random_mean_fraction))
    return fail("random_mean_fraction must be finite and > 0, got " + format(random_mean_fraction));
  if (max_runs == 0) return fail("max_runs must be > 0");
  std::string run_why;
  if (!run.isValid(&run_why)) return fail("run: " + run_why);
  return true;
}

std::string Counterexample::briefReport() const {
  return (policy ? policy->describe() : std::string("?")) + ": " + outcome.briefReport() +
         " (run " + std::to_string(runs) + ")";
}

std::optional<Counterexample> findFailure(const MotionTask& task, const Vec2& start,
                                          const AdversaryOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("adversary options: " + why);
  Search search(task, start, options);

  // 1. Constant directions.
  std::vector<double> constants{-1.0, 1.0, 0.0};
  for (int k = 1; k <= options.interior_directions; ++k)
    constants.push_back(-1.0 + 2.0 * k / (options.interior_directions + 1));
  for (const double s : constants)
    if (search.attempt(std::make_unique<ConstantPolicy>(s))) return search.take();
  // With no cone, or a run that ends at once, every policy does the same.
  const double total = search.longest();
  if (task.motion().cone_half_angle == 0.0 || !(total > 0.0) || !std::isfinite(total))
    return std::nullopt;

  // 2. One switch between the extremes.
  for (const double t : evenTimes(total, options.switch_times)) {
    if (search.attempt(std::make_unique<SwitchingPolicy>(-1.0, 1.0, std::vector<double>{t})) ||
        search.attempt(std::make_unique<SwitchingPolicy>(1.0, -1.0, std::vector<double>{t})))
      return search.take();
  }

  // 3. Tree search over the decision points, breadth first (shortest sequences first). A
  // child repeating its parent's last choice is the parent's own run, so it is skipped.
  const std::vector<double> tree_times = evenTimes(total, options.tree_switch_times);
  std::deque<std::vector<Choice>> queue;
  if (options.tree_depth > 0)
    for (const Choice c : {kLeft, kRight, kPush}) queue.push_back({c});
  while (!queue.empty()) {
    TreePolicy policy(task.motion(), std::move(queue.front()), tree_times);
    queue.pop_front();
    if (search.attempt(policy)) return search.take();
    const std::size_t depth = policy.choices().size();
    if (static_cast<int>(depth) >= options.tree_depth ||
        policy.decisions() <= static_cast<int>(depth))
      continue;  // no decision left beyond the prefix
    for (const Choice c : {kLeft, kRight, kPush}) {
      if (c == policy.choices().back()) continue;
      std::vector<Choice> child = policy.choices();
      child.push_back(c);
      queue.push_back(std::move(child));
    }
  }

  // 4. Random piecewise-constant policies.
  for (int i = 0; i < options.random_policies; ++i) {
    const std::uint64_t seed = splitmix(options.seed + static_cast<std::uint64_t>(i));
    if (search.attempt(std::make_unique<RandomPolicy>(seed, options.random_mean_fraction * total)))
      return search.take();
  }
  return search.take();
}

std::optional<Counterexample> findFailure(const ModelWorld& world, const Vec2& start,
                                          const MotionModel& motion, const Termination& termination,
                                          const Goal& goal, const AdversaryOptions& options) {
  return findFailure(MotionTask(world, motion, termination, goal), start, options);
}

}  // namespace viscon
