// UAV landing environment: eq. (7) kinematics, eq. (8) obstacles, eq. (9) reward.
#include "sacher/envs/uav_env.h"

#include <algorithm>
#include <cmath>

#include "sacher/core/check.h"

namespace sacher::envs {

namespace {
constexpr int kObsDim = 5;
constexpr int kGoalDim = 2;
constexpr int kMaxSampleTries = 100000;
}  // namespace

UavConfig::UavConfig() {
  for (double ox : {5.0, 10.0, 15.0})
    for (double oy : {5.0, 10.0, 15.0}) obstacles.push_back({ox, oy, 1.0});
}

UavConfig load_uav_config(core::Config& node) {
  UavConfig c;
  c.v1 = node.get("v1", c.v1, core::greater_than(0.0));
  c.v2 = node.get("v2", c.v2, core::at_least(0.0));
  c.dt = node.get("dt", c.dt, core::greater_than(0.0));
  c.tau_max = node.get("tau_max", c.tau_max, core::greater_than(0.0));
  c.max_steps = node.get("max_steps", c.max_steps, core::at_least(1));
  c.z0 = node.get("z0", c.z0, core::at_least(0.0));
  c.psi_dot0 = node.get("psi_dot0", c.psi_dot0);
  std::vector<std::vector<double>> default_obstacles;
  for (const auto& o : c.obstacles) default_obstacles.push_back({o.x, o.y, o.r});
  const auto obstacles = node.get("obstacles", default_obstacles);
  c.obstacles.clear();
  for (size_t i = 0; i < obstacles.size(); ++i) {
    if (obstacles[i].size() != 3 || !(obstacles[i][2] > 0))
      node.fail("obstacles", "entry " + std::to_string(i) + ": expected [x, y, r] with r > 0");
    c.obstacles.push_back({obstacles[i][0], obstacles[i][1], obstacles[i][2]});
  }
  c.k1 = node.get("k1", c.k1, core::at_least(0.0));
  c.k2 = node.get("k2", c.k2, core::at_least(0.0));
  c.c1 = node.get("c1", c.c1, core::at_least(0.0));
  c.c2 = node.get("c2", c.c2);
  const auto arena = node.get("arena", std::vector<double>{c.x_min, c.x_max, c.y_min, c.y_max});
  if (arena.size() != 4 || !(arena[0] < arena[1]) || !(arena[2] < arena[3]))
    node.fail("arena", "expected [x_min, x_max, y_min, y_max] with min < max");
  c.x_min = arena[0], c.x_max = arena[1], c.y_min = arena[2], c.y_max = arena[3];
  c.obstacle_clearance = node.get("obstacle_clearance", c.obstacle_clearance, core::at_least(0.0));
  c.min_start_goal_distance =
      node.get("min_start_goal_distance", c.min_start_goal_distance, core::at_least(0.0));
  c.goal_radius = node.get("goal_radius", c.goal_radius, core::greater_than(0.0));
  c.success_mode = node.get("success_mode", c.success_mode, core::one_of({"arrival", "touchdown"}));
  return c;
}

UavEnv::UavEnv(UavConfig config)
    : config_(std::move(config)), rng_(0), arrival_mode_(config_.success_mode == "arrival") {
  SACHER_CHECK(
      arrival_mode_ || config_.success_mode == "touchdown",
      "env.success_mode: expected one of {arrival, touchdown}, got " << config_.success_mode);
  spec_.id = "uav-landing-v0";
  spec_.obs_dim = kObsDim;
  spec_.goal_dim = kGoalDim;
  spec_.action_dim = 1;
  spec_.max_steps = config_.max_steps;
  spec_.action_scale = {static_cast<float>(config_.tau_max)};
  spec_.reward_reads_observation = true;  // eq. (9)'s altitude term; touchdown reads z too
  for (GoalObs* o : {&obs_, &result_.obs}) {
    o->observation.assign(kObsDim, 0.0f);
    o->achieved_goal.assign(kGoalDim, 0.0f);
    o->desired_goal.assign(kGoalDim, 0.0f);
  }
}

void UavEnv::seed(uint64_t seed) { rng_.seed(seed); }

std::vector<ReferenceController> UavEnv::reference_controllers() const {
  const double tau_max = config_.tau_max;
  ReferenceController straight{"straight", "zero torque: the start heading held",
                               [](uint64_t) -> ControllerFn {
                                 return [](const float*, float* action) { action[0] = 0.0f; };
                               }};
  ReferenceController pursuit{
      "pursuit", "tau = e - psi_dot toward the goal (e: bearing error), obstacles ignored",
      [tau_max](uint64_t) -> ControllerFn {
        return [tau_max](const float* in, float* action) {
          // in = [x, y, z, psi, psi_dot, gx, gy]
          const double bearing = std::atan2(in[6] - in[1], in[5] - in[0]);
          const double e = wrap_angle(bearing - in[3]);
          const double tau = std::clamp(1.0 * e - 1.0 * in[4], -tau_max, tau_max);
          action[0] = static_cast<float>(tau / tau_max);
        };
      }};
  return {random_controller(spec_.action_dim), straight, pursuit};
}

UavState uav_kinematics_step(const UavConfig& c, UavState s, double tau) {
  const double cos_psi = std::cos(s.psi), sin_psi = std::sin(s.psi);
  s.x += c.v1 * cos_psi * c.dt;
  s.y += c.v1 * sin_psi * c.dt;
  s.z -= c.v2 * c.dt;
  s.psi += s.psi_dot * c.dt;
  s.psi_dot += tau * c.dt;
  return s;
}

EnvLayout UavEnv::layout() const {
  EnvLayout layout;
  layout.goal_radius = config_.goal_radius;
  layout.arena = std::array<double, 4>{config_.x_min, config_.x_max, config_.y_min, config_.y_max};
  for (const auto& o : config_.obstacles) layout.obstacles.push_back({o.x, o.y, o.r});
  layout.flight_dt = config_.dt;
  return layout;
}

PathState UavEnv::path_state() const {
  // Position and altitude as the agent observed them (float); the yaw unwrapped, in double.
  const std::vector<float>& o = current_->observation;
  return {o[0], o[1], o[2], state_.psi};
}

bool UavEnv::in_collision(double x, double y) const {
  for (const auto& o : config_.obstacles) {
    const double dx = x - o.x, dy = y - o.y;
    if (dx * dx + dy * dy - o.r * o.r <= 0.0) return true;
  }
  return false;
}

Task UavEnv::sample_task(core::Rng& rng) const {
  auto clear_of_obstacles = [&](double x, double y) {
    for (const auto& o : config_.obstacles) {
      if (std::hypot(x - o.x, y - o.y) <= o.r + config_.obstacle_clearance) return false;
    }
    return true;
  };
  for (int attempt = 0; attempt < kMaxSampleTries; ++attempt) {
    const double x0 = core::uniform(rng, config_.x_min, config_.x_max);
    const double y0 = core::uniform(rng, config_.y_min, config_.y_max);
    const double gx = core::uniform(rng, config_.x_min, config_.x_max);
    const double gy = core::uniform(rng, config_.y_min, config_.y_max);
    const double psi0 = core::uniform(rng, -M_PI, M_PI);
    if (!clear_of_obstacles(x0, y0) || !clear_of_obstacles(gx, gy)) continue;
    if (std::hypot(gx - x0, gy - y0) < config_.min_start_goal_distance) continue;
    return {x0, y0, psi0, gx, gy};
  }
  SACHER_CHECK(false, "env: no start/goal pair satisfies the sampling rules after "
                          << kMaxSampleTries << " draws (arena too small or obstacles too many?)");
}

void UavEnv::write_obs(GoalObs& obs) const {
  obs.observation[0] = static_cast<float>(state_.x);
  obs.observation[1] = static_cast<float>(state_.y);
  obs.observation[2] = static_cast<float>(state_.z);
  obs.observation[3] = static_cast<float>(wrap_angle(state_.psi));
  obs.observation[4] = static_cast<float>(state_.psi_dot);
  obs.achieved_goal[0] = obs.observation[0];
  obs.achieved_goal[1] = obs.observation[1];
  obs.desired_goal[0] = static_cast<float>(gx_);
  obs.desired_goal[1] = static_cast<float>(gy_);
}

const GoalObs& UavEnv::reset() { return reset(sample_task(rng_)); }

const GoalObs& UavEnv::reset(const Task& task) {
  SACHER_CHECK(task.size() == 5,
               "uav env: a task is [x0, y0, psi0, gx, gy], got " << task.size() << " numbers");
  state_ = {task[0], task[1], config_.z0, task[2], config_.psi_dot0};
  gx_ = task[3];
  gy_ = task[4];
  t_ = 0;
  done_ = false;
  write_obs(obs_);
  current_ = &obs_;
  return obs_;
}

const StepResult& UavEnv::step(const float* action) {
  SACHER_CHECK(!done_, "uav env: step() after the episode ended; call reset() first");
  SACHER_CHECK(std::isfinite(action[0]), "uav env: the action is not finite (" << action[0] << ")");
  const double a = std::clamp(static_cast<double>(action[0]), -1.0, 1.0);
  const double tau = config_.tau_max * a;
  state_ = uav_kinematics_step(config_, state_, tau);
  ++t_;

  StepResult& r = result_;
  write_obs(r.obs);
  current_ = &r.obs;
  // Reward and termination of the reached state come from the same pure functions HER uses.
  const float* next_obs = r.obs.observation.data();
  const float* achieved = r.obs.achieved_goal.data();
  const float* goal = r.obs.desired_goal.data();
  compute_reward(next_obs, achieved, goal, 1, &r.reward);
  uint8_t terminated = 0;
  compute_terminated(next_obs, achieved, goal, 1, &terminated);
  r.terminated = terminated != 0;
  r.truncated = !r.terminated && t_ >= config_.max_steps;
  const double dx = achieved[0] - goal[0], dy = achieved[1] - goal[1];
  r.info.distance = std::sqrt(dx * dx + dy * dy);
  r.info.collision = in_collision(achieved[0], achieved[1]);
  const bool inside = dx * dx + dy * dy <= config_.goal_radius * config_.goal_radius;
  r.info.success = arrival_mode_ ? inside : (inside && r.terminated);
  done_ = r.terminated || r.truncated;
  return r;
}

void UavEnv::compute_reward(const float* next_obs, const float* next_achieved, const float* goal,
                            int n, float* reward) const {
  // Eq. (9): r = -k1 |p_xy - g|^2 - k2 z^2 + sum_i p_i, p_i = -c1 inside obstacle i's c2 margin.
  for (int i = 0; i < n; ++i) {
    const double x = next_achieved[2 * i], y = next_achieved[2 * i + 1];
    const double z = next_obs[kObsDim * i + 2];
    const double dx = x - goal[2 * i], dy = y - goal[2 * i + 1];
    double r = -config_.k1 * (dx * dx + dy * dy) - config_.k2 * z * z;
    for (const auto& o : config_.obstacles) {
      const double ox = x - o.x, oy = y - o.y;
      if (ox * ox + oy * oy - o.r * o.r <= config_.c2) r -= config_.c1;
    }
    reward[i] = static_cast<float>(r);
  }
}

void UavEnv::compute_terminated(const float* next_obs, const float* next_achieved,
                                const float* goal, int n, uint8_t* terminated) const {
  // Touchdown: z reaches 0 (within half a descent step, robust to rounding). In arrival mode
  // reaching the landing area also ends the episode (it lands there).
  const double touchdown_z = 0.5 * config_.v2 * config_.dt;
  const double r2 = config_.goal_radius * config_.goal_radius;
  for (int i = 0; i < n; ++i) {
    const bool touchdown = config_.v2 > 0 && next_obs[kObsDim * i + 2] <= touchdown_z;
    const double dx = next_achieved[2 * i] - goal[2 * i];
    const double dy = next_achieved[2 * i + 1] - goal[2 * i + 1];
    terminated[i] = touchdown || (arrival_mode_ && dx * dx + dy * dy <= r2);
  }
}

std::string UavEnv::rng_state() const { return core::rng_state(rng_); }
void UavEnv::set_rng_state(const std::string& state) { core::set_rng_state(rng_, state); }

}  // namespace sacher::envs
