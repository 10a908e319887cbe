#include "sacher/experiments/trial_checkpoint.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>

#include "sacher/core/check.h"
#include "sacher/core/config.h"
#include "sacher/core/failpoint.h"
#include "sacher/core/files.h"

namespace sacher::experiments {

namespace fs = std::filesystem;

void TrialCheckpoints::save(const TrialCounters& c,
                            const std::function<void(const std::string&)>& write_parts) const {
  char name[32];
  std::snprintf(name, sizeof name, "epoch_%06d", c.epoch);
  const std::string final_dir = root_ + "/" + name;
  const std::string tmp_dir = final_dir + ".tmp";
  fs::remove_all(tmp_dir);
  core::make_dirs(tmp_dir);
  write_parts(tmp_dir);
  YAML::Node t;
  t["epoch"] = c.epoch;
  t["env_steps"] = c.env_steps;
  t["episodes"] = c.episodes;
  t["updates"] = c.updates;
  t["wall_time_s"] = c.wall_time_s;
  t["epochs_planned"] = c.epochs_planned;
  t["progress_rows"] = c.progress_rows;
  t["env_rng"] = c.env_rng;
  t["sampler_rng"] = c.sampler_rng;
  t["warmup_rng"] = c.warmup_rng;
  core::write_file_atomic(tmp_dir + "/trainer.yaml", core::to_yaml_text(t));
  fs::remove_all(final_dir);
  fs::rename(tmp_dir, final_dir);
  core::failpoint("checkpoint_commit");
  // The pointer file is the commit point: until it is replaced the old checkpoint stands.
  core::write_file_atomic(root_ + "/latest", std::string(name) + "\n");
  for (const auto& entry : fs::directory_iterator(root_))
    if (entry.is_directory() && entry.path().filename() != name) fs::remove_all(entry.path());
}

std::string TrialCheckpoints::latest() const {
  if (!core::path_exists(root_)) return "";
  for (const auto& entry : fs::directory_iterator(root_))
    if (entry.is_directory() && entry.path().extension() == ".tmp") fs::remove_all(entry.path());
  const std::string pointer = root_ + "/latest";
  if (!core::path_exists(pointer)) return "";
  std::string name = core::read_file(pointer);
  while (!name.empty() && (name.back() == '\n' || name.back() == ' ')) name.pop_back();
  return root_ + "/" + name;
}

TrialCounters TrialCheckpoints::read_counters(const std::string& folder) {
  const std::string file = folder + "/trainer.yaml";
  TrialCounters c;
  try {
    const YAML::Node t = YAML::Load(core::read_file(file));
    c.epoch = t["epoch"].as<int>();
    c.env_steps = t["env_steps"].as<int64_t>();
    c.episodes = t["episodes"].as<int64_t>();
    if (t["updates"]) c.updates = t["updates"].as<int64_t>();
    c.wall_time_s = t["wall_time_s"].as<double>();
    if (t["epochs_planned"]) c.epochs_planned = t["epochs_planned"].as<int>();
    c.progress_rows = t["progress_rows"].as<size_t>();
    c.env_rng = t["env_rng"].as<std::string>();
    c.sampler_rng = t["sampler_rng"].as<std::string>();
    c.warmup_rng = t["warmup_rng"].as<std::string>();
  } catch (const YAML::Exception& e) {
    SACHER_CHECK(false, file << ": malformed checkpoint (" << e.what() << ")");
  }
  return c;
}

}  // namespace sacher::experiments
