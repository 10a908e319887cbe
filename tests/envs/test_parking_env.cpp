// HighwayEnv parking-v0 (2021): replay of episodes recorded from the reference's own code,
// the GoalEnv contract, batched relabelled rewards, the lot's spots and the config keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sacher/core/check.h"
#include "sacher/core/config.h"
#include "sacher/envs/parking_env.h"
#include "sacher/envs/registry.h"

namespace sacher::envs {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The recorded episodes: one row per step, columns by name.
struct ReferenceCsv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// The column's index; throws for a missing one.
  int column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("reference CSV: no column " + name);
    return static_cast<int>(it - header.begin());
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  // The file has CRLF line ends.
  if (!cells.empty() && !cells.back().empty() && cells.back().back() == '\r')
    cells.back().pop_back();
  return cells;
}

ReferenceCsv read_reference() {
  const std::string path =
      std::string(SACHER_SOURCE_DIR) + "/tests/envs/data/reference/highway_env/parking_v0_2021.csv";
  std::ifstream in(path);
  ReferenceCsv csv;
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::string line;
  if (!std::getline(in, line)) return csv;
  csv.header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    for (const auto& cell : split(line)) row.push_back(std::stod(cell));
    EXPECT_EQ(row.size(), csv.header.size());
    csv.rows.push_back(row);
  }
  return csv;
}

TEST(ParkingEnv, ReplaysTheHighwayEnvReferenceEpisodes) {
  const ReferenceCsv csv = read_reference();
  ASSERT_EQ(csv.rows.size(), 432u);
  const std::vector<std::string> names = {"x", "y", "vx", "vy", "cos_h", "sin_h"};
  std::vector<int> obs_col, next_col, desired_col;
  for (const auto& n : names) {
    obs_col.push_back(csv.column("obs_" + n));
    next_col.push_back(csv.column("next_obs_" + n));
    desired_col.push_back(csv.column("desired_" + n));
  }
  const int c_episode = csv.column("episode"), c_t = csv.column("t");
  const int c_task[4] = {csv.column("start_heading"), csv.column("goal_x"), csv.column("goal_y"),
                         csv.column("goal_heading")};
  const int c_acc = csv.column("action_acceleration"), c_steer = csv.column("action_steering");
  const int c_reward = csv.column("reward"), c_success = csv.column("is_success");
  const int c_crashed = csv.column("crashed"), c_done = csv.column("done");

  ParkingEnv env;
  double max_obs = 0, max_desired = 0, max_reward = 0, max_state = 0;
  int replayed = 0, episodes = 0, successes = 0, clipped = 0;
  bool ended = true;
  int episode = -1;
  for (const auto& row : csv.rows) {
    const int t = static_cast<int>(row[c_t]);
    if (t == 0) {
      ASSERT_TRUE(ended) << "episode " << episode << " ended without done";
      episode = static_cast<int>(row[c_episode]);
      const GoalObs& start =
          env.reset({row[c_task[0]], row[c_task[1]], row[c_task[2]], row[c_task[3]]});
      for (int i = 0; i < 6; ++i) {
        max_obs = std::max(max_obs, std::abs(start.observation[i] - row[obs_col[i]]));
        EXPECT_NEAR(start.observation[i], row[obs_col[i]], 1e-5) << "episode " << episode;
      }
      ended = false;
      ++episodes;
    }
    ASSERT_FALSE(ended) << "episode " << episode << " goes on after done";
    ASSERT_EQ(static_cast<int>(row[c_episode]), episode);
    const float action[2] = {static_cast<float>(row[c_acc]), static_cast<float>(row[c_steer])};
    clipped += std::abs(action[0]) > 1.0f || std::abs(action[1]) > 1.0f;
    const StepResult& r = env.step(action);
    const std::string where = "episode " + std::to_string(episode) + " t " + std::to_string(t);
    for (int i = 0; i < 6; ++i) {
      max_obs = std::max(max_obs, std::abs(r.obs.observation[i] - row[next_col[i]]));
      max_desired = std::max(max_desired, std::abs(r.obs.desired_goal[i] - row[desired_col[i]]));
      EXPECT_NEAR(r.obs.observation[i], row[next_col[i]], 1e-5) << where << " obs " << i;
      EXPECT_EQ(r.obs.achieved_goal[i], r.obs.observation[i]) << where;
      EXPECT_NEAR(r.obs.desired_goal[i], row[desired_col[i]], 1e-5) << where << " goal " << i;
    }
    {  // The simulated state itself, in double, against the reference's float64 observation.
      const ParkingVehicle& v = env.vehicle();
      const double state[6] = {v.x / 100,
                               v.y / 100,
                               v.speed * std::cos(v.heading) / 5,
                               v.speed * std::sin(v.heading) / 5,
                               std::cos(v.heading),
                               std::sin(v.heading)};
      for (int i = 0; i < 6; ++i)
        max_state = std::max(max_state, std::abs(state[i] - row[next_col[i]]));
    }
    max_reward = std::max(max_reward, std::abs(r.reward - row[c_reward]));
    EXPECT_NEAR(r.reward, row[c_reward], 1e-4) << where;
    EXPECT_EQ(r.info.success, row[c_success] != 0) << where;
    EXPECT_EQ(r.info.collision, row[c_crashed] != 0) << where;
    const bool done = r.terminated || r.truncated;
    EXPECT_EQ(done, row[c_done] != 0) << where;
    EXPECT_EQ(r.terminated, row[c_success] != 0) << where;  // success is the one terminal
    successes += r.info.success;
    ended = done;
    ++replayed;
  }
  EXPECT_TRUE(ended);
  EXPECT_EQ(replayed, 432);
  EXPECT_EQ(episodes, 6);
  EXPECT_EQ(successes, 2);
  EXPECT_GT(clipped, 0);  // some recorded actions exercise the clip
  // In double the state agrees to rounding: the same operations in the same order.
  EXPECT_LT(max_state, 1e-12);
  std::printf(
      "parking replay: %d rows, max |obs - ref| %.3g, max |goal - ref| %.3g, "
      "max |reward - ref| %.3g; double state: max |obs - ref| %.3g\n",
      replayed, max_obs, max_desired, max_reward, max_state);
}

TEST(ParkingEnv, PassesTheChecker) {
  ParkingEnv env;
  EXPECT_EQ(env.spec().id, "parking-v0");
  EXPECT_EQ(env.spec().obs_dim, 6);
  EXPECT_EQ(env.spec().goal_dim, 6);
  EXPECT_EQ(env.spec().action_dim, 2);
  EXPECT_EQ(env.spec().max_steps, 100);
  EXPECT_EQ(env.spec().headline, Headline::kSuccess);
  const auto problems = check_env(env, 7, 4);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(ParkingEnv, BatchedRewardOnRelabelledGoalsMatchesHandValues) {
  ParkingEnv env;
  // Three achieved goals; each row's goal is another row's achieved goal (HER relabelling).
  const float ag[3][6] = {{0.10f, 0.20f, 0.3f, -0.1f, 1.0f, 0.0f},
                          {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f},
                          {0.014f, 0.0f, 0.7f, 0.2f, 0.0f, 1.0f}};
  const int goal_of[3] = {1, 2, 1};
  float goals[3][6];
  for (int i = 0; i < 3; ++i) std::copy(ag[goal_of[i]], ag[goal_of[i]] + 6, goals[i]);
  float reward[3];
  uint8_t terminated[3];
  env.compute_reward(&ag[0][0], &ag[0][0], &goals[0][0], 3, reward);
  env.compute_terminated(&ag[0][0], &ag[0][0], &goals[0][0], 3, terminated);
  // Row 0: d = 0.1 + 0.3 * 0.2 + 0.02 * (1 + 1) = 0.2.
  EXPECT_NEAR(reward[0], -std::sqrt(0.2), 1e-6);
  EXPECT_FALSE(terminated[0]);
  // Row 1: d = 0.014 (speeds weigh nothing): reward -0.1183 > -0.12, a success.
  EXPECT_NEAR(reward[1], -std::sqrt(0.014), 1e-6);
  EXPECT_TRUE(terminated[1]);
  // Row 2: against its own achieved goal but for the speeds: d = 0.014 again.
  EXPECT_NEAR(reward[2], -std::sqrt(0.014), 1e-6);
  EXPECT_TRUE(terminated[2]);
  // Just beyond the threshold: 1.5 m off in x.
  const float far[6] = {0.015f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f};
  env.compute_reward(far, far, ag[1], 1, reward);
  env.compute_terminated(far, far, ag[1], 1, terminated);
  EXPECT_NEAR(reward[0], -std::sqrt(0.015), 1e-6);
  EXPECT_FALSE(terminated[0]);
  EXPECT_NEAR(env.layout().goal_radius, 0.0144, 1e-12);
}

TEST(ParkingEnv, RandomResetsDrawLotSpotsAndHeadings) {
  const auto& spots = parking_spots();
  ASSERT_EQ(spots.size(), 30u);
  std::set<std::pair<double, double>> lot;
  for (const auto& s : spots) {
    lot.insert({s.x, s.y});
    EXPECT_DOUBLE_EQ(s.heading, s.y > 0 ? kPi / 2 : -kPi / 2);
    EXPECT_EQ(std::fmod(s.x + 30.0, 4.0), 0.0);
    EXPECT_TRUE(s.x >= -30.0 && s.x <= 26.0);
  }
  EXPECT_EQ(lot.size(), 30u);
  ParkingEnv env;
  env.seed(11);
  std::map<std::pair<double, double>, int> seen;
  double min_heading = 10, max_heading = -10;
  for (int e = 0; e < 600; ++e) {
    const GoalObs& o = env.reset();
    const double gx = o.desired_goal[0] * 100.0, gy = o.desired_goal[1] * 100.0;
    const auto spot = std::find_if(spots.begin(), spots.end(), [&](const ParkingSpot& s) {
      return std::abs(s.x - gx) < 1e-4 && std::abs(s.y - gy) < 1e-4;
    });
    ASSERT_NE(spot, spots.end()) << "goal " << gx << ", " << gy << " is no spot";
    EXPECT_NEAR(o.desired_goal[4], std::cos(spot->heading), 1e-7);
    EXPECT_NEAR(o.desired_goal[5], std::sin(spot->heading), 1e-7);
    EXPECT_EQ(o.desired_goal[2], 0.0f);
    EXPECT_EQ(o.desired_goal[3], 0.0f);
    ++seen[{spot->x, spot->y}];
    // The ego starts at the origin, at rest, with a heading in [0, 2 pi).
    EXPECT_EQ(o.observation[0], 0.0f);
    EXPECT_EQ(o.observation[1], 0.0f);
    const double h = env.vehicle().heading;
    min_heading = std::min(min_heading, h);
    max_heading = std::max(max_heading, h);
    EXPECT_TRUE(h >= 0.0 && h < 2 * kPi);
  }
  EXPECT_EQ(seen.size(), 30u);  // 600 draws miss a spot with probability ~ 30 e^-20
  EXPECT_LT(min_heading, 0.2);
  EXPECT_GT(max_heading, 2 * kPi - 0.2);
  // sample_task follows the same rules from any stream.
  core::Rng rng(3);
  const Task task = env.sample_task(rng);
  ASSERT_EQ(task.size(), 4u);
  EXPECT_EQ(lot.count({task[1], task[2]}), 1u);
}

TEST(ParkingEnv, StepsTheBicycleModelAndClipsSpeedAsTheReference) {
  // One policy step from rest, full throttle, no steering: each position update uses the
  // speed before that step's speed update (0, 1/3, 2/3 m/s), so x = 5 dt^2 (0 + 1 + 2).
  ParkingEnv env;
  env.reset({0.0, 10.0, 14.0, kPi / 2});
  const float full[2] = {1.0f, 0.0f};
  const StepResult& r = env.step(full);
  const double dt = 1.0 / 15.0;
  EXPECT_NEAR(env.vehicle().x, 5.0 * dt * dt * 3.0, 1e-12);
  EXPECT_NEAR(env.vehicle().speed, 1.0, 1e-12);
  EXPECT_NEAR(r.obs.observation[2], 1.0 / 5.0, 1e-7);
  EXPECT_FALSE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(env.path_state()[3], 0.0);

  // Steering: beta = atan(tan(delta) / 2), heading rate v sin(beta) / 2.5.
  ParkingVehicle v{0.0, 0.0, 0.0, 2.0};
  double acc = 0.0;
  parking_vehicle_step(v, acc, kPi / 4, dt);
  const double beta = std::atan(0.5);
  EXPECT_NEAR(v.x, 2.0 * std::cos(beta) * dt, 1e-12);
  EXPECT_NEAR(v.y, 2.0 * std::sin(beta) * dt, 1e-12);
  EXPECT_NEAR(v.heading, 2.0 * std::sin(beta) / 2.5 * dt, 1e-12);

  // Above MAX_SPEED the stored acceleration is cut to 40 - speed, and stays cut.
  ParkingVehicle fast{0.0, 0.0, 0.0, 41.0};
  acc = 5.0;
  parking_vehicle_step(fast, acc, 0.0, dt);
  EXPECT_DOUBLE_EQ(acc, -1.0);
  EXPECT_NEAR(fast.speed, 41.0 - dt, 1e-12);
  // Reversing below -MAX_SPEED: the reference's bound max(acc, 40 - speed), sic.
  ParkingVehicle back{0.0, 0.0, 0.0, -41.0};
  acc = -5.0;
  parking_vehicle_step(back, acc, 0.0, dt);
  EXPECT_DOUBLE_EQ(acc, 81.0);
}

TEST(ParkingEnv, TruncatesAtMaxStepsAndRefusesStepsAfterTheEnd) {
  ParkingConfig c;
  c.max_steps = 5;
  ParkingEnv env(c);
  env.reset({0.0, 10.0, 14.0, kPi / 2});
  const float still[2] = {0.0f, 0.0f};
  for (int t = 1; t < 5; ++t) ASSERT_FALSE(env.step(still).truncated);
  const StepResult& r = env.step(still);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_THROW(env.step(still), core::Error);
  EXPECT_THROW(env.reset({0.0, 1.0}), core::Error);
}

TEST(ParkingEnv, IsRegisteredWithStrictKeys) {
  auto config = core::Config::from_string(
      "env:\n  name: parking\n  max_steps: 50\n  reward_weights: [1, 0.3, 0, 0, 0.05, 0.05]\n"
      "  success_goal_reward: 0.1\n",
      "test");
  auto node = config.child("env");
  auto env = make_env(node);
  config.finish();
  EXPECT_EQ(env->spec().id, "parking-v0");
  EXPECT_EQ(env->spec().max_steps, 50);
  EXPECT_NEAR(env->layout().goal_radius, 0.01, 1e-12);
  const float ag[6] = {0, 0, 0, 0, 1, 0}, g[6] = {0, 0, 0, 0, 0, 1};
  float reward = 0;
  env->compute_reward(ag, ag, g, 1, &reward);
  EXPECT_NEAR(reward, -std::sqrt(0.1), 1e-6);

  auto bad = core::Config::from_string("env:\n  name: parking\n  reward_weights: [1, 2]\n", "t");
  auto bad_node = bad.child("env");
  EXPECT_THROW(make_env(bad_node), core::Error);
  auto typo = core::Config::from_string("env:\n  name: parking\n  max_step: 5\n", "t");
  auto typo_node = typo.child("env");
  make_env(typo_node);
  EXPECT_THROW(typo.finish(), core::Error);
}

TEST(ParkingEnv, PursuitControllerParksMoreOftenThanRandom) {
  ParkingEnv env;
  const auto controllers = env.reference_controllers();
  ASSERT_GE(controllers.size(), 2u);
  EXPECT_EQ(controllers[0].name, "random");
  core::Rng rng(5);
  std::vector<Task> tasks;
  for (int i = 0; i < 100; ++i) tasks.push_back(env.sample_task(rng));
  std::map<std::string, int> successes;
  for (const auto& controller : controllers) {
    auto act = controller.make(1);
    for (const auto& task : tasks) {
      const GoalObs* o = &env.reset(task);
      for (;;) {
        std::vector<float> in(o->observation);
        in.insert(in.end(), o->desired_goal.begin(), o->desired_goal.end());
        float action[2];
        act(in.data(), action);
        const StepResult& r = env.step(action);
        if (r.terminated || r.truncated) {
          successes[controller.name] += r.info.success;
          break;
        }
        o = &r.obs;
      }
    }
  }
  std::printf("parking success on 100 tasks: random %d, pursuit %d\n", successes["random"],
              successes["pursuit"]);
  EXPECT_GT(successes["pursuit"], successes["random"]);
  EXPECT_GE(successes["pursuit"], 80);
}

}  // namespace
}  // namespace sacher::envs
