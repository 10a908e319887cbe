// UAV landing environment: eq. (7) kinematics, eq. (8) obstacles, eq. (9) reward.
#include "sacher/envs/uav_env.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sacher/core/check.h"
#include "sacher/envs/uav_planner.h"

namespace sacher::envs {

namespace {
constexpr int kGoalDim = 2;
constexpr int kMaxSampleTries = 100000;
constexpr int kMaxObstacleTries = 1000;

float as_float(double v) { return static_cast<float>(v); }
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
  c.walls = node.get("walls", c.walls);
  c.wall_margin = node.get("wall_margin", c.wall_margin, core::at_least(0.0));
  c.layout = node.get("layout", c.layout, core::one_of({"fixed", "random"}));
  c.planner_reference = node.get("planner_reference", c.random_layout());
  const auto count =
      node.get("obstacle_count", std::vector<int>{c.obstacle_count_min, c.obstacle_count_max});
  if (count.size() != 2 || count[0] < 0 || count[1] < count[0] || count[1] > 64)
    node.fail("obstacle_count", "expected [min, max] with 0 <= min <= max <= 64");
  c.obstacle_count_min = count[0], c.obstacle_count_max = count[1];
  const auto radius = node.get("obstacle_radius",
                               std::vector<double>{c.obstacle_radius_min, c.obstacle_radius_max});
  if (radius.size() != 2 || !(radius[0] > 0) || !(radius[1] >= radius[0]))
    node.fail("obstacle_radius", "expected [min, max] with 0 < min <= max");
  c.obstacle_radius_min = radius[0], c.obstacle_radius_max = radius[1];
  c.obstacle_gap = node.get("obstacle_gap", c.obstacle_gap, core::at_least(0.0));
  c.layout_seed = node.get("layout_seed", c.layout_seed);
  c.sensed_obstacles = node.get("sensed_obstacles", c.sensed_obstacles, core::at_least(1));
  if (c.sensed_obstacles > 64) node.fail("sensed_obstacles", "expected at most 64");
  c.rays = node.get("rays", c.rays, core::at_least(1));
  c.sensor_range = node.get("sensor_range", c.sensor_range, core::greater_than(0.0));
  return c;
}

bool outside_arena(const UavConfig& c, double x, double y, double margin) {
  return x < c.x_min + margin || x > c.x_max - margin || y < c.y_min + margin ||
         y > c.y_max - margin;
}

bool UavMap::collides(double x, double y) const {
  if (walls && (x < x_min || x > x_max || y < y_min || y > y_max)) return true;
  for (const auto& o : obstacles) {
    const double dx = x - o.x, dy = y - o.y;
    if (dx * dx + dy * dy - o.r * o.r <= 0.0) return true;
  }
  return false;
}

UavMap uav_map(const UavConfig& c, const Task& task) {
  const size_t size = 5 + 3 * static_cast<size_t>(c.layout_slots());
  SACHER_CHECK(task.size() == size,
               "uav env: a task is [x0, y0, psi0, gx, gy"
                   << (c.random_layout() ? ", (ox, oy, r) x env.obstacle_count max" : "")
                   << "]: " << size << " numbers, got " << task.size());
  UavMap map;
  map.walls = c.walls;
  map.x_min = c.x_min, map.x_max = c.x_max, map.y_min = c.y_min, map.y_max = c.y_max;
  if (!c.random_layout()) {
    map.obstacles = c.obstacles;
    return map;
  }
  for (size_t k = 5; k < size; k += 3)
    if (task[k + 2] > 0) map.obstacles.push_back({task[k], task[k + 1], task[k + 2]});
  return map;
}

std::vector<Obstacle> draw_uav_layout(const UavConfig& c, core::Rng& rng) {
  const int span = c.obstacle_count_max - c.obstacle_count_min + 1;
  const int count = c.obstacle_count_min + static_cast<int>(core::uniform_index(rng, span));
  std::vector<Obstacle> obstacles;
  for (int i = 0; i < count; ++i) {
    for (int attempt = 0; attempt < kMaxObstacleTries; ++attempt) {
      const Obstacle o{as_float(core::uniform(rng, c.x_min, c.x_max)),
                       as_float(core::uniform(rng, c.y_min, c.y_max)),
                       as_float(core::uniform(rng, c.obstacle_radius_min, c.obstacle_radius_max))};
      const bool apart = std::all_of(obstacles.begin(), obstacles.end(), [&](const Obstacle& p) {
        return std::hypot(o.x - p.x, o.y - p.y) - o.r - p.r >= c.obstacle_gap;
      });
      if (!apart) continue;
      obstacles.push_back(o);
      break;
    }
  }
  return obstacles;
}

UavEnv::UavEnv(UavConfig config)
    : config_(std::move(config)), rng_(0), arrival_mode_(config_.success_mode == "arrival") {
  SACHER_CHECK(
      arrival_mode_ || config_.success_mode == "touchdown",
      "env.success_mode: expected one of {arrival, touchdown}, got " << config_.success_mode);
  spec_.id = "uav-landing-v0";
  SACHER_CHECK(!config_.random_layout() || config_.obstacle_count_max >= 1,
               "env.obstacle_count: a random layout needs max >= 1");
  spec_.obs_dim = kStateDim + 3 * config_.layout_slots();
  if (config_.random_layout()) spec_.state_dim = kStateDim;
  spec_.goal_dim = kGoalDim;
  spec_.action_dim = 1;
  spec_.max_steps = config_.max_steps;
  spec_.action_scale = {static_cast<float>(config_.tau_max)};
  spec_.reward_reads_observation = true;  // eq. (9)'s altitude term; touchdown reads z too
  spec_.forced_collision_cause =
      "the UAV starts too close to an obstacle, heading for it, to turn away";
  spec_.success_note =
      "Success with collisions allowed comes second: a controller that ignores the obstacles "
      "reaches most goals.";
  for (GoalObs* o : {&obs_, &result_.obs}) {
    o->observation.assign(spec_.obs_dim, 0.0f);
    o->achieved_goal.assign(kGoalDim, 0.0f);
    o->desired_goal.assign(kGoalDim, 0.0f);
  }
  map_ = uav_map(config_, Task(5 + 3 * config_.layout_slots(), 0.0));
}

void UavEnv::seed(uint64_t seed) { rng_.seed(seed); }

std::vector<ReferenceController> UavEnv::reference_controllers() const {
  const double tau_max = config_.tau_max;
  const int goal_at = spec_.obs_dim;  // the raw row is [observation, gx, gy]
  ReferenceController straight{"straight", "zero torque: the start heading held",
                               [](uint64_t) -> ControllerFn {
                                 return [](const float*, float* action) { action[0] = 0.0f; };
                               }};
  ReferenceController pursuit{
      "pursuit", "tau = e - psi_dot toward the goal (e: bearing error), obstacles ignored",
      [tau_max, goal_at](uint64_t) -> ControllerFn {
        return [tau_max, goal_at](const float* in, float* action) {
          // in = [x, y, z, psi, psi_dot, (the map), gx, gy]
          const double bearing = std::atan2(in[goal_at + 1] - in[1], in[goal_at] - in[0]);
          const double e = wrap_angle(bearing - in[3]);
          const double tau = std::clamp(1.0 * e - 1.0 * in[4], -tau_max, tau_max);
          action[0] = static_cast<float>(tau / tau_max);
        };
      }};
  std::vector<ReferenceController> all = {random_controller(spec_.action_dim), straight, pursuit};
  if (config_.offers_planner())
    for (auto& c : uav_map_aware_controllers(config_, spec_.obs_dim, arrival_mode_))
      all.push_back(std::move(c));
  return all;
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
  for (const auto& o : map_.obstacles) layout.obstacles.push_back({o.x, o.y, o.r});
  layout.flight_dt = config_.dt;
  return layout;
}

PathState UavEnv::path_state() const {
  // Position and altitude as the agent observed them (float); the yaw unwrapped, in double.
  const std::vector<float>& o = current_->observation;
  return {o[0], o[1], o[2], state_.psi};
}

Task UavEnv::sample_task(core::Rng& rng) const {
  // A random layout comes first, from a stream of its own: one draw of the task stream mixed
  // with layout_seed, so that another layout_seed gives other maps for the same stream.
  std::vector<Obstacle> drawn;
  if (config_.random_layout()) {
    core::Rng layout_rng(core::splitmix64(rng() ^ core::splitmix64(config_.layout_seed)));
    drawn = draw_uav_layout(config_, layout_rng);
  }
  const std::vector<Obstacle>& obstacles = config_.random_layout() ? drawn : config_.obstacles;
  const double clearance = config_.obstacle_clearance, margin = config_.wall_margin;
  auto clear_of_obstacles = [&](double x, double y) {
    for (const auto& o : obstacles) {
      if (std::hypot(x - o.x, y - o.y) <= o.r + clearance) return false;
    }
    if (config_.walls && outside_arena(config_, x, y, margin)) return false;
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
    Task task = {x0, y0, psi0, gx, gy};
    if (!config_.random_layout()) return task;
    task.resize(5 + 3 * config_.layout_slots(), 0.0);
    for (size_t k = 0; k < drawn.size(); ++k) {
      task[5 + 3 * k] = drawn[k].x;
      task[6 + 3 * k] = drawn[k].y;
      task[7 + 3 * k] = drawn[k].r;
    }
    return task;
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
  if (config_.random_layout()) {
    float* slots = obs.observation.data() + kStateDim;
    std::fill(slots, slots + 3 * config_.layout_slots(), 0.0f);
    for (size_t k = 0; k < map_.obstacles.size(); ++k) {
      slots[3 * k] = static_cast<float>(map_.obstacles[k].x);
      slots[3 * k + 1] = static_cast<float>(map_.obstacles[k].y);
      slots[3 * k + 2] = static_cast<float>(map_.obstacles[k].r);
    }
  }
  obs.achieved_goal[0] = obs.observation[0];
  obs.achieved_goal[1] = obs.observation[1];
  obs.desired_goal[0] = static_cast<float>(gx_);
  obs.desired_goal[1] = static_cast<float>(gy_);
}

const GoalObs& UavEnv::reset() { return reset(sample_task(rng_)); }

const GoalObs& UavEnv::reset(const Task& task) {
  map_ = uav_map(config_, task);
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
  // Eq. (9): r = -k1 |p_xy - g|^2 - k2 z^2 + sum_i p_i, p_i = -c1 inside obstacle i's c2 margin;
  // with walls, outside the arena costs c1 as well.
  const UavConfig& c = config_;
  for (int i = 0; i < n; ++i) {
    const float* obs_row = next_obs + static_cast<size_t>(spec_.obs_dim) * i;
    const double x = next_achieved[2 * i], y = next_achieved[2 * i + 1];
    const double z = obs_row[2];
    const double dx = x - goal[2 * i], dy = y - goal[2 * i + 1];
    double r = -c.k1 * (dx * dx + dy * dy) - c.k2 * z * z;
    for_each_obstacle(obs_row, [&](double cx, double cy, double cr) {
      const double ox = x - cx, oy = y - cy;
      if (ox * ox + oy * oy - cr * cr <= c.c2) r -= c.c1;
    });
    if (c.walls && outside_arena(c, x, y)) r -= c.c1;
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
    const float z = next_obs[static_cast<size_t>(spec_.obs_dim) * i + 2];
    const bool touchdown = config_.v2 > 0 && z <= touchdown_z;
    const double dx = next_achieved[2 * i] - goal[2 * i];
    const double dy = next_achieved[2 * i + 1] - goal[2 * i + 1];
    terminated[i] = touchdown || (arrival_mode_ && dx * dx + dy * dy <= r2);
  }
}

std::string UavEnv::rng_state() const { return core::rng_state(rng_); }
void UavEnv::set_rng_state(const std::string& state) { core::set_rng_state(rng_, state); }

}  // namespace sacher::envs
