#include "sacher/envs/parking_env.h"

#include <algorithm>
#include <cmath>

#include "sacher/core/check.h"

namespace sacher::envs {

namespace {

constexpr double kPi = 3.14159265358979323846;
// KinematicsGoalObservation's scales for x, y, vx, vy, cos_h, sin_h.
constexpr double kScales[ParkingEnv::kObsDim] = {100.0, 100.0, 5.0, 5.0, 1.0, 1.0};
// The lot (ParkingEnv._create_road): 15 spots a side, 4 m wide, 8 m long, 10 m off the aisle.
constexpr int kSpots = 15;
constexpr double kSpotWidth = 4.0, kSpotLength = 8.0, kAisleOffset = 10.0;

double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

// utils.lmap(v, [-1, 1], [lo, hi]) in the reference's order of operations.
double lmap_unit(double v, double lo, double hi) {
  return lo + (v - (-1.0)) * (hi - lo) / (1.0 - (-1.0));
}

}  // namespace

ParkingConfig load_parking_config(core::Config& node) {
  ParkingConfig c;
  c.max_steps = node.get("max_steps", c.max_steps, core::at_least(1));
  c.reward_weights = node.get("reward_weights", c.reward_weights, core::at_least(0.0));
  if (c.reward_weights.size() != static_cast<size_t>(ParkingEnv::kObsDim))
    node.fail("reward_weights", "expected 6 weights (x, y, vx, vy, cos_h, sin_h), got " +
                                    std::to_string(c.reward_weights.size()));
  c.success_goal_reward =
      node.get("success_goal_reward", c.success_goal_reward, core::greater_than(0.0));
  return c;
}

const std::vector<ParkingSpot>& parking_spots() {
  static const std::vector<ParkingSpot> spots = [] {
    // StraightLane(start, end).position(length / 2, 0) and its heading atan2(end - start).
    std::vector<ParkingSpot> lanes_ab, lanes_bc;
    for (int k = 0; k < kSpots; ++k) {
      const double x = (k - kSpots / 2) * kSpotWidth - kSpotWidth / 2;
      const double half = kSpotLength / 2;
      lanes_ab.push_back({x, kAisleOffset + half, std::atan2(kSpotLength, 0.0)});
      lanes_bc.push_back({x, -kAisleOffset - half, std::atan2(-kSpotLength, 0.0)});
    }
    lanes_ab.insert(lanes_ab.end(), lanes_bc.begin(), lanes_bc.end());
    return lanes_ab;
  }();
  return spots;
}

void parking_vehicle_step(ParkingVehicle& v, double& acceleration, double steering, double dt) {
  // clip_actions (never crashed here); the reversing bound is the reference's, sic.
  if (v.speed > ParkingEnv::kMaxSpeed)
    acceleration = std::min(acceleration, 1.0 * (ParkingEnv::kMaxSpeed - v.speed));
  else if (v.speed < -ParkingEnv::kMaxSpeed)
    acceleration = std::max(acceleration, 1.0 * (ParkingEnv::kMaxSpeed - v.speed));
  const double beta = std::atan(1.0 / 2.0 * std::tan(steering));
  const double vx = v.speed * std::cos(v.heading + beta);
  const double vy = v.speed * std::sin(v.heading + beta);
  v.x += vx * dt;
  v.y += vy * dt;
  v.heading += v.speed * std::sin(beta) / (ParkingEnv::kLength / 2) * dt;
  v.speed += acceleration * dt;
}

ParkingEnv::ParkingEnv(ParkingConfig config) : config_(std::move(config)), rng_(0) {
  SACHER_CHECK(
      config_.reward_weights.size() == static_cast<size_t>(kObsDim),
      "parking env: reward_weights needs 6 entries, got " << config_.reward_weights.size());
  SACHER_CHECK(config_.max_steps >= 1, "parking env: max_steps must be >= 1");
  SACHER_CHECK(config_.success_goal_reward > 0, "parking env: success_goal_reward must be > 0");
  spec_.id = "parking-v0";
  spec_.obs_dim = kObsDim;
  spec_.goal_dim = kObsDim;
  spec_.action_dim = 2;
  spec_.max_steps = config_.max_steps;
  spec_.action_scale = {static_cast<float>(kMaxAcceleration), static_cast<float>(kPi / 4)};
  spec_.headline = Headline::kSuccess;
  for (GoalObs* o : {&obs_, &result_.obs}) {
    o->observation.assign(kObsDim, 0.0f);
    o->achieved_goal.assign(kObsDim, 0.0f);
    o->desired_goal.assign(kObsDim, 0.0f);
  }
}

Task ParkingEnv::sample_task(core::Rng& rng) const {
  // _create_vehicles: the heading first, then the goal lane.
  const double heading = 2 * kPi * core::uniform01(rng);
  const auto& spots = parking_spots();
  const ParkingSpot& s = spots[core::uniform_index(rng, spots.size())];
  return {heading, s.x, s.y, s.heading};
}

void ParkingEnv::observe(GoalObs& o) const {
  const ParkingVehicle& v = vehicle_;
  const double dir_x = std::cos(v.heading), dir_y = std::sin(v.heading);
  const double ego[kObsDim] = {v.x, v.y, v.speed * dir_x, v.speed * dir_y, dir_x, dir_y};
  const double goal[kObsDim] = {
      goal_x_, goal_y_, 0.0, 0.0, std::cos(goal_heading_), std::sin(goal_heading_)};
  o.observation.resize(kObsDim);
  o.desired_goal.resize(kObsDim);
  for (int i = 0; i < kObsDim; ++i) {
    o.observation[i] = static_cast<float>(ego[i] / kScales[i]);
    o.desired_goal[i] = static_cast<float>(goal[i] / kScales[i]);
  }
  o.achieved_goal = o.observation;
}

const GoalObs& ParkingEnv::reset(const Task& task) {
  SACHER_CHECK(task.size() == 4,
               "parking env: a task is [start_heading, goal_x, goal_y, "
               "goal_heading], got "
                   << task.size() << " numbers");
  for (double v : task) SACHER_CHECK(std::isfinite(v), "parking env: task values must be finite");
  vehicle_ = ParkingVehicle{0.0, 0.0, task[0], 0.0};
  goal_x_ = task[1], goal_y_ = task[2], goal_heading_ = task[3];
  t_ = 0;
  done_ = false;
  observe(obs_);
  return obs_;
}

const StepResult& ParkingEnv::step(const float* action) {
  SACHER_CHECK(!done_, "parking env: step() after the episode ended; call reset() first");
  for (int i = 0; i < 2; ++i)
    SACHER_CHECK(std::isfinite(action[i]), "parking env: action " << i << " is not finite");
  // ContinuousAction.act: np.clip on the float32 action, then lmap (in double).
  const float a0 = std::clamp(action[0], -1.0f, 1.0f);
  const float a1 = std::clamp(action[1], -1.0f, 1.0f);
  double acceleration = lmap_unit(a0, -kMaxAcceleration, kMaxAcceleration);
  const double steering = lmap_unit(a1, -kPi / 4, kPi / 4);
  // _simulate: the action is stored once and held for the policy step's simulation steps.
  for (int k = 0; k < kSimulationSteps; ++k)
    parking_vehicle_step(vehicle_, acceleration, steering, kDt);
  ++t_;

  StepResult& r = result_;
  observe(r.obs);
  const float* ag = r.obs.achieved_goal.data();
  const float* g = r.obs.desired_goal.data();
  compute_reward(r.obs.observation.data(), ag, g, 1, &r.reward);
  uint8_t terminated = 0;
  compute_terminated(r.obs.observation.data(), ag, g, 1, &terminated);
  r.terminated = terminated != 0;
  r.truncated = !r.terminated && t_ >= config_.max_steps;
  r.info.success = r.terminated;
  r.info.collision = false;
  r.info.distance = goal_distance(ag, g);
  done_ = r.terminated || r.truncated;
  return r;
}

double ParkingEnv::goal_distance(const float* achieved, const float* goal) const {
  double d = 0.0;
  for (int j = 0; j < kObsDim; ++j)
    d += std::abs(static_cast<double>(achieved[j]) - static_cast<double>(goal[j])) *
         config_.reward_weights[j];
  return d;
}

void ParkingEnv::compute_reward(const float* /*next_obs*/, const float* next_achieved,
                                const float* goal, int n, float* reward) const {
  for (int i = 0; i < n; ++i)
    reward[i] = static_cast<float>(
        -std::pow(goal_distance(next_achieved + i * kObsDim, goal + i * kObsDim), 0.5));
}

void ParkingEnv::compute_terminated(const float* /*next_obs*/, const float* next_achieved,
                                    const float* goal, int n, uint8_t* terminated) const {
  // _is_success: compute_reward(...) > -success_goal_reward, in double.
  for (int i = 0; i < n; ++i) {
    const double r = -std::pow(goal_distance(next_achieved + i * kObsDim, goal + i * kObsDim), 0.5);
    terminated[i] = r > -config_.success_goal_reward;
  }
}

std::vector<ReferenceController> ParkingEnv::reference_controllers() const {
  ReferenceController pursuit{
      "pursuit", "forward pursuit of a point behind the spot that slides onto it as the car nears",
      [](uint64_t) -> ControllerFn {
        return [](const float* in, float* action) {
          // in = [x, y, vx, vy, cos, sin] / scales, then the desired goal likewise.
          const double x = in[0] * kScales[0], y = in[1] * kScales[1];
          const double speed = (in[2] * in[4] + in[3] * in[5]) * kScales[2];
          const double heading = std::atan2(in[5], in[4]);
          const double gx = in[6] * kScales[0], gy = in[7] * kScales[1];
          const double gc = in[10], gs = in[11];
          const double dist = std::hypot(gx - x, gy - y);
          const double back = std::min(0.5 * dist, 6.0);
          const double ax = gx - back * gc, ay = gy - back * gs;
          const double err = wrap_angle(std::atan2(ay - y, ax - x) - heading);
          const double target_speed = std::min(5.0, 0.5 + 0.5 * dist);
          action[0] = static_cast<float>(std::clamp(0.5 * (target_speed - speed), -1.0, 1.0));
          action[1] = static_cast<float>(std::clamp(2.0 * err / (kPi / 4), -1.0, 1.0));
        };
      }};
  return {random_controller(spec_.action_dim), pursuit};
}

EnvLayout ParkingEnv::layout() const {
  EnvLayout layout;
  layout.goal_radius = config_.success_goal_reward * config_.success_goal_reward;
  const double x_min = (0 - kSpots / 2) * kSpotWidth - kSpotWidth;
  const double x_max = (kSpots - 1 - kSpots / 2) * kSpotWidth;
  const double y_max = kAisleOffset + kSpotLength;
  layout.arena = std::array<double, 4>{x_min / kScales[0], x_max / kScales[0], -y_max / kScales[1],
                                       y_max / kScales[1]};
  return layout;
}

PathState ParkingEnv::path_state() const {
  const std::vector<float>& o = t_ == 0 ? obs_.observation : result_.obs.observation;
  return {o[0], o[1], 0.0, vehicle_.heading};
}

}  // namespace sacher::envs
