#include "sacher/envs/bit_flipping_env.h"

#include <cmath>
#include <memory>

#include "sacher/core/check.h"

namespace sacher::envs {

namespace {

bool same_bits(const float* a, const float* b, int n) {
  for (int i = 0; i < n; ++i)
    if (a[i] != b[i]) return false;
  return true;
}

}  // namespace

BitFlippingConfig load_bit_flipping_config(core::Config& node) {
  BitFlippingConfig c;
  c.n_bits = node.get("n_bits", c.n_bits, core::at_least(1));
  c.max_steps = node.get("max_steps", c.n_bits, core::at_least(1));
  c.goal = node.get("goal", c.goal, core::one_of({"random", "ones"}));
  return c;
}

BitFlippingEnv::BitFlippingEnv(BitFlippingConfig config) : config_(std::move(config)), rng_(0) {
  SACHER_CHECK(config_.n_bits >= 1,
               "bit_flipping env: n_bits must be >= 1, got " << config_.n_bits);
  SACHER_CHECK(config_.max_steps >= 1,
               "bit_flipping env: max_steps must be >= 1, got " << config_.max_steps);
  SACHER_CHECK(config_.goal == "random" || config_.goal == "ones",
               "bit_flipping env: goal: expected one of {random, ones}, got " << config_.goal);
  const int n = config_.n_bits;
  spec_.id = "bit-flipping-v0";
  spec_.obs_dim = n;
  spec_.goal_dim = n;
  spec_.action_dim = n;
  spec_.max_steps = config_.max_steps;
  spec_.action_scale.assign(n, 1.0f);
  spec_.headline = Headline::kSuccess;
  for (GoalObs* o : {&obs_, &result_.obs}) {
    o->observation.assign(n, 0.0f);
    o->achieved_goal.assign(n, 0.0f);
    o->desired_goal.assign(n, 0.0f);
  }
}

Task BitFlippingEnv::sample_task(core::Rng& rng) const {
  const int n = config_.n_bits;
  Task task(2 * n, 1.0);
  if (config_.goal == "random")
    for (int i = 0; i < n; ++i) task[n + i] = static_cast<double>(rng() & 1u);
  for (;;) {
    bool same = true;
    for (int i = 0; i < n; ++i) {
      task[i] = static_cast<double>(rng() & 1u);
      same = same && task[i] == task[n + i];
    }
    if (!same) return task;
  }
}

const GoalObs& BitFlippingEnv::reset(const Task& task) {
  const int n = config_.n_bits;
  SACHER_CHECK(static_cast<int>(task.size()) == 2 * n,
               "bit_flipping env: a task is [start bits..., goal bits...] ("
                   << 2 * n << " numbers), got " << task.size());
  for (double bit : task)
    SACHER_CHECK(bit == 0.0 || bit == 1.0,
                 "bit_flipping env: task bits must be 0 or 1, got " << bit);
  for (int i = 0; i < n; ++i) {
    obs_.observation[i] = static_cast<float>(task[i]);
    obs_.desired_goal[i] = static_cast<float>(task[n + i]);
  }
  obs_.achieved_goal = obs_.observation;
  result_.obs = obs_;
  t_ = 0;
  done_ = false;
  return obs_;
}

const StepResult& BitFlippingEnv::step(const float* action) {
  SACHER_CHECK(!done_, "bit_flipping env: step() after the episode ended; call reset() first");
  const int n = config_.n_bits;
  for (int i = 0; i < n; ++i)
    SACHER_CHECK(std::isfinite(action[i]), "bit_flipping env: action " << i << " is not finite");
  StepResult& r = result_;
  // result_.obs holds the state before the step (reset() copies it there).
  for (int i = 0; i < n; ++i)
    if (action[i] > 0) r.obs.observation[i] = 1.0f - r.obs.observation[i];
  r.obs.achieved_goal = r.obs.observation;
  ++t_;
  compute_reward(r.obs.observation.data(), r.obs.achieved_goal.data(), r.obs.desired_goal.data(), 1,
                 &r.reward);
  uint8_t terminated = 0;
  compute_terminated(r.obs.observation.data(), r.obs.achieved_goal.data(),
                     r.obs.desired_goal.data(), 1, &terminated);
  r.terminated = terminated != 0;
  r.truncated = !r.terminated && t_ >= config_.max_steps;
  double d2 = 0;
  for (int i = 0; i < n; ++i) d2 += r.obs.achieved_goal[i] != r.obs.desired_goal[i];
  r.info = StepInfo();
  r.info.distance = std::sqrt(d2);
  r.info.success = r.terminated;
  done_ = r.terminated || r.truncated;
  return r;
}

void BitFlippingEnv::compute_reward(const float* /*next_obs*/, const float* next_achieved,
                                    const float* goal, int n, float* reward) const {
  const int bits = config_.n_bits;
  for (int i = 0; i < n; ++i)
    reward[i] = same_bits(next_achieved + i * bits, goal + i * bits, bits) ? 0.0f : -1.0f;
}

void BitFlippingEnv::compute_terminated(const float* /*next_obs*/, const float* next_achieved,
                                        const float* goal, int n, uint8_t* terminated) const {
  const int bits = config_.n_bits;
  for (int i = 0; i < n; ++i)
    terminated[i] = same_bits(next_achieved + i * bits, goal + i * bits, bits);
}

std::vector<ReferenceController> BitFlippingEnv::reference_controllers() const {
  const int n = config_.n_bits;
  ReferenceController oracle{"oracle", "flips exactly the bits that differ from the goal",
                             [n](uint64_t) -> ControllerFn {
                               return [n](const float* obs_goal, float* action) {
                                 for (int i = 0; i < n; ++i)
                                   action[i] = obs_goal[i] != obs_goal[n + i] ? 1.0f : -1.0f;
                               };
                             }};
  return {random_controller(n), oracle};
}

}  // namespace sacher::envs
