// `sacher eval` and `sacher track` (policy_commands.h).
#include "sacher/experiments/policy_commands.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "sacher/control/tracking.h"
#include "sacher/core/check.h"
#include "sacher/core/config.h"
#include "sacher/core/csv.h"
#include "sacher/core/files.h"
#include "sacher/envs/registry.h"
#include "sacher/experiments/evaluation.h"
#include "sacher/experiments/experiment_config.h"
#include "sacher/experiments/heldout.h"
#include "sacher/experiments/report.h"
#include "sacher/experiments/run_folder.h"

namespace sacher::experiments {

namespace fs = std::filesystem;

namespace {

// The nearest config.yaml at or above the policy's folder (a trial's or a run's).
std::string find_config_for(const std::string& policy) {
  fs::path dir = fs::absolute(policy).parent_path();
  for (int i = 0; i < 4 && !dir.empty(); ++i, dir = dir.parent_path()) {
    if (fs::exists(dir / "config.yaml")) return (dir / "config.yaml").string();
    if (dir == dir.parent_path()) break;
  }
  return "";
}

// The env and tracking mappings of a config file (an experiment, a run or a trial config),
// with overrides, strictly read: {env: ..., tracking: ...}.
core::Config env_and_tracking(const std::string& config_path,
                              const std::vector<std::string>& overrides) {
  YAML::Node picked(YAML::NodeType::Map);
  if (!config_path.empty()) {
    YAML::Node file;
    try {
      file = YAML::Load(core::read_file(config_path));
    } catch (const YAML::Exception& e) {
      SACHER_CHECK(false, config_path << ": malformed YAML: " << e.what());
    }
    for (const char* key : {"env", "tracking", "evaluation"})
      if (file[key]) picked[key] = file[key];
  }
  return core::Config::from_string(core::to_yaml_text(picked),
                                   config_path.empty() ? "(defaults)" : config_path, overrides);
}

std::vector<double> parse_numbers(const std::string& text, size_t n, const std::string& flag) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string part; std::getline(ss, part, ',');) {
    char* end = nullptr;
    out.push_back(std::strtod(part.c_str(), &end));
    SACHER_CHECK(end != part.c_str() && *end == '\0', flag << ": '" << part << "' is not a number");
  }
  SACHER_CHECK(out.size() == n,
               flag << ": expected " << n << " comma-separated numbers, got '" << text << "'");
  return out;
}

// Where the env can tell which tasks force a collision (GoalEnv::collision_forced), how many
// do and what the policy made of the others: the forced share bounds the clean success.
// forced_by_task[i] is GoalEnv::collision_forced of flown[i]'s task.
void print_forced_collisions(const std::vector<RolloutPath>& flown,
                             const std::vector<std::optional<bool>>& forced_by_task) {
  int forced = 0, others = 0, others_success = 0, others_clean = 0, others_collision = 0;
  for (size_t i = 0; i < flown.size(); ++i) {
    const auto& path = flown[i];
    const auto& f = forced_by_task[i];
    if (!f) return;
    if (*f) {
      ++forced;
      continue;
    }
    ++others;
    others_success += path.success;
    others_collision += path.collision;
    others_clean += path.success && !path.collision;
  }
  if (flown.empty()) return;
  const double n = static_cast<double>(flown.size());
  std::printf(
      "collision forced from the start in %.2f %% of the tasks (clean success can reach at most "
      "%.2f %%)\n",
      100 * forced / n, 100 * (n - forced) / n);
  if (others > 0) {
    std::printf(
        "on the other %d tasks: success %.2f %%  collision %.2f %%  clean success %.2f %%\n",
        others, 100.0 * others_success / others, 100.0 * others_collision / others,
        100.0 * others_clean / others);
  }
}

// One row per flown episode: the task's numbers, the outcome and whether a collision was forced
// (empty where the env cannot tell).
void write_episodes_csv(const std::string& file, const std::vector<RolloutPath>& flown,
                        const std::vector<std::optional<bool>>& forced_by_task) {
  const size_t task_size = flown.empty() ? 0 : flown.front().task.size();
  std::ostringstream out;
  out << "episode";
  for (size_t i = 0; i < task_size; ++i) out << ",task_" << i;
  out << ",success,collision,collision_forced,length,return\n";
  for (size_t e = 0; e < flown.size(); ++e) {
    const auto& path = flown[e];
    out << e;
    for (double v : path.task) out << "," << core::format_number(v);
    const auto& forced = forced_by_task[e];
    out << "," << path.success << "," << path.collision << ","
        << (forced ? std::to_string(*forced) : "") << "," << path.length << ","
        << core::format_number(path.episode_return) << "\n";
  }
  core::write_file_atomic(file, out.str());
}

// The figures `eval` prints, as one JSON object (sacher.eval in Python reads it).
void write_summary_json(const std::string& file, const EvalStats& s,
                        const std::vector<RolloutPath>& flown,
                        const std::vector<std::optional<bool>>& forced_by_task, uint64_t seed,
                        const envs::EnvSpec& spec) {
  auto number = [](double v) { return std::isfinite(v) ? core::format_number(v) : "null"; };
  std::ostringstream out;
  out << "{\"env_id\": \"" << spec.id << "\", \"headline\": \""
      << envs::headline_name(spec.headline) << "\", \"episodes\": " << flown.size()
      << ", \"seed\": " << seed << ", \"success\": " << number(s.success)
      << ", \"collision\": " << number(s.collision)
      << ", \"clean_success\": " << number(s.clean_success)
      << ", \"mean_return\": " << number(s.mean_return)
      << ", \"final_distance\": " << number(s.final_distance)
      << ", \"length\": " << number(s.length) << ", \"collision_forced\": ";
  int forced = 0;
  bool known = !forced_by_task.empty();
  for (const auto& f : forced_by_task) {
    known = known && f.has_value();
    forced += f.value_or(false);
  }
  out << (known ? number(static_cast<double>(forced) / forced_by_task.size()) : "null") << "}\n";
  core::write_file_atomic(file, out.str());
}

// The config, env and the checked tracking and evaluation mappings of a policy's command.
struct PolicySetting {
  std::string config;
  core::Config root = core::Config::from_string("{}", "(none)");
  std::unique_ptr<envs::GoalEnv> env;
  EvalConfig evaluation;
};

PolicySetting policy_setting(const std::string& policy, const std::string& config,
                             const std::vector<std::string>& overrides) {
  PolicySetting s;
  s.config = config.empty() ? find_config_for(policy) : config;
  s.root = env_and_tracking(s.config, overrides);
  auto env_node = s.root.child("env");
  s.env = envs::make_env(env_node);
  auto tracking_node = s.root.child("tracking");
  tracking_node.get("enabled", false);
  tracking_node.get("path", 0);
  control::load_tracking_config(tracking_node);
  auto evaluation = s.root.child("evaluation");
  s.evaluation = load_eval_config(evaluation);
  s.root.finish();
  return s;
}

}  // namespace

void eval_policy(EvalRequest r) {
  PolicySetting setting = policy_setting(r.policy, r.config, r.overrides);
  const std::string& config = setting.config;
  auto& env = setting.env;
  if (r.tasks == EvalTasks::kValidation) {  // the config's own task sets, as the experiment's
    r.episodes = setting.evaluation.validation_episodes;
    r.seed = setting.evaluation.validation_seed;
  } else if (r.tasks == EvalTasks::kTestSplit) {
    r.episodes = setting.evaluation.test_split_episodes;
    r.seed = setting.evaluation.test_split_seed;
  }
  // The tasks are drawn one after another from the set's seed, so the first n of the set are
  // the first n rows of its heldout.csv / test_split.csv.
  SACHER_CHECK(r.first == 0 || r.tasks != EvalTasks::kDrawn,
               "eval: --first takes the first tasks of --test-set or --test-split; without either, "
               "--episodes says how many tasks to draw");
  if (r.first > 0) r.episodes = std::min(r.episodes, r.first);
  const auto policy_fn = load_policy_fn(r.policy, env->spec());
  const std::string& policy = r.policy;
  const int episodes = r.episodes;
  const uint64_t seed = r.seed;
  const std::string &summary_json = r.summary_json, &episodes_csv = r.episodes_csv,
                    &paths_csv = r.paths_csv;
  const auto tasks = evaluation_tasks(*env, seed, episodes);
  std::vector<RolloutPath> flown;
  const auto s = evaluate(*env, tasks, policy_fn, &flown);
  std::printf("%s on %d episodes (task seed %llu, env from %s)\n", policy.c_str(), episodes,
              static_cast<unsigned long long>(seed), config.empty() ? "defaults" : config.c_str());
  std::printf(
      "success %.2f %%  collision %.2f %%  clean success %.2f %%  return %.3f  final "
      "distance %.3f  "
      "length %.1f\n",
      100 * s.success, 100 * s.collision, 100 * s.clean_success, s.mean_return, s.final_distance,
      s.length);
  std::vector<std::optional<bool>> forced;  // the search runs once per task
  for (const auto& path : flown) forced.push_back(env->collision_forced(path.task));
  print_forced_collisions(flown, forced);
  HeldOut held;
  held.seed = seed;
  for (size_t i = 0; i < flown.size(); ++i)
    held.tasks.push_back({flown[i].success, flown[i].collision, forced[i], flown[i].length,
                          flown[i].episode_return});
  std::printf("%s\n", held_out_line(held, env->spec().headline).c_str());
  if (!summary_json.empty()) {
    write_summary_json(summary_json, s, flown, forced, seed, env->spec());
    std::printf("wrote %s\n", summary_json.c_str());
  }
  if (!episodes_csv.empty()) {
    write_episodes_csv(episodes_csv, flown, forced);
    std::printf("wrote %s\n", episodes_csv.c_str());
  }
  if (!paths_csv.empty()) {
    write_paths_csv(paths_csv, flown, env->layout());
    std::printf("wrote %s\n", paths_csv.c_str());
  }
}

void track_policy(TrackRequest r) {
  PolicySetting setting = policy_setting(r.policy, r.config, r.overrides);
  auto& env = setting.env;
  auto& root = setting.root;
  const auto policy_fn = load_policy_fn(r.policy, env->spec());
  const std::string &start = r.start, &goal = r.goal, &policy = r.policy;
  const uint64_t seed = r.seed;
  const bool plots = r.plots;
  std::string out = r.out;
  const envs::EnvLayout layout = env->layout();
  SACHER_CHECK(layout.flight_dt,
               "track: the tracking stage flies vehicle paths; the paths of environment "
                   << env->spec().id << " are not flights");
  envs::Task task;
  if (!start.empty() || !goal.empty()) {
    SACHER_CHECK(!start.empty() && !goal.empty(),
                 "track: give both --start x,y,psi and --goal gx,gy");
    const auto s = parse_numbers(start, 3, "--start");
    const auto g = parse_numbers(goal, 2, "--goal");
    task = {s[0], s[1], s[2], g[0], g[1]};
  } else {
    task = evaluation_tasks(*env, seed, 1).front();
  }
  std::vector<RolloutPath> paths;
  const auto stats = evaluate(*env, {task}, policy_fn, &paths);
  if (out.empty()) out = fs::absolute(policy).parent_path().string();
  core::make_dirs(out);
  out = run_folder::tracking_prefix(out);
  const std::string tracking_yaml = core::to_yaml_text(root.resolved()["tracking"]);
  const std::string md = run_tracking(paths.front(), *layout.flight_dt, tracking_yaml, out, plots);
  std::printf("path: start (%.2f, %.2f) goal (%.2f, %.2f), %zu samples, %s%s\n", task[0], task[1],
              task[3], task[4], paths.front().states.size(),
              stats.success > 0 ? "reached the goal" : "missed the goal",
              stats.collision > 0 ? ", with a collision" : "");
  std::cout << md;
  std::printf("wrote %s.csv, %s.md%s\n", out.c_str(), out.c_str(),
              plots ? (", " + out + ".png/.svg").c_str() : "");
}

}  // namespace sacher::experiments
