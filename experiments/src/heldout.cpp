#include "sacher/experiments/heldout.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "sacher/core/check.h"
#include "sacher/core/config.h"
#include "sacher/core/csv.h"
#include "sacher/core/failpoint.h"
#include "sacher/core/files.h"
#include "sacher/core/stats.h"

namespace sacher::experiments {

namespace {

std::string csv_path(const std::string& dir, const std::string& name) {
  return dir + "/" + name + ".csv";
}
std::string yaml_path(const std::string& dir, const std::string& name) {
  return dir + "/" + name + ".yaml";
}

YAML::Node interval_node(double share, size_t n) {
  YAML::Node node(YAML::NodeType::Sequence);
  const auto ci = core::wilson_interval(std::round(share * n), static_cast<double>(n));
  node.push_back(ci.lo);
  node.push_back(ci.hi);
  return node;
}

}  // namespace

double HeldOut::share(bool (*pick)(const TaskOutcome&)) const {
  if (tasks.empty()) return std::numeric_limits<double>::quiet_NaN();
  double n = 0;
  for (const auto& t : tasks) n += pick(t);
  return n / static_cast<double>(tasks.size());
}
double HeldOut::success() const {
  return share([](const TaskOutcome& t) { return t.success; });
}
double HeldOut::collision() const {
  return share([](const TaskOutcome& t) { return t.collision; });
}
double HeldOut::clean_success() const {
  return share([](const TaskOutcome& t) { return t.clean(); });
}

double HeldOut::mean_return() const {
  if (tasks.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (const auto& t : tasks) sum += t.episode_return;
  return sum / static_cast<double>(tasks.size());
}

double TaskOutcome::score(envs::Headline headline) const {
  return envs::by_headline<double>(headline, clean(), success, episode_return);
}

double HeldOut::score(envs::Headline headline) const {
  return envs::by_headline(headline, clean_success(), success(), mean_return());
}

double HeldOut::forced() const {
  for (const auto& t : tasks)
    if (!t.collision_forced) return std::numeric_limits<double>::quiet_NaN();
  return share([](const TaskOutcome& t) { return *t.collision_forced; });
}

double HeldOut::share_unforced(bool (*pick)(const TaskOutcome&)) const {
  double n = 0, picked = 0;
  for (const auto& t : tasks) {
    if (!t.collision_forced) return std::numeric_limits<double>::quiet_NaN();
    if (*t.collision_forced) continue;
    ++n;
    picked += pick(t);
  }
  return n > 0 ? picked / n : std::numeric_limits<double>::quiet_NaN();
}

double HeldOut::clean_success_unforced() const {
  return share_unforced([](const TaskOutcome& t) { return t.clean(); });
}

HeldOut evaluate_held_out(envs::GoalEnv& env, const std::vector<envs::Task>& tasks,
                          const PolicyFn& policy, int epoch, uint64_t seed) {
  HeldOut out;
  out.epoch = epoch;
  out.seed = seed;
  std::vector<RolloutPath> flown;
  evaluate(env, tasks, policy, &flown);
  for (const auto& path : flown) {
    TaskOutcome t;
    t.success = path.success;
    t.collision = path.collision;
    t.collision_forced = env.collision_forced(path.task);
    t.length = path.length;
    t.episode_return = path.episode_return;
    out.tasks.push_back(t);
  }
  return out;
}

void write_held_out(const std::string& trial_dir, const HeldOut& r, const std::string& name) {
  std::ostringstream csv;
  csv << "task,success,collision,collision_forced,length,return\n";
  for (size_t i = 0; i < r.tasks.size(); ++i) {
    const auto& t = r.tasks[i];
    csv << i << "," << t.success << "," << t.collision << ","
        << (t.collision_forced ? std::to_string(*t.collision_forced) : "") << "," << t.length << ","
        << core::format_number(t.episode_return) << "\n";
  }
  const size_t n = r.tasks.size();
  YAML::Node y;
  y["epoch"] = r.epoch;
  y["seed"] = r.seed;
  y["episodes"] = n;
  y["success"] = r.success();
  y["success_ci95"] = interval_node(r.success(), n);
  y["collision"] = r.collision();
  y["clean_success"] = r.clean_success();
  y["clean_success_ci95"] = interval_node(r.clean_success(), n);
  y["mean_return"] = r.mean_return();
  if (std::isfinite(r.forced())) {
    y["collision_forced"] = r.forced();
    y["clean_success_unforced"] = r.clean_success_unforced();
  }
  // The CSV first: the YAML (with the epoch) is what marks the evaluation as complete.
  core::write_file_atomic(csv_path(trial_dir, name), csv.str());
  core::failpoint("heldout_write");
  core::write_file_atomic(yaml_path(trial_dir, name), core::to_yaml_text(y));
}

std::optional<HeldOut> read_held_out(const std::string& trial_dir, const std::string& name) {
  if (!core::path_exists(yaml_path(trial_dir, name)) ||
      !core::path_exists(csv_path(trial_dir, name)))
    return std::nullopt;
  HeldOut r;
  try {
    const YAML::Node y = YAML::Load(core::read_file(yaml_path(trial_dir, name)));
    r.epoch = y["epoch"].as<int>();
    r.seed = y["seed"].as<uint64_t>();
  } catch (const YAML::Exception& e) {
    SACHER_CHECK(false, yaml_path(trial_dir, name)
                            << ": malformed held-out summary (" << e.what() << ")");
  }
  const core::CsvTable table = core::read_csv(csv_path(trial_dir, name));
  const size_t success = table.column("success"), collision = table.column("collision"),
               forced = table.column("collision_forced"), length = table.column("length"),
               ret = table.column("return");
  for (const auto& row : table.rows) {
    TaskOutcome t;
    t.success = row[success] != 0;
    t.collision = row[collision] != 0;
    if (std::isfinite(row[forced])) t.collision_forced = row[forced] != 0;
    t.length = static_cast<int>(row[length]);
    t.episode_return = row[ret];
    r.tasks.push_back(t);
  }
  return r;
}

std::vector<ReferenceResult> evaluate_references(envs::GoalEnv& env,
                                                 const std::vector<envs::Task>& test_tasks,
                                                 uint64_t test_seed,
                                                 const std::vector<envs::Task>& fixed_tasks) {
  std::vector<ReferenceResult> out;
  std::vector<std::optional<bool>> forced;  // the search runs once per task, for all controllers
  for (const auto& c : env.reference_controllers()) {
    ReferenceResult r;
    r.name = c.name;
    r.description = c.description;
    envs::ControllerFn act = c.make(0);
    const PolicyFn policy = [&act](const float* in, float* a) { act(in, a); };
    std::vector<RolloutPath> flown;
    evaluate(env, test_tasks, policy, &flown);
    if (forced.empty())
      for (const auto& task : test_tasks) forced.push_back(env.collision_forced(task));
    r.test.seed = test_seed;
    for (size_t i = 0; i < flown.size(); ++i) {
      TaskOutcome t;
      t.success = flown[i].success;
      t.collision = flown[i].collision;
      t.collision_forced = forced[i];
      t.length = flown[i].length;
      t.episode_return = flown[i].episode_return;
      r.test.tasks.push_back(t);
    }
    act = c.make(0);
    r.fixed = evaluate(env, fixed_tasks, policy);
    out.push_back(std::move(r));
  }
  return out;
}

std::string reference_csv(const std::vector<ReferenceResult>& references, envs::Headline headline) {
  const bool with_return = headline != envs::Headline::kCleanSuccess;
  std::ostringstream csv;
  csv << "controller,tasks,episodes,success,collision,clean_success,clean_success_ci_lo,clean_"
         "success_ci_hi,clean_success_unforced"
      << (with_return ? ",mean_return" : "") << "\n";
  auto num = [](double v) { return std::isfinite(v) ? core::format_number(v) : std::string(); };
  for (const auto& r : references) {
    const double n = static_cast<double>(r.test.tasks.size());
    const auto ci = core::wilson_interval(std::round(r.test.clean_success() * n), n);
    csv << r.name << ",test," << r.test.tasks.size() << "," << num(r.test.success()) << ","
        << num(r.test.collision()) << "," << num(r.test.clean_success()) << "," << num(ci.lo) << ","
        << num(ci.hi) << "," << num(r.test.clean_success_unforced());
    if (with_return) csv << "," << num(r.test.mean_return());
    csv << "\n"
        << r.name << ",fixed,," << num(r.fixed.success) << "," << num(r.fixed.collision) << ","
        << num(r.fixed.clean_success) << ",,,";
    if (with_return) csv << "," << num(r.fixed.mean_return);
    csv << "\n";
  }
  return csv.str();
}

namespace {

// Mean, standard deviation over the tasks and the normal-approximation 95 % interval of the mean.
struct ReturnSpread {
  double mean = 0, std = 0, lo = 0, hi = 0;
};
ReturnSpread return_spread(const HeldOut& r) {
  ReturnSpread s;
  const double n = static_cast<double>(r.tasks.size());
  if (n == 0) return {NAN, NAN, NAN, NAN};
  s.mean = r.mean_return();
  double ss = 0;
  for (const auto& t : r.tasks) ss += (t.episode_return - s.mean) * (t.episode_return - s.mean);
  s.std = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  const double half = 1.959964 * s.std / std::sqrt(n);
  s.lo = s.mean - half;
  s.hi = s.mean + half;
  return s;
}

std::string fixed1(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

std::string reference_table_md(const std::vector<ReferenceResult>& references,
                               envs::Headline headline) {
  std::ostringstream md;
  if (headline == envs::Headline::kReturn) {
    md << "| reference controller | what it does | held-out mean return [95 % CI] | std over "
          "tasks | success % | fixed tasks: mean return |\n|---|---|---|---|---|---|\n";
    for (const auto& r : references) {
      const ReturnSpread s = return_spread(r.test);
      md << "| " << r.name << " | " << r.description << " | " << fixed1(s.mean) << " ["
         << fixed1(s.lo) << ", " << fixed1(s.hi) << "] | " << fixed1(s.std) << " | "
         << fixed1(100 * r.test.success()) << " | " << fixed1(r.fixed.mean_return) << " |\n";
    }
    return md.str();
  }
  if (headline == envs::Headline::kSuccess) {
    md << "| reference controller | what it does | held-out success % [95 % CI] | held-out mean "
          "return | fixed tasks: success % |\n|---|---|---|---|---|\n";
    for (const auto& r : references) {
      const double n = static_cast<double>(r.test.tasks.size());
      const auto ci = core::wilson_interval(std::round(r.test.success() * n), n);
      md << "| " << r.name << " | " << r.description << " | " << fixed1(100 * r.test.success())
         << " [" << fixed1(100 * ci.lo) << ", " << fixed1(100 * ci.hi) << "] | "
         << fixed1(r.test.mean_return()) << " | " << fixed1(100 * r.fixed.success) << " |\n";
    }
    return md.str();
  }
  md << "| reference controller | what it does | held-out clean success % [95 % CI] | success % | "
        "collision % | "
        "clean on unforced tasks % | fixed tasks: clean success % | success % |\n"
        "|---|---|---|---|---|---|---|---|\n";
  auto pct = [](double v) {
    if (!std::isfinite(v)) return std::string("-");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", 100 * v);
    return std::string(buf);
  };
  for (const auto& r : references) {
    const double n = static_cast<double>(r.test.tasks.size());
    const auto ci = core::wilson_interval(std::round(r.test.clean_success() * n), n);
    md << "| " << r.name << " | " << r.description << " | " << pct(r.test.clean_success()) << " ["
       << pct(ci.lo) << ", " << pct(ci.hi) << "] | " << pct(r.test.success()) << " | "
       << pct(r.test.collision()) << " | " << pct(r.test.clean_success_unforced()) << " | "
       << pct(r.fixed.clean_success) << " | " << pct(r.fixed.success) << " |\n";
  }
  return md.str();
}

std::string held_out_line(const HeldOut& r, envs::Headline headline) {
  const double n = static_cast<double>(r.tasks.size());
  if (headline == envs::Headline::kReturn) {
    const ReturnSpread s = return_spread(r);
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "mean return %.2f [%.2f, %.2f] (95 %% normal interval), std %.2f over %zu "
                  "tasks, seed %llu; success %.1f %%",
                  s.mean, s.lo, s.hi, s.std, r.tasks.size(),
                  static_cast<unsigned long long>(r.seed), 100 * r.success());
    return buf;
  }
  auto pct_ci = [&](double share) {
    const auto ci = core::wilson_interval(std::round(share * n), n);
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.1f %% [%.1f, %.1f]", 100 * share, 100 * ci.lo, 100 * ci.hi);
    return std::string(buf);
  };
  if (headline == envs::Headline::kSuccess) {
    // No collisions to tell apart; the return beside, as the field's tables give it.
    const ReturnSpread ret = return_spread(r);
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  " (95 %% Wilson interval, %zu tasks, seed %llu); mean return %.2f, std %.2f",
                  r.tasks.size(), static_cast<unsigned long long>(r.seed), ret.mean, ret.std);
    return "success " + pct_ci(r.success()) + buf;
  }
  std::ostringstream out;
  out << "clean success " << pct_ci(r.clean_success()) << ", success " << pct_ci(r.success())
      << ", collision " << pct_ci(r.collision()) << " (95 % Wilson intervals, " << r.tasks.size()
      << " tasks, seed " << r.seed << ")";
  if (std::isfinite(r.forced())) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "; a collision is forced in %.1f %% of them, clean success on the others %.1f %%",
                  100 * r.forced(), 100 * r.clean_success_unforced());
    out << buf;
  }
  return out.str();
}

std::vector<envs::Task> validation_tasks(const envs::GoalEnv& env, const EvalConfig& evaluation) {
  return evaluation_tasks(env, evaluation.validation_seed, evaluation.validation_episodes);
}

std::vector<envs::Task> test_split_tasks(const envs::GoalEnv& env, const EvalConfig& evaluation) {
  return evaluation_tasks(env, evaluation.test_split_seed, evaluation.test_split_episodes);
}

bool held_out_current(const std::optional<HeldOut>& held, int epoch, uint64_t seed, int episodes) {
  return held && held->epoch == epoch && held->seed == seed &&
         static_cast<int>(held->tasks.size()) == episodes;
}

}  // namespace sacher::experiments
