// Pendulum-v1 and MountainCarContinuous-v0 replayed against episodes recorded from Gymnasium
// 0.29.1 itself (tests/envs/data/reference/gymnasium/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sacher/core/check.h"
#include "sacher/envs/mountain_car_env.h"
#include "sacher/envs/pendulum_env.h"
#include "sacher/envs/registry.h"

namespace sacher::envs {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A CSV file of numbers with a header row, read by column name.
struct Csv {
  std::map<std::string, int> column;
  std::vector<std::vector<double>> rows;
  double at(size_t row, const std::string& name) const { return rows[row][column.at(name)]; }
};

Csv read_reference(const std::string& name) {
  const std::string path =
      std::string(SACHER_SOURCE_DIR) + "/tests/envs/data/reference/gymnasium/" + name;
  std::ifstream file(path);
  EXPECT_TRUE(file) << "cannot read " << path;
  Csv csv;
  std::string line, cell;
  auto next_line = [&] {
    if (!std::getline(file, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // the files have CRLF endings
    return true;
  };
  next_line();
  std::stringstream header(line);
  for (int i = 0; std::getline(header, cell, ','); ++i) csv.column[cell] = i;
  while (next_line()) {
    std::stringstream cells(line);
    std::vector<double> row;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    EXPECT_EQ(row.size(), csv.column.size()) << line;
    csv.rows.push_back(row);
  }
  return csv;
}

template <class Fn>
void expect_throws_naming(Fn fn, const std::string& words) {
  try {
    fn();
    ADD_FAILURE() << "no core::Error thrown";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(PendulumEnv, ReplaysGymnasiumEpisodesExactly) {
  const Csv csv = read_reference("pendulum_v1.csv");
  ASSERT_EQ(csv.rows.size(), 800u);  // 4 episodes x 200 steps
  PendulumEnv env;
  double max_obs = 0, max_reward = 0, max_state = 0;
  int replayed = 0, episodes = 0;
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    if (csv.at(i, "t") == 0) {
      const GoalObs& o = env.reset({csv.at(i, "theta"), csv.at(i, "theta_dot")});
      ++episodes;
      EXPECT_TRUE(o.achieved_goal.empty() && o.desired_goal.empty());
      EXPECT_NEAR(o.observation[0], csv.at(i, "obs_cos"), 1e-5);
      EXPECT_NEAR(o.observation[1], csv.at(i, "obs_sin"), 1e-5);
      EXPECT_NEAR(o.observation[2], csv.at(i, "obs_theta_dot"), 1e-5);
    }
    ASSERT_EQ(csv.at(i, "t"), replayed % 200) << "row " << i;
    // The state before the step, in double as Gymnasium keeps it.
    max_state = std::max({max_state, std::fabs(env.theta() - csv.at(i, "theta")),
                          std::fabs(env.theta_dot() - csv.at(i, "theta_dot"))});
    // Gymnasium got a torque in [-2.6, 2.6]; the agent's unit is torque / max_torque.
    const float action = static_cast<float>(csv.at(i, "action_torque")) / 2.0f;
    const StepResult& r = env.step(&action);
    const char* next[3] = {"next_obs_cos", "next_obs_sin", "next_obs_theta_dot"};
    for (int k = 0; k < 3; ++k) {
      const double d = std::fabs(r.obs.observation[k] - csv.at(i, next[k]));
      max_obs = std::max(max_obs, d);
      EXPECT_LE(d, 1e-5) << "row " << i << " obs " << k;
    }
    const double dr = std::fabs(r.reward - csv.at(i, "reward"));
    max_reward = std::max(max_reward, dr);
    EXPECT_LE(dr, 1e-4) << "row " << i;
    EXPECT_EQ(r.terminated, csv.at(i, "terminated") != 0) << "row " << i;
    EXPECT_EQ(r.truncated, csv.at(i, "truncated") != 0) << "row " << i;
    EXPECT_FALSE(r.info.success);
    ++replayed;
  }
  EXPECT_EQ(replayed, 800);
  EXPECT_EQ(episodes, 4);
  // numpy's sin may differ from libm's in the last bit; the double state stays within 1e-9.
  EXPECT_LE(max_state, 1e-9);
  std::printf(
      "Pendulum-v1 replay: %d steps, max |obs - ref| %.3g, max |reward - ref| %.3g, "
      "max |state - ref| %.3g\n",
      replayed, max_obs, max_reward, max_state);
}

TEST(PendulumEnv, ClipsTheActionAndTruncatesAt200Steps) {
  PendulumEnv env;
  env.reset({0.5, 0.0});
  const float full = 1.0f, beyond = 1.7f;
  const float r_full = env.step(&full).reward;
  const double theta_full = env.theta();
  env.reset({0.5, 0.0});
  EXPECT_EQ(env.step(&beyond).reward, r_full);
  EXPECT_EQ(env.theta(), theta_full);
  // By hand: u = 2, cost = 0.25 + 0 + 0.004; theta_dot' = (15 sin 0.5 + 6) 0.05.
  EXPECT_NEAR(r_full, -0.254, 1e-7);
  EXPECT_NEAR(env.theta_dot(), (15 * std::sin(0.5) + 6) * 0.05, 1e-12);
  EXPECT_NEAR(env.theta(), 0.5 + env.theta_dot() * 0.05, 1e-12);
  // angle_normalize wraps: theta = 2 pi + 0.1 costs as 0.1.
  env.reset({2 * kPi + 0.1, 0.0});
  const float zero = 0.0f;
  EXPECT_NEAR(env.step(&zero).reward, -0.01, 1e-6);
  env.reset({kPi, 0.0});
  for (int t = 1; t < 200; ++t) ASSERT_FALSE(env.step(&zero).truncated) << t;
  const StepResult& last = env.step(&zero);
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
  EXPECT_THROW(env.step(&zero), core::Error);
  // The speed limit.
  env.reset({0.0, 7.99});
  EXPECT_EQ(env.step(&full).obs.observation[2], 8.0f);
}

TEST(PendulumEnv, HasNoGoalToRelabelAndPassesTheChecker) {
  PendulumEnv env;
  EXPECT_EQ(env.spec().id, "Pendulum-v1");
  EXPECT_EQ(env.spec().goal_dim, 0);
  EXPECT_EQ(env.spec().headline, Headline::kReturn);
  EXPECT_EQ(env.spec().action_scale, std::vector<float>{2.0f});
  float obs[3] = {1, 0, 0}, reward = 0;
  uint8_t terminated = 0;
  expect_throws_naming([&] { env.compute_reward(obs, nullptr, nullptr, 1, &reward); },
                       "no goal to relabel (goal_dim 0)");
  expect_throws_naming([&] { env.compute_terminated(obs, nullptr, nullptr, 1, &terminated); },
                       "pendulum");
  const auto problems = check_env(env, 7, 3);
  EXPECT_TRUE(problems.empty()) << problems.front();
  core::Rng rng(1);
  for (int i = 0; i < 100; ++i) {
    const Task task = env.sample_task(rng);
    ASSERT_EQ(task.size(), 2u);
    EXPECT_TRUE(task[0] >= -kPi && task[0] < kPi && task[1] >= -1 && task[1] < 1);
  }
  env.reset({0.3, 0.0});
  const PathState p = env.path_state();
  EXPECT_DOUBLE_EQ(p[0], std::cos(0.3));
  EXPECT_DOUBLE_EQ(p[3], 0.3);
  EXPECT_THROW(env.reset({0.3}), core::Error);
}

TEST(MountainCarEnv, ReplaysGymnasiumEpisodesExactly) {
  const Csv csv = read_reference("mountaincar_continuous_v0.csv");
  ASSERT_EQ(csv.rows.size(), 2213u);  // 108 + 999 + 107 + 999 steps
  MountainCarEnv env;
  double max_obs = 0, max_reward = 0;
  int replayed = 0, episodes = 0, arrivals = 0;
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    if (csv.at(i, "t") == 0) {
      // The file gives the start as float32; Gymnasium's own start is the double drawn.
      const GoalObs& o = env.reset({csv.at(i, "position")});
      ++episodes;
      EXPECT_EQ(o.observation[0], static_cast<float>(csv.at(i, "position")));
      EXPECT_EQ(o.observation[1], 0.0f);
    }
    const float action = static_cast<float>(csv.at(i, "action_force"));
    const StepResult& r = env.step(&action);
    const double dx = std::fabs(r.obs.observation[0] - csv.at(i, "next_position"));
    const double dv = std::fabs(r.obs.observation[1] - csv.at(i, "next_velocity"));
    max_obs = std::max({max_obs, dx, dv});
    EXPECT_LE(std::max(dx, dv), 1e-5) << "row " << i;
    const double dr = std::fabs(r.reward - csv.at(i, "reward"));
    max_reward = std::max(max_reward, dr);
    EXPECT_LE(dr, 1e-4) << "row " << i;
    EXPECT_EQ(r.terminated, csv.at(i, "terminated") != 0) << "row " << i;
    EXPECT_EQ(r.truncated, csv.at(i, "truncated") != 0) << "row " << i;
    EXPECT_EQ(r.info.success, r.terminated);
    arrivals += r.terminated;
    ++replayed;
  }
  EXPECT_EQ(replayed, 2213);
  EXPECT_EQ(episodes, 4);
  EXPECT_EQ(arrivals, 2);
  std::printf(
      "MountainCarContinuous-v0 replay: %d steps, max |obs - ref| %.3g, "
      "max |reward - ref| %.3g\n",
      replayed, max_obs, max_reward);
}

TEST(MountainCarEnv, EveryRecordedStepIsBitExactFromItsRecordedState) {
  // From each recorded (float32) state the next state must be the recorded one bit for bit;
  // first steps are left out, since the file rounds Gymnasium's double start to float32.
  const Csv csv = read_reference("mountaincar_continuous_v0.csv");
  MountainCarEnv env;
  int checked = 0;
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    if (csv.at(i, "t") == 0) continue;
    env.reset({csv.at(i, "position"), csv.at(i, "velocity")});
    const float action = static_cast<float>(csv.at(i, "action_force"));
    const StepResult& r = env.step(&action);
    ASSERT_EQ(r.obs.observation[0], static_cast<float>(csv.at(i, "next_position"))) << i;
    ASSERT_EQ(r.obs.observation[1], static_cast<float>(csv.at(i, "next_velocity"))) << i;
    ASSERT_EQ(r.reward, static_cast<float>(csv.at(i, "reward"))) << i;
    ++checked;
  }
  EXPECT_EQ(checked, 2209);
}

TEST(MountainCarEnv, StepsByHandAtTheWallAndTheGoal) {
  MountainCarEnv env;
  // Raw action 1.5: the force is clipped to 1, the reward squares 1.5 (as Gymnasium).
  env.reset({-0.5});
  const float push = 1.5f;
  const StepResult& r = env.step(&push);
  const double v = 0.0015 - 0.0025 * std::cos(-1.5);
  EXPECT_EQ(r.obs.observation[1], static_cast<float>(v));
  EXPECT_EQ(r.obs.observation[0], static_cast<float>(-0.5 + v));
  EXPECT_NEAR(r.reward, -0.225, 1e-7);
  // At the left wall the velocity is zeroed.
  env.reset({-1.19, -0.05});
  const float back = -1.0f;
  const StepResult& wall = env.step(&back);
  EXPECT_EQ(wall.obs.observation[0], -1.2f);
  EXPECT_EQ(wall.obs.observation[1], 0.0f);
  // Arrival: +100, success, terminated, then step() refused.
  env.reset({0.44, 0.02});
  const float none = 0.0f;
  const StepResult& goal = env.step(&none);
  EXPECT_TRUE(goal.terminated);
  EXPECT_TRUE(goal.info.success);
  EXPECT_FALSE(goal.truncated);
  EXPECT_EQ(goal.reward, 100.0f);
  EXPECT_THROW(env.step(&none), core::Error);
  // Truncation at 999 steps, sitting in the valley.
  env.reset({-kPi / 6});
  for (int t = 1; t < 999; ++t) ASSERT_FALSE(env.step(&none).truncated) << t;
  EXPECT_TRUE(env.step(&none).truncated);
}

TEST(MountainCarEnv, HasNoGoalToRelabelAndPassesTheChecker) {
  MountainCarEnv env;
  EXPECT_EQ(env.spec().id, "MountainCarContinuous-v0");
  EXPECT_EQ(env.spec().goal_dim, 0);
  EXPECT_EQ(env.spec().max_steps, 999);
  EXPECT_EQ(env.spec().headline, Headline::kReturn);
  float obs[2] = {0, 0}, reward = 0;
  uint8_t terminated = 0;
  expect_throws_naming([&] { env.compute_reward(obs, nullptr, nullptr, 1, &reward); },
                       "mountain_car env");
  expect_throws_naming([&] { env.compute_terminated(obs, nullptr, nullptr, 1, &terminated); },
                       "goal_dim 0");
  const auto problems = check_env(env, 11, 2);
  EXPECT_TRUE(problems.empty()) << problems.front();
  core::Rng rng(2);
  for (int i = 0; i < 100; ++i) {
    const Task task = env.sample_task(rng);
    ASSERT_EQ(task.size(), 1u);
    EXPECT_TRUE(task[0] >= -0.6 && task[0] < -0.4);
  }
  env.reset({0.1});
  EXPECT_DOUBLE_EQ(env.path_state()[1], std::sin(0.3) * 0.45 + 0.55);
  EXPECT_THROW(env.reset({0.1, 0.0, 0.0}), core::Error);
}

TEST(ClassicControlRegistry, MakesEachEnvWithItsKeys) {
  auto config = core::Config::from_string(
      "pendulum:\n  name: pendulum\n  g: 9.81\n  max_steps: 50\n"
      "car:\n  name: mountain_car\n  goal_velocity: 0.01\n",
      "t.yaml");
  auto pendulum_node = config.child("pendulum");
  auto pendulum = make_env(pendulum_node);
  auto car_node = config.child("car");
  auto car = make_env(car_node);
  config.finish();
  EXPECT_EQ(pendulum->spec().id, "Pendulum-v1");
  EXPECT_EQ(pendulum->spec().max_steps, 50);
  EXPECT_EQ(dynamic_cast<PendulumEnv&>(*pendulum).config().g, 9.81);
  EXPECT_EQ(car->spec().id, "MountainCarContinuous-v0");
  EXPECT_EQ(dynamic_cast<MountainCarEnv&>(*car).config().goal_velocity, 0.01);
  const auto names = env_names();
  EXPECT_EQ(names[0], "uav");
  EXPECT_NE(std::find(names.begin(), names.end(), "pendulum"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "mountain_car"), names.end());

  for (const std::string name : {"pendulum", "mountain_car"}) {
    auto typo = core::Config::from_string("env:\n  name: " + name + "\n  max_step: 5\n", "t.yaml");
    auto node = typo.child("env");
    make_env(node);
    expect_throws_naming([&] { typo.finish(); }, "env.max_step");
  }
  auto bad = core::Config::from_string("name: pendulum\ng: -1\n", "t.yaml");
  expect_throws_naming([&] { make_env(bad); }, "g: expected");
}

}  // namespace
}  // namespace sacher::envs
