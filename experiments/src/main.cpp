// The `sacher` command: run experiments, report them, evaluate and track policies.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "sacher/control/tracking.h"
#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/core/files.h"
#include "sacher/envs/registry.h"
#include "sacher/experiments/experiment_config.h"
#include "sacher/experiments/heldout.h"
#include "sacher/experiments/report.h"
#include "sacher/experiments/run_folder.h"
#include "sacher/experiments/runner.h"

namespace fs = std::filesystem;
using namespace sacher;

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
void print_forced_collisions(const std::vector<sacher::experiments::RolloutPath>& flown,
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
void write_episodes_csv(const std::string& file,
                        const std::vector<sacher::experiments::RolloutPath>& flown,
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
void write_summary_json(const std::string& file, const sacher::experiments::EvalStats& s,
                        const std::vector<sacher::experiments::RolloutPath>& flown,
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "sacher: goal-conditioned off-policy RL (SAC, DDPG, TD3, with or without HER) for the UAV\n"
      "landing task of Lee & Moon (SACHER), with a tilted-hexarotor tracking stage.\n\n"
      "  sacher run experiments/smoke.yaml              train every algorithm x seed, then report\n"
      "  sacher run experiments/reduced.yaml --set train.epochs=5 --out runs/try\n"
      "  sacher run ... --resume                        continue an interrupted run\n"
      "  sacher run ... --launcher slurm [--dry-run]    the same trials as a Slurm job array\n"
      "  sacher status runs/reduced                     follow a run (local or Slurm)\n"
      "  sacher report runs/reduced                     tables and figures again\n"
      "  sacher compare runs/paper runs/tuned --out runs/cmp   runs side by side\n"
      "  sacher eval runs/reduced/best_policy.pt --episodes 1000\n"
      "  sacher eval runs/reduced/sacher/seed_0/policy.pt --test-set   the validation tasks of "
      "its run\n"
      "  sacher config experiments/comparison/tuning.yaml   a file resolved, variants expanded\n"
      "  sacher track runs/reduced/best_policy.pt --seed 3\n"};
  app.require_subcommand(1);

  sacher::experiments::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run an experiment file: its trials, then the report");
  run_cmd->add_option("experiment", run.experiment, "experiment YAML (see experiments/)")
      ->required();
  run_cmd
      ->add_option("--set", run.overrides,
                   "override any key: --set env.goal_radius=0.5 (repeatable)")
      ->allow_extra_args(false);
  run_cmd->add_option("--out", run.out,
                      "run folder: config.yaml, one folder per trial, then the report's tables and "
                      "figures (default runs/<name>)");
  run_cmd->add_flag("--resume", run.resume, "continue the run folder from each trial's checkpoint");
  run_cmd->add_flag("--force", run.force, "replace an existing run folder");
  run_cmd->add_option("--workers", run.workers,
                      "parallel local trials (default: runner.workers, 0 = cores)");
  run_cmd->add_option("--launcher", run.launcher, "local or slurm (default: runner.launcher)")
      ->check(CLI::IsMember({"local", "slurm"}));
  run_cmd->add_flag("--dry-run", run.dry_run, "with --launcher slurm: print the batch script only");
  run_cmd
      ->add_option("--only", run.only,
                   "run only these algorithms' trials (labels, comma-separated); the others wait")
      ->delimiter(',');

  std::string config_file;
  std::vector<std::string> config_overrides;
  auto* config_cmd =
      app.add_subcommand("config",
                         "Print an experiment file resolved: every default written out, "
                         "variants expanded (what run saves as config.yaml)");
  config_cmd
      ->add_option("experiment", config_file, "experiment YAML, or a run folder's config.yaml")
      ->required();
  config_cmd->add_option("--set", config_overrides, "override any key (repeatable)")
      ->allow_extra_args(false);

  std::string run_dir;
  int trial = -1;
  auto* trial_cmd =
      app.add_subcommand("run-trial", "Run one trial of a prepared run folder (used by run)");
  trial_cmd->group("");
  trial_cmd->add_option("run_dir", run_dir)->required();
  trial_cmd->add_option("--trial", trial, "trial index")->required();

  auto* status_cmd =
      app.add_subcommand("status", "Show the trials of a run folder (and its Slurm job)");
  status_cmd->add_option("run_dir", run_dir, "run folder")->required();

  bool no_plots = false, no_tracking = false;
  auto* report_cmd =
      app.add_subcommand("report", "Write summary, best policy and figures of a run folder");
  report_cmd->add_option("run_dir", run_dir, "run folder")->required();
  report_cmd->add_flag("--no-plots", no_plots, "tables only");
  report_cmd->add_flag("--no-tracking", no_tracking, "skip the tracking stage");
  bool report_test_split = false;
  report_cmd->add_flag("--test-split", report_test_split,
                       "fly each finished trial's final policy on the test split "
                       "(evaluation.test_split_seed, test_split_episodes) where it lacks "
                       "test_split.csv, and write the test-split tables");
  std::string report_out;
  report_cmd->add_option("--out", report_out,
                         "folder for summary.csv/.md, best_policy.pt, paths.csv, the figures and "
                         "tracking.* (default: the run folder)");

  std::vector<std::string> compare_dirs;
  std::string compare_out, paired_split = "validation", paired_algorithm = "sacher";
  bool paired = false;
  auto* compare_cmd = app.add_subcommand(
      "compare",
      "Compare run folders: one Fig. 2-style figure and one table over all of them; or, with "
      "--paired, pairs of them task by task");
  compare_cmd
      ->add_option("run_dirs", compare_dirs,
                   "run folders (with --paired: RUN[:ALGORITHM] in pairs)")
      ->required();
  compare_cmd->add_option("--out", compare_out,
                          "folder for comparison.csv/.md, milestones.md and success_rate.png/.svg "
                          "(with --paired: write paired.md there)");
  compare_cmd->add_flag("--no-plots", no_plots, "tables only");
  compare_cmd->add_flag("--paired", paired,
                        "pairs A B [C D ...]: final policies task by task on the unforced tasks, "
                        "per seed and pooled, exact sign test; several pairs Holm-adjusted");
  compare_cmd->add_option("--split", paired_split, "with --paired: validation (default) or test")
      ->check(CLI::IsMember({"validation", "test"}));
  compare_cmd->add_option(
      "--algorithm", paired_algorithm,
      "with --paired: the algorithm of a side without :ALGORITHM (default sacher)");

  std::string policy, config;
  int episodes = 1000;
  uint64_t seed = 0;
  std::vector<std::string> overrides;
  auto* eval_cmd = app.add_subcommand("eval", "Evaluate a TorchScript policy on fresh tasks");
  eval_cmd->add_option("policy", policy, "policy.pt")->required()->check(CLI::ExistingFile);
  eval_cmd->add_option("--config", config, "config with the env (default: nearest config.yaml)");
  eval_cmd->add_option("--episodes", episodes, "episodes (default 1000)")
      ->check(CLI::PositiveNumber);
  eval_cmd->add_option("--seed", seed, "task seed (default 0)");
  eval_cmd->add_option("--set", overrides, "override env keys: --set env.success_mode=touchdown")
      ->allow_extra_args(false);
  bool test_set = false, test_split = false;
  eval_cmd->add_flag("--test-set,--validation-set", test_set,
                     "the validation tasks of the config (evaluation.validation_seed, "
                     "validation_episodes), as the trials' heldout.csv; --episodes and --seed then "
                     "come from the config");
  eval_cmd->add_flag("--test-split", test_split,
                     "the test split of the config (evaluation.test_split_seed, "
                     "test_split_episodes), as the trials' test_split.csv");
  std::string episodes_csv, paths_csv, summary_json;
  eval_cmd->add_option("--json", summary_json,
                       "write the figures printed (success, collision, clean success, return, "
                       "final distance, length, forced share) as a JSON object");
  eval_cmd->add_option(
      "--episodes-csv", episodes_csv,
      "write one row per episode: task, success, collision, collision_forced, length, return");
  eval_cmd->add_option("--paths-csv", paths_csv,
                       "write every step of every episode (path, step, x, y, z, psi, goal, "
                       "success, collision), as the report's paths.csv");

  std::string start, goal, out;
  bool plots = true;
  auto* track_cmd =
      app.add_subcommand("track", "Fly a policy's path with the tilted hexarotor (Fig. 4)");
  track_cmd->add_option("policy", policy, "policy.pt")->required()->check(CLI::ExistingFile);
  track_cmd->add_option("--config", config,
                        "config with env and tracking (default: nearest config.yaml)");
  track_cmd->add_option("--start", start, "x,y,psi of the start (default: drawn from --seed)");
  track_cmd->add_option("--goal", goal, "gx,gy of the goal (with --start)");
  track_cmd->add_option("--seed", seed, "seed of the drawn start/goal (default 0)");
  track_cmd->add_option("--out", out,
                        "folder for tracking.csv, tracking.md and tracking.png/.svg (default: the "
                        "policy's folder)");
  track_cmd->add_option("--set", overrides, "override keys: --set tracking.robust=true")
      ->allow_extra_args(false);
  track_cmd->add_flag("!--no-plots", plots, "tables only");

  CLI11_PARSE(app, argc, argv);

  try {
    run.sacher_exe = fs::read_symlink("/proc/self/exe").string();
    if (*run_cmd) {
      // The stages in turn: trials, report, tracking (the last two on a local run only).
      const auto outcome = sacher::experiments::run_experiment(run);
      if (outcome.trials_ran) {
        sacher::experiments::write_report(outcome.run_dir, {});
        sacher::experiments::track_best_policy(outcome.run_dir, "", true);
      }
      return outcome.exit_code;
    }
    if (*trial_cmd) return sacher::experiments::run_trial(run_dir, trial);
    if (*config_cmd) {
      std::cout
          << sacher::experiments::load_experiment(config_file, config_overrides).resolved_yaml;
      return 0;
    }
    if (*status_cmd) return sacher::experiments::show_status(run_dir);
    if (*report_cmd) {
      sacher::experiments::write_report(run_dir, {!no_plots, report_out, report_test_split});
      if (!no_tracking) sacher::experiments::track_best_policy(run_dir, report_out, !no_plots);
      std::cout << core::read_file(
          sacher::experiments::run_folder::summary_md(report_out.empty() ? run_dir : report_out));
      return 0;
    }
    if (*compare_cmd) {
      if (paired) {
        SACHER_CHECK(compare_dirs.size() % 2 == 0,
                     "compare --paired: give the run folders in pairs (A B [C D ...]), got "
                         << compare_dirs.size());
        std::vector<std::pair<sacher::experiments::PairedSide, sacher::experiments::PairedSide>>
            pairs;
        for (size_t i = 0; i < compare_dirs.size(); i += 2)
          pairs.emplace_back(
              sacher::experiments::parse_paired_side(compare_dirs[i], paired_algorithm),
              sacher::experiments::parse_paired_side(compare_dirs[i + 1], paired_algorithm));
        const std::string md = sacher::experiments::paired_comparison(pairs, paired_split);
        std::cout << md;
        if (!compare_out.empty()) {
          core::make_dirs(compare_out);
          core::write_file_atomic(compare_out + "/paired.md", md);
          std::printf("wrote %s/paired.md\n", compare_out.c_str());
        }
        return 0;
      }
      SACHER_CHECK(!compare_out.empty(), "compare: --out is required (a folder for the tables)");
      for (const auto& dir : compare_dirs)
        SACHER_CHECK(fs::is_directory(dir), "compare: " << dir << ": no such folder");
      sacher::experiments::compare_runs(compare_dirs, compare_out, !no_plots);
      std::cout << core::read_file(compare_out + "/comparison.md");
      if (!no_plots) std::cout << "\n" << core::read_file(compare_out + "/milestones.md");
      std::printf("wrote %s/comparison.csv, comparison.md%s\n", compare_out.c_str(),
                  no_plots ? "" : ", milestones.md, success_rate.png/.svg");
      return 0;
    }
    if (*eval_cmd || *track_cmd) {
      if (config.empty()) config = find_config_for(policy);
      auto root = env_and_tracking(config, overrides);
      auto env_node = root.child("env");
      auto env = envs::make_env(env_node);
      auto tracking_node = root.child("tracking");
      tracking_node.get("enabled", false);
      tracking_node.get("path", 0);
      control::load_tracking_config(tracking_node);
      auto evaluation = root.child("evaluation");
      const sacher::experiments::EvalConfig ev = sacher::experiments::load_eval_config(evaluation);
      SACHER_CHECK(!(test_set && test_split), "eval: give --test-set or --test-split, not both");
      if (test_set) {  // the config's own task sets, read as the experiment reads them
        episodes = ev.validation_episodes;
        seed = ev.validation_seed;
      } else if (test_split) {
        episodes = ev.test_split_episodes;
        seed = ev.test_split_seed;
      }
      root.finish();
      const auto policy_fn = sacher::experiments::load_policy_fn(policy, env->spec());
      if (*eval_cmd) {
        const auto tasks = sacher::experiments::evaluation_tasks(*env, seed, episodes);
        std::vector<sacher::experiments::RolloutPath> flown;
        const auto s = sacher::experiments::evaluate(*env, tasks, policy_fn, &flown);
        std::printf("%s on %d episodes (task seed %llu, env from %s)\n", policy.c_str(), episodes,
                    static_cast<unsigned long long>(seed),
                    config.empty() ? "defaults" : config.c_str());
        std::printf(
            "success %.2f %%  collision %.2f %%  clean success %.2f %%  return %.3f  final "
            "distance %.3f  "
            "length %.1f\n",
            100 * s.success, 100 * s.collision, 100 * s.clean_success, s.mean_return,
            s.final_distance, s.length);
        std::vector<std::optional<bool>> forced;  // the search runs once per task
        for (const auto& path : flown) forced.push_back(env->collision_forced(path.task));
        print_forced_collisions(flown, forced);
        sacher::experiments::HeldOut held;
        held.seed = seed;
        for (size_t i = 0; i < flown.size(); ++i)
          held.tasks.push_back({flown[i].success, flown[i].collision, forced[i], flown[i].length,
                                flown[i].episode_return});
        std::printf("%s\n", sacher::experiments::held_out_line(held, env->spec().headline).c_str());
        if (!summary_json.empty()) {
          write_summary_json(summary_json, s, flown, forced, seed, env->spec());
          std::printf("wrote %s\n", summary_json.c_str());
        }
        if (!episodes_csv.empty()) {
          write_episodes_csv(episodes_csv, flown, forced);
          std::printf("wrote %s\n", episodes_csv.c_str());
        }
        if (!paths_csv.empty()) {
          sacher::experiments::write_paths_csv(paths_csv, flown, env->layout());
          std::printf("wrote %s\n", paths_csv.c_str());
        }
        return 0;
      }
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
        task = sacher::experiments::evaluation_tasks(*env, seed, 1).front();
      }
      std::vector<sacher::experiments::RolloutPath> paths;
      const auto stats = sacher::experiments::evaluate(*env, {task}, policy_fn, &paths);
      if (out.empty()) out = fs::absolute(policy).parent_path().string();
      core::make_dirs(out);
      out = sacher::experiments::run_folder::tracking_prefix(out);
      const std::string tracking_yaml = core::to_yaml_text(root.resolved()["tracking"]);
      const std::string md = sacher::experiments::run_tracking(paths.front(), *layout.flight_dt,
                                                               tracking_yaml, out, plots);
      std::printf("path: start (%.2f, %.2f) goal (%.2f, %.2f), %zu samples, %s%s\n", task[0],
                  task[1], task[3], task[4], paths.front().states.size(),
                  stats.success > 0 ? "reached the goal" : "missed the goal",
                  stats.collision > 0 ? ", with a collision" : "");
      std::cout << md;
      std::printf("wrote %s.csv, %s.md%s\n", out.c_str(), out.c_str(),
                  plots ? (", " + out + ".png/.svg").c_str() : "");
      return 0;
    }
  } catch (const core::Error& e) {
    std::fprintf(stderr, "sacher: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sacher: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
