#include "sacher/envs/point_env.h"

#include <algorithm>
#include <cmath>

#include "sacher/core/check.h"

namespace sacher::envs {

PointConfig load_point_config(core::Config& node) {
  PointConfig c;
  c.half_width = node.get("half_width", c.half_width, core::greater_than(0.0));
  c.step_size = node.get("step_size", c.step_size, core::greater_than(0.0));
  c.goal_radius = node.get("goal_radius", c.goal_radius, core::greater_than(0.0));
  c.max_steps = node.get("max_steps", c.max_steps, core::at_least(1));
  c.reward = node.get("reward", c.reward, core::one_of({"sparse", "dense"}));
  return c;
}

PointEnv::PointEnv(PointConfig config)
    : config_(std::move(config)), sparse_(config_.reward == "sparse"), rng_(0) {
  SACHER_CHECK(sparse_ || config_.reward == "dense",
               "env.reward: expected one of {sparse, dense}, got " << config_.reward);
  spec_.id = "point-goal-v0";
  spec_.obs_dim = 2;
  spec_.goal_dim = 2;
  spec_.action_dim = 2;
  spec_.max_steps = config_.max_steps;
  spec_.action_scale = {static_cast<float>(config_.step_size),
                        static_cast<float>(config_.step_size)};
  for (GoalObs* o : {&obs_, &result_.obs}) {
    o->observation.assign(2, 0.0f);
    o->achieved_goal.assign(2, 0.0f);
    o->desired_goal.assign(2, 0.0f);
  }
}

Task PointEnv::sample_task(core::Rng& rng) const {
  const double w = config_.half_width;
  for (;;) {
    Task t{core::uniform(rng, -w, w), core::uniform(rng, -w, w), core::uniform(rng, -w, w),
           core::uniform(rng, -w, w)};
    // Never start inside the goal: every episode needs at least one step of control.
    if (std::hypot(t[2] - t[0], t[3] - t[1]) > config_.goal_radius) return t;
  }
}

const GoalObs& PointEnv::reset(const Task& task) {
  SACHER_CHECK(task.size() == 4,
               "point env: a task is [x0, y0, gx, gy], got " << task.size() << " numbers");
  x_ = task[0], y_ = task[1], gx_ = task[2], gy_ = task[3];
  t_ = 0;
  done_ = false;
  obs_.observation = {static_cast<float>(x_), static_cast<float>(y_)};
  obs_.achieved_goal = obs_.observation;
  obs_.desired_goal = {static_cast<float>(gx_), static_cast<float>(gy_)};
  return obs_;
}

const StepResult& PointEnv::step(const float* action) {
  SACHER_CHECK(!done_, "point env: step() after the episode ended; call reset() first");
  for (int i = 0; i < 2; ++i)
    SACHER_CHECK(std::isfinite(action[i]), "point env: action " << i << " is not finite");
  const double w = config_.half_width;
  x_ = std::clamp(x_ + config_.step_size * std::clamp<double>(action[0], -1.0, 1.0), -w, w);
  y_ = std::clamp(y_ + config_.step_size * std::clamp<double>(action[1], -1.0, 1.0), -w, w);
  ++t_;
  StepResult& r = result_;
  r.obs.observation = {static_cast<float>(x_), static_cast<float>(y_)};
  r.obs.achieved_goal = r.obs.observation;
  r.obs.desired_goal = obs_.desired_goal;
  compute_reward(r.obs.observation.data(), r.obs.achieved_goal.data(), r.obs.desired_goal.data(), 1,
                 &r.reward);
  uint8_t terminated = 0;
  compute_terminated(r.obs.observation.data(), r.obs.achieved_goal.data(),
                     r.obs.desired_goal.data(), 1, &terminated);
  r.terminated = terminated != 0;
  r.truncated = !r.terminated && t_ >= config_.max_steps;
  r.info.distance = std::hypot(r.obs.achieved_goal[0] - r.obs.desired_goal[0],
                               r.obs.achieved_goal[1] - r.obs.desired_goal[1]);
  r.info.success = r.terminated;
  r.info.collision = false;
  done_ = r.terminated || r.truncated;
  return r;
}

void PointEnv::compute_reward(const float* /*next_obs*/, const float* next_achieved,
                              const float* goal, int n, float* reward) const {
  for (int i = 0; i < n; ++i) {
    const double dx = next_achieved[2 * i] - goal[2 * i];
    const double dy = next_achieved[2 * i + 1] - goal[2 * i + 1];
    const double d2 = dx * dx + dy * dy;
    reward[i] = sparse_ ? (d2 <= config_.goal_radius * config_.goal_radius ? 0.0f : -1.0f)
                        : static_cast<float>(-std::sqrt(d2));
  }
}

void PointEnv::compute_terminated(const float* /*next_obs*/, const float* next_achieved,
                                  const float* goal, int n, uint8_t* terminated) const {
  for (int i = 0; i < n; ++i) {
    const double dx = next_achieved[2 * i] - goal[2 * i];
    const double dy = next_achieved[2 * i + 1] - goal[2 * i + 1];
    terminated[i] = dx * dx + dy * dy <= config_.goal_radius * config_.goal_radius;
  }
}

PathState PointEnv::path_state() const {
  const std::vector<float>& o = t_ == 0 ? obs_.observation : result_.obs.observation;
  return {o[0], o[1], 0.0, 0.0};
}

EnvLayout PointEnv::layout() const {
  EnvLayout layout;
  layout.goal_radius = config_.goal_radius;
  return layout;
}

}  // namespace sacher::envs
