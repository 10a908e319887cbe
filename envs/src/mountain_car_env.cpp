#include "sacher/envs/mountain_car_env.h"

#include <algorithm>
#include <cmath>

#include "sacher/core/check.h"

namespace sacher::envs {

namespace {

constexpr double kMinPosition = -1.2, kMaxPosition = 0.6, kMaxSpeed = 0.07;
constexpr double kGoalPosition = 0.45, kPower = 0.0015;

}  // namespace

MountainCarConfig load_mountain_car_config(core::Config& node) {
  MountainCarConfig c;
  c.goal_velocity = node.get("goal_velocity", c.goal_velocity, core::in_range(0.0, kMaxSpeed));
  c.max_steps = node.get("max_steps", c.max_steps, core::at_least(1));
  return c;
}

MountainCarEnv::MountainCarEnv(MountainCarConfig config) : config_(config), rng_(0) {
  SACHER_CHECK(
      config_.goal_velocity >= 0 && config_.goal_velocity <= kMaxSpeed,
      "mountain_car env: goal_velocity must lie in [0, 0.07], got " << config_.goal_velocity);
  SACHER_CHECK(config_.max_steps >= 1,
               "mountain_car env: max_steps must be >= 1, got " << config_.max_steps);
  spec_.id = "MountainCarContinuous-v0";
  spec_.obs_dim = 2;
  spec_.goal_dim = 0;
  spec_.action_dim = 1;
  spec_.max_steps = config_.max_steps;
  spec_.action_scale = {1.0f};
  spec_.headline = Headline::kReturn;
  spec_.return_milestones = {0.0, 90.0};  // the report's "env steps to" levels
  obs_.observation.assign(2, 0.0f);
  result_.obs.observation.assign(2, 0.0f);
}

Task MountainCarEnv::sample_task(core::Rng& rng) const { return {core::uniform(rng, -0.6, -0.4)}; }

void MountainCarEnv::observe(GoalObs& obs) const {
  obs.observation = {static_cast<float>(x_), static_cast<float>(v_)};
  obs.achieved_goal.clear();
  obs.desired_goal.clear();
}

const GoalObs& MountainCarEnv::reset(const Task& task) {
  SACHER_CHECK(task.size() == 1 || task.size() == 2,
               "mountain_car env: a task is [position] or [position, velocity], got "
                   << task.size() << " numbers");
  for (double value : task)
    SACHER_CHECK(std::isfinite(value), "mountain_car env: the task's numbers must be finite");
  x_ = task[0];
  v_ = task.size() == 2 ? task[1] : 0.0;
  t_ = 0;
  done_ = false;
  observe(obs_);
  return obs_;
}

const StepResult& MountainCarEnv::step(const float* action) {
  SACHER_CHECK(!done_, "mountain_car env: step() after the episode ended; call reset() first");
  SACHER_CHECK(std::isfinite(action[0]), "mountain_car env: action 0 is not finite");
  const double a = action[0];
  const double force = std::clamp(a, -1.0, 1.0);
  double v = v_ + (force * kPower - 0.0025 * std::cos(3 * x_));
  v = std::clamp(v, -kMaxSpeed, kMaxSpeed);
  double x = std::clamp(x_ + v, kMinPosition, kMaxPosition);
  if (x == kMinPosition && v < 0) v = 0;
  const bool terminated = x >= kGoalPosition && v >= config_.goal_velocity;
  double reward = terminated ? 100.0 : 0.0;
  reward -= std::pow(a, 2) * 0.1;
  x_ = static_cast<float>(x);  // np.array([position, velocity], dtype=np.float32)
  v_ = static_cast<float>(v);
  ++t_;
  StepResult& r = result_;
  observe(r.obs);
  r.reward = static_cast<float>(reward);
  r.terminated = terminated;
  r.truncated = !terminated && t_ >= config_.max_steps;
  r.info = StepInfo();
  r.info.success = terminated;
  r.info.distance = std::max(0.0, kGoalPosition - x);
  done_ = r.terminated || r.truncated;
  return r;
}

void MountainCarEnv::compute_reward(const float*, const float*, const float*, int, float*) const {
  SACHER_CHECK(false,
               "mountain_car env (MountainCarContinuous-v0): compute_reward is not defined: the "
               "env has no goal to relabel (goal_dim 0) and its reward depends on the action");
}

void MountainCarEnv::compute_terminated(const float*, const float*, const float*, int,
                                        uint8_t*) const {
  SACHER_CHECK(false,
               "mountain_car env (MountainCarContinuous-v0): compute_terminated is not defined: "
               "the env has no goal to relabel (goal_dim 0)");
}

PathState MountainCarEnv::path_state() const {
  return {x_, std::sin(3 * x_) * 0.45 + 0.55, 0.0, 0.0};
}

}  // namespace sacher::envs
