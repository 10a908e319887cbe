#include "sacher/experiments/experiment_config.h"

#include <algorithm>
#include <set>
#include <thread>
#include <type_traits>

#include "sacher/control/tracking.h"
#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/envs/registry.h"
#include "sacher/experiments/run_folder.h"
#include "sacher/experiments/slurm.h"

namespace sacher::experiments {

namespace {

struct Preset {
  const char* name;
  const char* algorithm;
  const char* sampler;
};
constexpr Preset kPresets[] = {
    {"sacher", "sac", "her"},    {"sac", "sac", "uniform"}, {"ddpg", "ddpg", "uniform"},
    {"ddpg_her", "ddpg", "her"}, {"td3", "td3", "uniform"}, {"td3_her", "td3", "her"},
};

// Each mode's names in the enum's order.
template <class Mode>
const std::vector<std::string>& mode_names();
template <>
const std::vector<std::string>& mode_names<SamplerKind>() {
  static const std::vector<std::string> names = {"uniform", "her"};
  return names;
}
template <>
const std::vector<std::string>& mode_names<HerVariant>() {
  static const std::vector<std::string> names = {"stored", "sampled"};
  return names;
}
template <>
const std::vector<std::string>& mode_names<Schedule>() {
  static const std::vector<std::string> names = {"per_episode", "per_step"};
  return names;
}
template <>
const std::vector<std::string>& mode_names<Launcher>() {
  static const std::vector<std::string> names = {"local", "slurm"};
  return names;
}

// Reads a mode by its name; the rule's message lists the accepted names.
template <class Mode>
Mode read_mode(core::Config& node, const std::string& key, Mode fallback) {
  const auto& names = mode_names<Mode>();
  const std::string name =
      node.get<std::string>(key, names[static_cast<size_t>(fallback)], core::one_of(names));
  return static_cast<Mode>(std::find(names.begin(), names.end(), name) - names.begin());
}

ReplayConfig load_replay(core::Config& node) {
  ReplayConfig r;
  r.sampler = read_mode(node, "sampler", r.sampler);
  const std::string strategy = node.get<std::string>("her_strategy", "episode",
                                                     core::one_of({"episode", "future", "final"}));
  r.her.strategy = core::parse_her_strategy(strategy);
  r.her.k = node.get("her_k", r.her.k, core::at_least(0));
  r.her_variant = read_mode(node, "her_variant", r.her_variant);
  r.capacity = node.get<int64_t>("capacity", r.capacity, core::at_least<int64_t>(1));
  r.n_step = node.get("n_step", r.n_step, core::at_least(1));
  return r;
}

// The train keys over `t`; with `only_present`, only those the mapping gives (an algorithm
// entry's own `train` keys over the experiment's).
TrainConfig load_train(core::Config& node, TrainConfig t, bool only_present) {
  auto read = [&](const std::string& key, auto& member, auto... rule) {
    using T = std::decay_t<decltype(member)>;
    if (!only_present || node.has(key)) member = node.get<T>(key, member, rule...);
  };
  read("epochs", t.epochs, core::at_least(1));
  // With an env-step budget the episode count is not read, nor written to the resolved file.
  read("steps_per_epoch", t.steps_per_epoch, core::at_least<int64_t>(0));
  if (t.steps_per_epoch == 0)
    read("episodes_per_epoch", t.episodes_per_epoch, core::at_least(1));
  else if (node.has("episodes_per_epoch"))
    node.fail(
        "episodes_per_epoch",
        "with steps_per_epoch " + std::to_string(t.steps_per_epoch) +
            " an epoch ends at its env-step count, not an episode count: give one of the two");
  if (!only_present || node.has("schedule")) t.schedule = read_mode(node, "schedule", t.schedule);
  read("updates_per_episode", t.updates_per_episode, core::at_least(0));
  read("updates_per_step", t.updates_per_step, core::at_least(0));
  read("train_freq", t.train_freq, core::at_least(1));
  read("random_steps", t.random_steps, core::at_least<int64_t>(0));
  read("learning_starts", t.learning_starts, core::at_least<int64_t>(0));
  read("checkpoint_every", t.checkpoint_every, core::at_least(1));
  read("lr_decay_start", t.lr_decay_start, core::in_range(0.0, 1.0));
  read("lr_final_scale", t.lr_final_scale, core::in_range(0.0, 1.0));
  read("threads", t.threads, core::at_least(1));
  read("tensorboard", t.tensorboard);
  return t;
}

// Keys an algorithm entry's `train` mapping (and a variant) may set: the experiment's epochs
// and threads are shared by every trial (resume and the runner read them once).
const std::vector<std::string>& per_algorithm_train_keys() {
  static const std::vector<std::string> keys = {
      "episodes_per_epoch", "steps_per_epoch", "schedule",       "updates_per_episode",
      "updates_per_step",   "train_freq",      "random_steps",   "learning_starts",
      "checkpoint_every",   "lr_decay_start",  "lr_final_scale", "tensorboard"};
  return keys;
}
const std::vector<std::string>& replay_keys() {
  static const std::vector<std::string> keys = {"sampler",     "her_strategy", "her_k",
                                                "her_variant", "capacity",     "n_step"};
  return keys;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const Preset* find_preset(const std::string& name) {
  for (const auto& p : kPresets)
    if (name == p.name) return &p;
  return nullptr;
}

// One variant: its label, the entries it applies to (empty: all) and its key path -> value.
struct Variant {
  std::string label;
  std::vector<std::string> algorithms;
  std::vector<std::pair<std::string, YAML::Node>> set;
  std::string where;  // "file:line: variants[i]" for messages
};

std::string value_label(const YAML::Node& value) {
  return value.IsScalar() ? value.Scalar() : core::to_yaml_text(value).substr(0, 40);
}

// The `variants` list, strictly read through `root` (its messages name the file and line).
std::vector<Variant> read_variants(core::Config& root, const std::set<std::string>& entry_names) {
  std::vector<Variant> out;
  auto nodes = root.child_list("variants");
  if (root.has("variants") && nodes.empty())
    root.fail("variants", "expected a list of at least one variant");
  for (auto& node : nodes) {
    // This pass reads the file only for its variants, so it checks their keys itself.
    for (const auto& key : node.keys())
      if (!contains({"label", "algorithms", "set", "grid"}, key))
        node.fail(key, "unknown key (a variant has label, algorithms, and set or grid)");
    const bool named = node.has("set"), grid = node.has("grid");
    if (named == grid)
      node.fail("", "expected either `set` (with a `label`) or `grid`, not " +
                        std::string(named ? "both" : "neither"));
    std::vector<std::string> scope = node.get("algorithms", std::vector<std::string>{});
    for (const auto& a : scope)
      if (!entry_names.count(a)) node.fail("algorithms", "no algorithm is named '" + a + "'");
    if (node.has("algorithms") && scope.empty())
      node.fail("algorithms", "expected at least one algorithm name");
    const YAML::Node body = (named ? node.raw()["set"] : node.raw()["grid"]);
    const std::string section = named ? "set" : "grid";
    if (!body.IsMap() || body.size() == 0)
      node.fail(section, "expected a mapping of key paths (agent.*, replay.*, train.*) to " +
                             std::string(named ? "values" : "lists of values"));
    (void)node.take(section);
    std::vector<std::pair<std::string, YAML::Node>> keys;
    for (const auto& kv : body) keys.emplace_back(kv.first.as<std::string>(), kv.second);
    if (named) {
      Variant v;
      v.label = node.require<std::string>("label");
      v.algorithms = scope;
      v.set = keys;
      v.where = node.where("set");
      out.push_back(v);
      continue;
    }
    // A grid: every combination of the lists, in the order written (the last key fastest).
    if (node.has("label"))
      node.fail("label", "a grid labels its variants key=value; remove `label`");
    std::vector<std::vector<YAML::Node>> lists;
    for (const auto& [key, value] : keys) {
      if (!value.IsSequence() || value.size() == 0)
        node.fail("grid", key + ": expected a non-empty list of values, got " +
                              (value.IsSequence() ? std::string("[]") : value_label(value)));
      lists.emplace_back(value.begin(), value.end());
    }
    std::vector<size_t> at(lists.size(), 0);
    for (;;) {
      Variant v;
      v.algorithms = scope;
      v.where = node.where("grid");
      for (size_t k = 0; k < keys.size(); ++k) {
        const std::string& path = keys[k].first;
        const std::string short_name = path.substr(path.rfind('.') + 1);
        v.label += (k ? "," : "") + short_name + "=" + value_label(lists[k][at[k]]);
        v.set.emplace_back(path, lists[k][at[k]]);
      }
      out.push_back(v);
      size_t k = lists.size();
      while (k > 0 && ++at[k - 1] == lists[k - 1].size()) at[--k] = 0;
      if (k == 0) break;
    }
  }
  return out;
}

// Checks that `entry` (an algorithm of the file) has the key path `path`; throws naming the
// variant, the key and the algorithm.
void check_variant_key(const Variant& v, const std::string& path, const std::string& entry,
                       const std::string& algorithm) {
  const auto dot = path.find('.');
  const std::string section = dot == std::string::npos ? "" : path.substr(0, dot);
  const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
  auto fail = [&](const std::string& message) {
    throw core::Error(v.where + ": " + path + ": " + message);
  };
  if (section == "agent") {
    if (contains(agents::agent_keys(algorithm), key)) return;
    const auto with = agents::algorithms_with_key(key);
    if (with.empty())
      fail("unknown agent key (the keys of " + algorithm + ": " +
           joined(agents::agent_keys(algorithm)) + ")");
    fail("algorithm '" + entry + "' (" + algorithm + ") has no such key; it is " + joined(with) +
         "'s: scope the variant to those entries with `algorithms: [...]`");
  }
  if (section == "replay") {
    if (!contains(replay_keys(), key))
      fail("unknown replay key (expected one of " + joined(replay_keys()) + ")");
    return;
  }
  if (section == "train") {
    if (key == "epochs" || key == "threads")
      fail("train." + key + " is the experiment's, shared by every trial");
    if (!contains(per_algorithm_train_keys(), key))
      fail("unknown train key (expected one of " + joined(per_algorithm_train_keys()) + ")");
    return;
  }
  fail("expected a key path inside an algorithm entry: agent.<key>, replay.<key> or train.<key>");
}

// The algorithm entries with the variants applied: each entry once per variant that applies
// to it (named "<name>+<label>", preset explicit), an entry that none applies to as written.
YAML::Node expand_variants(const YAML::Node& entries, const std::vector<Variant>& variants) {
  YAML::Node out(YAML::NodeType::Sequence);
  for (const auto& entry : entries) {
    const std::string name =
        entry["name"] && entry["name"].IsScalar() ? entry["name"].Scalar() : "";
    const std::string preset_name =
        entry["preset"] && entry["preset"].IsScalar() ? entry["preset"].Scalar() : name;
    const Preset* preset = find_preset(preset_name);
    std::string algorithm = preset ? preset->algorithm : "";
    if (entry["agent"] && entry["agent"]["algorithm"] && entry["agent"]["algorithm"].IsScalar())
      algorithm = entry["agent"]["algorithm"].Scalar();
    std::set<std::string> labels;
    bool any = false;
    for (const auto& v : variants) {
      if (!v.algorithms.empty() && !contains(v.algorithms, name)) continue;
      any = true;
      if (v.label.empty() || v.label.find('/') != std::string::npos)
        throw core::Error(v.where + ": variant label '" + v.label +
                          "': expected a non-empty label without '/'");
      if (!labels.insert(v.label).second)
        throw core::Error(v.where + ": two variants of '" + name + "' have the label '" + v.label +
                          "'");
      YAML::Node copy = YAML::Clone(entry);
      copy["name"] = name + kVariantSeparator + v.label;
      copy["preset"] = preset_name;
      for (const auto& [path, value] : v.set) {
        check_variant_key(v, path, name, algorithm);
        const auto dot = path.find('.');
        const std::string section = path.substr(0, dot), key = path.substr(dot + 1);
        if (!copy[section] || !copy[section].IsMap())
          copy[section] = YAML::Node(YAML::NodeType::Map);
        copy[section][key] = YAML::Clone(value);
      }
      out.push_back(copy);
    }
    if (!any) out.push_back(YAML::Clone(entry));
  }
  return out;
}

}  // namespace

double lr_scale_at_epoch(const TrainConfig& train, int epoch) {
  const double progress = static_cast<double>(epoch) / train.epochs;
  if (progress <= train.lr_decay_start) return 1.0;
  const double decayed = (progress - train.lr_decay_start) / (1.0 - train.lr_decay_start);
  return 1.0 - (1.0 - train.lr_final_scale) * decayed;
}

const char* mode_name(SamplerKind mode) {
  return mode_names<SamplerKind>()[static_cast<size_t>(mode)].c_str();
}
const char* mode_name(HerVariant mode) {
  return mode_names<HerVariant>()[static_cast<size_t>(mode)].c_str();
}
const char* mode_name(Schedule mode) {
  return mode_names<Schedule>()[static_cast<size_t>(mode)].c_str();
}
const char* mode_name(Launcher mode) {
  return mode_names<Launcher>()[static_cast<size_t>(mode)].c_str();
}

Launcher parse_launcher(const std::string& name) {
  const auto& names = mode_names<Launcher>();
  const auto at = std::find(names.begin(), names.end(), name);
  SACHER_CHECK(at != names.end(),
               "--launcher: expected one of {" << joined(names) << "}, got " << name);
  return static_cast<Launcher>(at - names.begin());
}

std::string TrialSpec::dir_name() const { return run_folder::trial_name(algorithm->label, seed); }

std::vector<std::string> algorithm_presets() {
  std::vector<std::string> names;
  for (const auto& p : kPresets) names.push_back(p.name);
  return names;
}

std::unique_ptr<envs::GoalEnv> ExperimentConfig::make_env() const {
  auto node = core::Config::from_string(env_yaml, source + " (env)");
  auto env = envs::make_env(node);
  node.finish();
  return env;
}

std::vector<TrialSpec> ExperimentConfig::trials() const {
  std::vector<TrialSpec> out;
  for (const auto& a : algorithms)
    for (uint64_t s : seeds) {
      TrialSpec t;
      t.index = static_cast<int>(out.size());
      t.algorithm = &a;
      t.seed = s;
      out.push_back(t);
    }
  return out;
}

ExperimentConfig load_experiment(const std::string& path,
                                 const std::vector<std::string>& overrides) {
  SACHER_CHECK(core::path_exists(path), path << ": no such experiment file");
  return parse_experiment(core::read_file(path), path, overrides);
}

EvalConfig load_eval_config(core::Config& evaluation) {
  EvalConfig ev;
  ev.episodes = evaluation.get("episodes", ev.episodes, core::at_least(1));
  ev.seed = evaluation.get("seed", ev.seed);
  ev.final_fraction =
      evaluation.get("final_fraction", ev.final_fraction, core::in_open_closed(0.0, 1.0));
  // The validation set was called the (held-out) test set: its old keys still read.
  for (const auto& [old_key, key] :
       {std::pair<std::string, std::string>{"test_episodes", "validation_episodes"},
        {"test_seed", "validation_seed"}}) {
    if (!evaluation.has(old_key)) continue;
    if (evaluation.has(key))
      evaluation.fail(old_key, "give " + key + " or its old name " + old_key + ", not both");
    evaluation.set_default(key, evaluation.take(old_key));
  }
  ev.validation_episodes =
      evaluation.get("validation_episodes", ev.validation_episodes, core::at_least(1));
  ev.validation_seed = evaluation.get("validation_seed", ev.validation_seed);
  ev.test_split_episodes =
      evaluation.get("test_split_episodes", ev.test_split_episodes, core::at_least(1));
  ev.test_split_seed = evaluation.get("test_split_seed", ev.test_split_seed);
  if (ev.validation_seed == ev.seed)
    evaluation.fail("validation_seed",
                    "expected a seed other than evaluation.seed (" + std::to_string(ev.seed) +
                        "): the validation tasks are held out from the fixed ones");
  if (ev.test_split_seed == ev.seed || ev.test_split_seed == ev.validation_seed)
    evaluation.fail("test_split_seed",
                    "expected a seed other than evaluation.seed and validation_seed: the test "
                    "split is held out from both");
  return ev;
}

ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& source,
                                  const std::vector<std::string>& overrides) {
  auto root = core::Config::from_string(yaml_text, source, overrides);
  if (root.has("variants")) {
    // Sweeps: read the variants strictly here (messages name the file's lines), then read the
    // file again with the algorithm entries expanded and no `variants` key.
    std::set<std::string> names;
    const YAML::Node entries = root.raw()["algorithms"];
    if (entries && entries.IsSequence())
      for (const auto& entry : entries)
        if (entry["name"] && entry["name"].IsScalar()) names.insert(entry["name"].Scalar());
    const auto variants = read_variants(root, names);
    YAML::Node expanded = YAML::Clone(root.raw());
    expanded.remove("variants");
    if (entries && entries.IsSequence())
      expanded["algorithms"] = expand_variants(entries, variants);
    root = core::Config::from_string(core::to_yaml_text(expanded), source + " (variants expanded)");
  }
  ExperimentConfig e;
  e.source = source;
  e.name = root.require<std::string>("name");
  SACHER_CHECK(!e.name.empty() && e.name.find('/') == std::string::npos,
               root.where("name") << ": expected a non-empty name without '/'");

  // The environment is built once here so that its keys are checked now, not in a trial.
  auto env_node = root.child("env");
  auto env = envs::make_env(env_node);
  (void)env;

  std::set<std::string> labels;
  std::vector<core::Config>
      entry_trains;  // each entry's own train keys, read after the experiment's
  auto algorithm_nodes = root.child_list("algorithms");
  if (algorithm_nodes.empty()) root.fail("algorithms", "expected a list of at least one algorithm");
  for (auto& node : algorithm_nodes) {
    AlgorithmSpec a;
    a.label = node.require<std::string>("name");
    if (a.label.empty() || a.label.find('/') != std::string::npos)
      node.fail("name", "expected a non-empty name without '/' (it names the trials' folder)");
    a.preset = node.get<std::string>("preset", a.label, core::one_of(algorithm_presets()));
    if (!labels.insert(a.label).second)
      node.fail("name", "algorithm '" + a.label + "' appears twice");
    const Preset* preset = nullptr;
    for (const auto& p : kPresets)
      if (a.preset == p.name) preset = &p;
    auto agent_node = node.child("agent");
    agent_node.set_default("algorithm", YAML::Node(preset->algorithm));
    a.agent = agents::load_agent_config(agent_node);
    const auto offered = env->input_feature_sets();
    if (std::find(offered.begin(), offered.end(), a.agent.input_features) == offered.end()) {
      std::string names;
      for (const auto& n : offered) names += (names.empty() ? "" : ", ") + n;
      agent_node.fail("input_features", "env " + env->spec().id + " offers {" + names + "}, got '" +
                                            a.agent.input_features + "'");
    }
    auto replay_node = node.child("replay");
    replay_node.set_default("sampler", YAML::Node(preset->sampler));
    a.replay = load_replay(replay_node);
    if (a.replay.sampler == SamplerKind::kHer && env->spec().goal_dim == 0)
      replay_node.fail("sampler", "env " + env->spec().id +
                                      " has no goal (goal_dim 0), so HER has nothing to relabel; "
                                      "use sampler: uniform (presets sac, ddpg, td3)");
    if (a.replay.n_step > env->spec().max_steps)
      replay_node.fail("n_step", "expected at most the episode length " +
                                     std::to_string(env->spec().max_steps) + ", got " +
                                     std::to_string(a.replay.n_step));
    if (a.replay.n_step > 1 && a.replay.sampler == SamplerKind::kHer &&
        a.replay.her_variant == HerVariant::kStored)
      replay_node.fail("n_step",
                       "n-step returns need her_variant: sampled (stored HER copies "
                       "are single steps), got n_step " +
                           std::to_string(a.replay.n_step) + " with her_variant stored");
    // The entry's own train keys (only when it has some: the resolved entry lists them alone).
    auto own_train =
        node.has("train") ? node.child("train") : core::Config::from_string("{}", source);
    for (const auto& key : own_train.keys())
      if (!contains(per_algorithm_train_keys(), key))
        own_train.fail(key, key == "epochs" || key == "threads"
                                ? "train." + key + " is the experiment's, shared by every trial"
                                : "unknown key (an algorithm's train keys: " +
                                      joined(per_algorithm_train_keys()) + ")");
    entry_trains.push_back(own_train);
    e.algorithms.push_back(std::move(a));
  }
  e.seeds = root.get("seeds", std::vector<uint64_t>{0, 1, 2, 3});
  if (e.seeds.empty()) root.fail("seeds", "expected at least one seed");
  if (std::set<uint64_t>(e.seeds.begin(), e.seeds.end()).size() != e.seeds.size())
    root.fail("seeds", "a seed appears twice");

  auto train = root.child("train");
  e.train = load_train(train, TrainConfig{}, false);
  for (size_t i = 0; i < e.algorithms.size(); ++i)
    e.algorithms[i].train = load_train(entry_trains[i], e.train, true);
  auto evaluation = root.child("evaluation");
  e.evaluation = load_eval_config(evaluation);

  auto runner = root.child("runner");
  e.runner.workers = runner.get("workers", e.runner.workers, core::at_least(0));
  e.runner.launcher = read_mode(runner, "launcher", e.runner.launcher);
  auto slurm = runner.child("slurm");
  (void)load_slurm_options(slurm);

  auto report = root.child("report");
  e.report.best_algorithm = report.get<std::string>("best_algorithm", e.algorithms.front().label);
  if (!labels.count(e.report.best_algorithm))
    report.fail("best_algorithm", "no algorithm is named '" + e.report.best_algorithm + "'");
  e.report.paths = report.get("paths", e.report.paths, core::at_least(0));
  e.report.plots = report.get("plots", e.report.plots);

  auto tracking = root.child("tracking");
  e.tracking_enabled = tracking.get("enabled", false);
  e.tracking_path = tracking.get("path", 0, core::at_least(0));
  (void)control::load_tracking_config(tracking);

  root.finish();
  const YAML::Node resolved = root.resolved();
  e.env_yaml = core::to_yaml_text(resolved["env"]);
  e.tracking_yaml = core::to_yaml_text(resolved["tracking"]);
  e.slurm_yaml = core::to_yaml_text(resolved["runner"]["slurm"]);
  e.resolved_yaml = root.resolved_yaml();
  return e;
}

}  // namespace sacher::experiments
