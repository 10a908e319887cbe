#include "sacher/envs/pendulum_env.h"

#include <algorithm>
#include <cmath>

#include "sacher/core/check.h"

namespace sacher::envs {

namespace {

constexpr double kPi = 3.14159265358979323846;  // np.pi
constexpr double kMass = 1.0, kLength = 1.0, kDt = 0.05, kMaxSpeed = 8.0, kMaxTorque = 2.0;

/// numpy's ((x + pi) % (2 pi)) - pi: the remainder takes the divisor's sign.
double angle_normalize(double x) {
  const double period = 2 * kPi;
  double r = std::fmod(x + kPi, period);
  if (r != 0 && (r < 0) != (period < 0)) r += period;
  return r - kPi;
}

}  // namespace

PendulumConfig load_pendulum_config(core::Config& node) {
  PendulumConfig c;
  c.g = node.get("g", c.g, core::at_least(0.0));
  c.max_steps = node.get("max_steps", c.max_steps, core::at_least(1));
  return c;
}

PendulumEnv::PendulumEnv(PendulumConfig config) : config_(config), rng_(0) {
  SACHER_CHECK(std::isfinite(config_.g) && config_.g >= 0,
               "pendulum env: g must be a finite number >= 0, got " << config_.g);
  SACHER_CHECK(config_.max_steps >= 1,
               "pendulum env: max_steps must be >= 1, got " << config_.max_steps);
  spec_.id = "Pendulum-v1";
  spec_.obs_dim = 3;
  spec_.goal_dim = 0;
  spec_.action_dim = 1;
  spec_.max_steps = config_.max_steps;
  spec_.action_scale = {static_cast<float>(kMaxTorque)};
  spec_.headline = Headline::kReturn;
  spec_.return_milestones = {-400.0, -200.0};  // the report's "env steps to" levels
  obs_.observation.assign(3, 0.0f);
  result_.obs.observation.assign(3, 0.0f);
}

Task PendulumEnv::sample_task(core::Rng& rng) const {
  const double theta = core::uniform(rng, -kPi, kPi);
  const double theta_dot = core::uniform(rng, -1.0, 1.0);
  return {theta, theta_dot};
}

void PendulumEnv::observe(GoalObs& obs) const {
  obs.observation = {static_cast<float>(std::cos(theta_)), static_cast<float>(std::sin(theta_)),
                     static_cast<float>(theta_dot_)};
  obs.achieved_goal.clear();
  obs.desired_goal.clear();
}

const GoalObs& PendulumEnv::reset(const Task& task) {
  SACHER_CHECK(task.size() == 2,
               "pendulum env: a task is [theta, theta_dot], got " << task.size() << " numbers");
  SACHER_CHECK(std::isfinite(task[0]) && std::isfinite(task[1]),
               "pendulum env: the task's theta and theta_dot must be finite");
  theta_ = task[0];
  theta_dot_ = task[1];
  t_ = 0;
  done_ = false;
  observe(obs_);
  return obs_;
}

const StepResult& PendulumEnv::step(const float* action) {
  SACHER_CHECK(!done_, "pendulum env: step() after the episode ended; call reset() first");
  SACHER_CHECK(std::isfinite(action[0]), "pendulum env: action 0 is not finite");
  // Gymnasium: u = clip(torque, -2, 2), a float32; clip(a, -1, 1) * 2 is the same number.
  const double u = std::clamp(static_cast<double>(action[0]), -1.0, 1.0) * kMaxTorque;
  const double g = config_.g, th = theta_, thdot = theta_dot_;
  const double u_squared = static_cast<float>(u * u);  // numpy: float32 ** 2 stays float32
  const double an = angle_normalize(th);
  const double cost = an * an + 0.1 * (thdot * thdot) + 0.001 * u_squared;
  double new_thdot =
      thdot + (3 * g / (2 * kLength) * std::sin(th) + 3.0 / (kMass * kLength * kLength) * u) * kDt;
  new_thdot = std::clamp(new_thdot, -kMaxSpeed, kMaxSpeed);
  theta_ = th + new_thdot * kDt;
  theta_dot_ = new_thdot;
  ++t_;
  StepResult& r = result_;
  observe(r.obs);
  r.reward = static_cast<float>(-cost);
  r.terminated = false;
  r.truncated = t_ >= config_.max_steps;
  r.info = StepInfo();
  done_ = r.truncated;
  return r;
}

void PendulumEnv::compute_reward(const float*, const float*, const float*, int, float*) const {
  SACHER_CHECK(false,
               "pendulum env (Pendulum-v1): compute_reward is not defined: the env has no goal to "
               "relabel (goal_dim 0) and its reward depends on the action and the state before "
               "the step");
}

void PendulumEnv::compute_terminated(const float*, const float*, const float*, int,
                                     uint8_t*) const {
  SACHER_CHECK(false,
               "pendulum env (Pendulum-v1): compute_terminated is not defined: the env has no "
               "goal to relabel (goal_dim 0) and never terminates");
}

PathState PendulumEnv::path_state() const {
  return {std::cos(theta_), std::sin(theta_), 0.0, theta_};
}

}  // namespace sacher::envs
