#include "sacher/experiments/status.h"

#include <signal.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>

#include "sacher/core/check.h"
#include "sacher/core/config.h"
#include "sacher/core/files.h"
#include "sacher/experiments/run_folder.h"

namespace sacher::experiments {

void write_status(const std::string& trial_dir, const TrialStatus& s) {
  YAML::Node n;
  n["state"] = s.state;
  n["epoch"] = s.epoch;
  n["epochs"] = s.epochs;
  n["eval_success"] = s.eval_success;
  if (std::isfinite(s.eval_return)) n["eval_return"] = s.eval_return;
  n["wall_time_s"] = s.wall_time_s;
  n["eta_s"] = s.eta_s;
  n["error"] = s.error;
  if (!s.heldout_error.empty()) n["heldout_error"] = s.heldout_error;
  if (s.state == "running") {
    n["pid"] = s.pid;
    n["host"] = s.host;
    n["heartbeat"] = s.heartbeat;
  }
  core::write_file_atomic(run_folder::status(trial_dir), core::to_yaml_text(n));
}

TrialStatus read_status(const std::string& trial_dir) {
  TrialStatus s;
  const std::string path = run_folder::status(trial_dir);
  if (!core::path_exists(path)) return s;
  try {
    const YAML::Node n = YAML::Load(core::read_file(path));
    s.state = n["state"].as<std::string>();
    s.epoch = n["epoch"].as<int>();
    s.epochs = n["epochs"].as<int>();
    s.eval_success = n["eval_success"].as<double>();
    if (n["eval_return"]) s.eval_return = n["eval_return"].as<double>();
    s.wall_time_s = n["wall_time_s"].as<double>();
    s.eta_s = n["eta_s"].as<double>();
    s.error = n["error"].as<std::string>();
    if (n["heldout_error"]) s.heldout_error = n["heldout_error"].as<std::string>();
    if (n["pid"]) s.pid = n["pid"].as<long>();
    if (n["host"]) s.host = n["host"].as<std::string>();
    if (n["heartbeat"]) s.heartbeat = n["heartbeat"].as<double>();
  } catch (const YAML::Exception& e) {
    SACHER_CHECK(false, path << ": malformed status file (" << e.what() << ")");
  }
  return s;
}

std::string eval_cell(const TrialStatus& s, envs::Headline headline) {
  char buf[64];
  if (headline == envs::Headline::kReturn && !std::isfinite(s.eval_return))
    std::snprintf(buf, sizeof buf, "eval return %8s", "-");  // no evaluation yet
  else if (headline == envs::Headline::kReturn)
    std::snprintf(buf, sizeof buf, "eval return %8.1f", s.eval_return);
  else
    std::snprintf(buf, sizeof buf, "eval success %5.1f %%", 100.0 * s.eval_success);
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "";
  return buf;
}

double unix_time() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string shown_state(const TrialStatus& s) {
  if (s.state != "running") return s.state;
  if (s.pid > 0 && !s.host.empty() && s.host == host_name())
    return (::kill(static_cast<pid_t>(s.pid), 0) == 0 || errno == EPERM) ? "running" : "dead";
  if (s.heartbeat > 0) {
    const double per_epoch = s.epoch > 0 ? s.wall_time_s / s.epoch : 0;
    const double limit = std::max(600.0, 3 * per_epoch);
    if (unix_time() - s.heartbeat > limit) return "dead";
  }
  return "running";
}

}  // namespace sacher::experiments
