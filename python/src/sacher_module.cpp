// sacher._sacher: the env registry's GoalEnvs for Python (torch-free). One env (`Env`) returns
// Gymnasium's step tuple with fresh numpy arrays; `VectorEnv` steps n envs in one call with the
// GIL released into numpy arrays over its own buffers (no copy per step). The Python classes
// of sacher/envs.py and sacher/vector.py wrap both with Gymnasium's spaces and conventions.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sacher/core/check.h"
#include "sacher/core/config.h"
#include "sacher/envs/goal_env.h"
#include "sacher/envs/registry.h"

namespace py = pybind11;
using sacher::core::Config;
using sacher::core::Error;
using sacher::envs::GoalEnv;
using sacher::envs::GoalObs;

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// ---------------------------------------------------------------------------------------------
// Options: Python keyword arguments -> the env's YAML mapping, read by the registry's loader.

YAML::Node to_yaml(py::handle value, const std::string& key) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (auto item : value.cast<py::dict>())
      map[py::str(item.first).cast<std::string>()] = to_yaml(item.second, key);
    return map;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) ||
      py::isinstance<py::array>(value)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (auto item : py::iter(value)) seq.push_back(to_yaml(item, key));
    return seq;
  }
  if (py::hasattr(value, "__index__")) return YAML::Node(std::to_string(value.cast<long long>()));
  if (py::hasattr(value, "__float__")) {
    std::ostringstream text;
    text.precision(17);
    text << value.cast<double>();
    return YAML::Node(text.str());
  }
  throw py::type_error("option " + key + ": cannot pass a " +
                       py::str(py::type::handle_of(value)).cast<std::string>() +
                       " (expected a number, a string, a bool, a list or a dict)");
}

// The keys an env reads, defaults included: the resolved tree of a default build.
std::vector<std::string> env_keys(const std::string& name) {
  YAML::Node root(YAML::NodeType::Map);
  root["name"] = name;
  Config node = Config::from_string(sacher::core::to_yaml_text(root), "(defaults)");
  sacher::envs::make_env(node);
  std::vector<std::string> keys;
  for (const auto& kv : node.resolved()) {
    const auto key = kv.first.as<std::string>();
    if (key != "name") keys.push_back(key);
  }
  return keys;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// Error text without the line of the generated YAML ("sacher.make('uav'):3: key: ..." ->
// "sacher.make('uav'): key: ..."): the options have no file lines.
std::string without_line(const std::string& message, const std::string& source) {
  if (message.compare(0, source.size() + 1, source + ":") != 0) return message;
  size_t at = source.size() + 1;
  while (at < message.size() && std::isdigit(static_cast<unsigned char>(message[at]))) ++at;
  if (at == source.size() + 1 || at >= message.size() || message[at] != ':') return message;
  return source + message.substr(at);
}

// Builds registry env `name` with `options` checked as an experiment file's `env` mapping is.
std::unique_ptr<GoalEnv> build_env(const std::string& name, const py::dict& options,
                                   std::string* resolved_yaml) {
  const std::string source = "sacher.make('" + name + "')";
  YAML::Node root(YAML::NodeType::Map);
  root["name"] = name;
  for (auto item : options) {
    const auto key = py::str(item.first).cast<std::string>();
    if (key == "name") throw py::value_error(source + ": 'name' is the env's name, not an option");
    root[key] = to_yaml(item.second, key);
  }
  try {
    Config node = Config::from_string(sacher::core::to_yaml_text(root), source);
    auto env = sacher::envs::make_env(node);
    try {
      node.finish();
    } catch (const Error& e) {
      throw Error(std::string(e.what()) + " (the options of env '" + name +
                  "': " + joined(env_keys(name)) + ")");
    }
    if (resolved_yaml) *resolved_yaml = node.resolved_yaml();
    return env;
  } catch (const Error& e) {
    throw Error(without_line(e.what(), source));
  }
}

// ---------------------------------------------------------------------------------------------
// Arrays in and out.

py::array_t<float> copy_of(const std::vector<float>& v) {
  py::array_t<float> out(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(out.mutable_data(), v.data(), v.size() * sizeof(float));
  return out;
}

// A real-valued array (floating or integer dtype, or a sequence of numbers) as float32, C order;
// TypeError for any other dtype, naming it.
FloatArray real_array(py::handle value, const char* what) {
  if (py::isinstance<FloatArray>(value)) return py::reinterpret_borrow<FloatArray>(value);
  py::array arr;
  try {
    arr = py::array::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!arr) throw py::type_error(std::string(what) + ": expected an array of numbers");
  const char kind = arr.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(std::string(what) +
                         ": expected real numbers (a float or integer dtype), "
                         "got dtype " +
                         py::str(arr.dtype()).cast<std::string>());
  return FloatArray::ensure(arr);
}

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i)
    s += std::to_string(a.shape(i)) + (a.ndim() == 1 ? "," : (i + 1 < a.ndim() ? ", " : ""));
  return s + ")";
}

void check_finite(const float* a, int n, const std::string& what) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(a[i]))
      throw py::value_error(what + ": element " + std::to_string(i) + " is not finite (" +
                            std::to_string(a[i]) + ")");
}

// ---------------------------------------------------------------------------------------------
// A reference controller of an env (no learning: the report's random, pursuit, planner, ...).

class PyController {
 public:
  PyController(std::string name, sacher::envs::ControllerFn act, const sacher::envs::EnvSpec& spec)
      : name_(std::move(name)),
        act_(std::move(act)),
        obs_dim_(spec.obs_dim),
        goal_dim_(spec.goal_dim),
        action_dim_(spec.action_dim) {}

  // The action (agent units in [-1, 1]) for an observation as reset() and step() return it.
  // A controller may keep its episode's plan: it sees a new episode where the observation does
  // not follow from the last one.
  py::array_t<float> act(py::handle observation) {
    std::vector<float> row(static_cast<size_t>(obs_dim_ + goal_dim_));
    if (goal_dim_ == 0) {
      copy_part(observation, "observation", obs_dim_, row.data());
    } else {
      if (!py::isinstance<py::dict>(observation))
        throw py::type_error(name_ +
                             ": expected the goal env's observation dict "
                             "(observation, achieved_goal, desired_goal)");
      const py::dict d = py::reinterpret_borrow<py::dict>(observation);
      for (const char* key : {"observation", "desired_goal"})
        if (!d.contains(key))
          throw py::value_error(name_ + ": the observation dict has no '" + key + "'");
      copy_part(d["observation"], "observation", obs_dim_, row.data());
      copy_part(d["desired_goal"], "desired_goal", goal_dim_, row.data() + obs_dim_);
    }
    py::array_t<float> action(action_dim_);
    act_(row.data(), action.mutable_data());
    return action;
  }

  const std::string& name() const { return name_; }

 private:
  void copy_part(py::handle value, const char* what, int dim, float* out) const {
    FloatArray a = real_array(value, what);
    if (a.ndim() != 1 || a.shape(0) != dim)
      throw py::value_error(name_ + ": " + what + ": expected shape (" + std::to_string(dim) +
                            ",), got " + shape_text(a));
    check_finite(a.data(), dim, what);
    std::memcpy(out, a.data(), static_cast<size_t>(dim) * sizeof(float));
  }

  std::string name_;
  sacher::envs::ControllerFn act_;
  int obs_dim_, goal_dim_, action_dim_;
};

// ---------------------------------------------------------------------------------------------
// One env.

class PyEnv {
 public:
  PyEnv(const std::string& name, const py::dict& options)
      : name_(name), env_(build_env(name, options, &resolved_)), spec_(env_->spec()) {}

  const sacher::envs::EnvSpec& spec() const { return spec_; }
  const std::string& name() const { return name_; }
  const std::string& resolved_yaml() const { return resolved_; }
  bool has_goal() const { return spec_.goal_dim > 0; }

  py::object reset(std::optional<uint64_t> seed, std::optional<std::vector<double>> task) {
    if (seed) env_->seed(*seed);
    const GoalObs& obs = task ? env_->reset(*task) : env_->reset();
    steps_ = 0;
    ended_ = false;
    return observation(obs);
  }

  // (name, what it does) of each reference controller, in the report's order.
  std::vector<std::pair<std::string, std::string>> reference_controllers() const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& c : env_->reference_controllers()) out.emplace_back(c.name, c.description);
    return out;
  }

  PyController reference_controller(const std::string& name, uint64_t seed) const {
    std::string names;
    for (const auto& c : env_->reference_controllers()) {
      if (c.name == name) return PyController(name, c.make(seed), spec_);
      names += (names.empty() ? "" : ", ") + c.name;
    }
    throw py::value_error(name_ + " env has no reference controller '" + name +
                          "' (it has: " + names + ")");
  }

  py::tuple step(py::handle action) {
    if (ended_)
      throw Error(name_ +
                  " env: step() after the episode ended (terminated or truncated); call "
                  "reset() first");
    if (steps_ < 0) throw Error(name_ + " env: step() before reset(); call reset() first");
    FloatArray a = real_array(action, "action");
    if (a.ndim() != 1 || a.shape(0) != spec_.action_dim)
      throw py::value_error("action: expected shape (" + std::to_string(spec_.action_dim) +
                            ",), got " + shape_text(a));
    check_finite(a.data(), spec_.action_dim, "action");
    const sacher::envs::StepResult& r = env_->step(a.data());
    ++steps_;
    ended_ = r.terminated || r.truncated;
    py::object obs = observation(r.obs);
    py::dict info;
    info["success"] = py::bool_(r.info.success);
    info["is_success"] = py::bool_(r.info.success);  // SB3's name (Monitor, HER's logger)
    info["collision"] = py::bool_(r.info.collision);
    info["distance"] = py::float_(r.info.distance);
    if (spec_.reward_reads_observation) info["reached_observation"] = obs["observation"];
    return py::make_tuple(std::move(obs), py::float_(r.reward), py::bool_(r.terminated),
                          py::bool_(r.truncated), std::move(info));
  }

  // Batched goal functions over [n, dim] float32 rows (n >= 1); next_obs may be None where the
  // env's reward reads only the goals.
  py::array_t<float> compute_reward(py::handle next_obs, py::handle achieved, py::handle goal) {
    Rows rows = goal_rows(next_obs, achieved, goal);
    py::array_t<float> out(rows.n);
    env_->compute_reward(rows.obs_ptr(), rows.achieved.data(), rows.goal.data(),
                         static_cast<int>(rows.n), out.mutable_data());
    return out;
  }
  py::array_t<bool> compute_terminated(py::handle next_obs, py::handle achieved, py::handle goal) {
    Rows rows = goal_rows(next_obs, achieved, goal);
    std::vector<uint8_t> flags(static_cast<size_t>(rows.n));
    env_->compute_terminated(rows.obs_ptr(), rows.achieved.data(), rows.goal.data(),
                             static_cast<int>(rows.n), flags.data());
    py::array_t<bool> out(rows.n);
    for (py::ssize_t i = 0; i < rows.n; ++i) out.mutable_data()[i] = flags[i] != 0;
    return out;
  }

  std::string rng_state() const { return env_->rng_state(); }
  void set_rng_state(const std::string& s) { env_->set_rng_state(s); }
  std::vector<double> sample_task(uint64_t seed) const {
    sacher::core::Rng rng(seed);
    return env_->sample_task(rng);
  }

  // Whether no controller can fly `task` without a collision (None where the env cannot tell):
  // the tasks that bound clean success.
  std::optional<bool> collision_forced(const std::vector<double>& task) const {
    return env_->collision_forced(task);
  }

 private:
  struct Rows {
    py::ssize_t n = 0;
    FloatArray obs, achieved, goal;
    std::vector<float> zeros;  // next_obs where the reward does not read it
    const float* obs_ptr() const { return obs ? obs.data() : zeros.data(); }
  };

  Rows goal_rows(py::handle next_obs, py::handle achieved, py::handle goal) const {
    if (!has_goal())
      throw Error(name_ + " env (" + spec_.id +
                  "): has no goal (goal_dim 0), so there is no compute_reward to relabel with");
    Rows rows;
    rows.achieved = real_array(achieved, "achieved_goal");
    rows.goal = real_array(goal, "desired_goal");
    const auto g = static_cast<py::ssize_t>(spec_.goal_dim);
    for (const FloatArray* a : {&rows.achieved, &rows.goal})
      if (a->ndim() != 2 || a->shape(1) != g)
        throw py::value_error(std::string(a == &rows.achieved ? "achieved_goal" : "desired_goal") +
                              ": expected shape (n, " + std::to_string(g) + "), got " +
                              shape_text(*a));
    rows.n = rows.achieved.shape(0);
    if (rows.goal.shape(0) != rows.n)
      throw py::value_error("desired_goal: " + std::to_string(rows.goal.shape(0)) +
                            " rows, achieved_goal has " + std::to_string(rows.n));
    if (next_obs.is_none()) {
      if (spec_.reward_reads_observation)
        throw py::value_error(
            name_ + " env: the reward reads the reached observation beyond the goals (" + spec_.id +
            "); pass the step's info, which carries it as 'reached_observation' (SB3: "
            "HerReplayBuffer(copy_info_dict=True))");
      rows.zeros.assign(static_cast<size_t>(rows.n * spec_.obs_dim), 0.0f);
    } else {
      rows.obs = real_array(next_obs, "reached_observation");
      if (rows.obs.ndim() != 2 || rows.obs.shape(0) != rows.n || rows.obs.shape(1) != spec_.obs_dim)
        throw py::value_error("reached_observation: expected shape (" + std::to_string(rows.n) +
                              ", " + std::to_string(spec_.obs_dim) + "), got " +
                              shape_text(rows.obs));
    }
    return rows;
  }

  py::object observation(const GoalObs& obs) const {
    if (!has_goal()) return copy_of(obs.observation);
    py::dict d;
    d["observation"] = copy_of(obs.observation);
    d["achieved_goal"] = copy_of(obs.achieved_goal);
    d["desired_goal"] = copy_of(obs.desired_goal);
    return std::move(d);
  }

  std::string name_;
  std::string resolved_;
  std::unique_ptr<GoalEnv> env_;
  sacher::envs::EnvSpec spec_;
  long steps_ = -1;  // -1: never reset
  bool ended_ = false;
};

// ---------------------------------------------------------------------------------------------
// n envs in one call.

class PyVectorEnv {
 public:
  PyVectorEnv(const std::string& name, int n, const py::dict& options, bool next_step_autoreset)
      : name_(name), next_step_(next_step_autoreset) {
    if (n < 1) throw py::value_error("VectorEnv: n must be >= 1, got " + std::to_string(n));
    for (int i = 0; i < n; ++i) envs_.push_back(build_env(name, options, nullptr));
    spec_ = envs_.front()->spec();
    const py::ssize_t rows = n, o = spec_.obs_dim, g = spec_.goal_dim;
    obs_ = py::array_t<float>({rows, o});
    final_obs_ = py::array_t<float>({rows, o});
    if (g > 0) {
      achieved_ = py::array_t<float>({rows, g});
      desired_ = py::array_t<float>({rows, g});
      final_achieved_ = py::array_t<float>({rows, g});
      final_desired_ = py::array_t<float>({rows, g});
    }
    reward_ = py::array_t<float>(rows);
    distance_ = py::array_t<float>(rows);
    for (auto* a : {&terminated_, &truncated_, &success_, &collision_, &ended_, &all_true_})
      *a = py::array_t<bool>(rows);
    std::memset(final_obs_.mutable_data(), 0, sizeof(float) * rows * o);
    if (g > 0) {
      std::memset(final_achieved_.mutable_data(), 0, sizeof(float) * rows * g);
      std::memset(final_desired_.mutable_data(), 0, sizeof(float) * rows * g);
    }
    for (py::ssize_t i = 0; i < rows; ++i) {
      all_true_.mutable_data()[i] = true;
      ended_.mutable_data()[i] = false;
    }
    all_true_.attr("setflags")(false);
  }

  int num_envs() const { return static_cast<int>(envs_.size()); }
  const sacher::envs::EnvSpec& spec() const { return spec_; }

  py::tuple reset(std::optional<uint64_t> seed,
                  std::optional<std::vector<std::vector<double>>> tasks) {
    if (tasks && tasks->size() != envs_.size())
      throw py::value_error("VectorEnv.reset: options['task'] holds " +
                            std::to_string(tasks->size()) + " tasks for " +
                            std::to_string(envs_.size()) + " envs");
    for (size_t i = 0; i < envs_.size(); ++i) {
      if (seed) envs_[i]->seed(*seed + i);  // Gymnasium's vector seeding: seed + i
      const GoalObs& obs = tasks ? envs_[i]->reset((*tasks)[i]) : envs_[i]->reset();
      write_obs(static_cast<int>(i), obs, rows_of(obs_, achieved_, desired_));
      ended_.mutable_data()[i] = false;
      reward_.mutable_data()[i] = 0.0f;
      terminated_.mutable_data()[i] = truncated_.mutable_data()[i] = false;
      success_.mutable_data()[i] = collision_.mutable_data()[i] = false;
      distance_.mutable_data()[i] = 0.0f;
    }
    started_ = true;
    return py::make_tuple(observation(), py::dict());
  }

  py::tuple step(py::handle actions) {
    if (!started_) throw Error("VectorEnv(" + name_ + "): step() before reset(); call reset()");
    FloatArray a = real_array(actions, "actions");
    const auto n = static_cast<py::ssize_t>(envs_.size());
    if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != spec_.action_dim)
      throw py::value_error("actions: expected shape (" + std::to_string(n) + ", " +
                            std::to_string(spec_.action_dim) + "), got " + shape_text(a));
    check_finite(a.data(), static_cast<int>(n * spec_.action_dim), "actions");
    const float* act = a.data();
    float* reward = reward_.mutable_data();
    float* distance = distance_.mutable_data();
    bool* terminated = terminated_.mutable_data();
    bool* truncated = truncated_.mutable_data();
    bool* success = success_.mutable_data();
    bool* collision = collision_.mutable_data();
    bool* ended = ended_.mutable_data();
    const Rows current = rows_of(obs_, achieved_, desired_);
    const Rows final_rows = rows_of(final_obs_, final_achieved_, final_desired_);
    std::string failure;
    {
      py::gil_scoped_release release;
      try {
        for (py::ssize_t i = 0; i < n; ++i) {
          GoalEnv& env = *envs_[i];
          const int row = static_cast<int>(i);
          if (next_step_ && ended[i]) {
            // Gymnasium 1.x: the step after an episode's last resets that env, action ignored.
            write_obs(row, env.reset(), current);
            reward[i] = 0.0f;
            terminated[i] = truncated[i] = success[i] = collision[i] = false;
            distance[i] = 0.0f;
            ended[i] = false;
            continue;
          }
          const sacher::envs::StepResult& r = env.step(act + i * spec_.action_dim);
          reward[i] = r.reward;
          terminated[i] = r.terminated;
          truncated[i] = r.truncated;
          success[i] = r.info.success;
          collision[i] = r.info.collision;
          distance[i] = static_cast<float>(r.info.distance);
          ended[i] = r.terminated || r.truncated;
          if (!ended[i] || next_step_) {
            write_obs(row, r.obs, current);
          } else {
            // Gymnasium 0.29: the episode's last observation goes to final_observation and the
            // env resets in the same step.
            write_obs(row, r.obs, final_rows);
            write_obs(row, env.reset(), current);
          }
        }
      } catch (const std::exception& e) {
        failure = e.what();
      }
    }
    if (!failure.empty()) throw Error(failure);
    py::dict info;
    info["success"] = success_;
    info["_success"] = all_true_;
    info["is_success"] = success_;
    info["_is_success"] = all_true_;
    info["collision"] = collision_;
    info["_collision"] = all_true_;
    info["distance"] = distance_;
    info["_distance"] = all_true_;
    if (!next_step_) {
      info["final_observation"] = final_observation();
      info["_final_observation"] = ended_;
    }
    return py::make_tuple(observation(), reward_, terminated_, truncated_, std::move(info));
  }

 private:
  // Raw pointers into the numpy buffers, taken once with the GIL held (the step writes them
  // with the GIL released).
  struct Rows {
    float* obs = nullptr;
    float* achieved = nullptr;
    float* desired = nullptr;
  };
  static Rows rows_of(py::array_t<float>& o, py::array_t<float>& ag, py::array_t<float>& dg) {
    Rows r;
    r.obs = o.mutable_data();
    if (ag) r.achieved = ag.mutable_data();
    if (dg) r.desired = dg.mutable_data();
    return r;
  }
  void write_obs(int i, const GoalObs& obs, const Rows& rows) const {
    std::memcpy(rows.obs + static_cast<size_t>(i) * spec_.obs_dim, obs.observation.data(),
                sizeof(float) * spec_.obs_dim);
    if (spec_.goal_dim > 0) {
      const size_t at = static_cast<size_t>(i) * spec_.goal_dim;
      std::memcpy(rows.achieved + at, obs.achieved_goal.data(), sizeof(float) * spec_.goal_dim);
      std::memcpy(rows.desired + at, obs.desired_goal.data(), sizeof(float) * spec_.goal_dim);
    }
  }
  // The buffers as Gymnasium's observation: the array, or a goal env's dict of three.
  py::object as_observation(const py::array_t<float>& o, const py::array_t<float>& ag,
                            const py::array_t<float>& dg) const {
    if (spec_.goal_dim == 0) return o;
    py::dict d;
    d["observation"] = o;
    d["achieved_goal"] = ag;
    d["desired_goal"] = dg;
    return std::move(d);
  }
  py::object observation() const { return as_observation(obs_, achieved_, desired_); }
  py::object final_observation() const {
    return as_observation(final_obs_, final_achieved_, final_desired_);
  }

  std::string name_;
  bool next_step_ = false;
  bool started_ = false;
  std::vector<std::unique_ptr<GoalEnv>> envs_;
  sacher::envs::EnvSpec spec_;
  py::array_t<float> obs_, achieved_, desired_, final_obs_, final_achieved_, final_desired_;
  py::array_t<float> reward_, distance_;
  py::array_t<bool> terminated_, truncated_, success_, collision_, ended_, all_true_;
};

// Seconds to take `steps` steps of one env in C++ alone, cycling through the rows of `actions`
// [k, action_dim] and resetting where an episode ends: the baseline of the binding's overhead
// in bench/bench_python.py.
double time_cpp_steps(const std::string& name, const py::dict& options, long steps, uint64_t seed,
                      py::handle actions) {
  auto env = build_env(name, options, nullptr);
  FloatArray a = real_array(actions, "actions");
  const int dim = env->spec().action_dim;
  if (a.ndim() != 2 || a.shape(1) != dim || a.shape(0) < 1)
    throw py::value_error("actions: expected shape (k, " + std::to_string(dim) + ")");
  const float* rows = a.data();
  const long k = static_cast<long>(a.shape(0));
  py::gil_scoped_release release;
  env->seed(seed);
  env->reset();
  const auto start = std::chrono::steady_clock::now();
  for (long t = 0; t < steps; ++t) {
    const auto& r = env->step(rows + (t % k) * dim);
    if (r.terminated || r.truncated) env->reset();
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

PYBIND11_MODULE(_sacher, m) {
  m.doc() = "sacher's goal environments (C++), for sacher.make and sacher.VectorEnv";
  py::register_exception<Error>(m, "Error", PyExc_ValueError);

  m.def("env_names", &sacher::envs::env_names, "the names of the env registry, in its order");
  m.def(
      "env_descriptions",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& e : sacher::envs::env_registry()) out.emplace_back(e.name, e.description);
        return out;
      },
      "(name, one line on what it is) for every registered env");
  m.def("time_cpp_steps", &time_cpp_steps, py::arg("name"), py::arg("options"), py::arg("steps"),
        py::arg("seed"), py::arg("actions"),
        "seconds for `steps` C++ steps of one env (the benchmark's baseline)");
  m.def("env_keys", &env_keys, py::arg("name"), "the options (YAML keys) env `name` reads");

  py::class_<PyEnv>(m, "Env")
      .def(py::init<const std::string&, const py::dict&>(), py::arg("name"), py::arg("options"))
      .def_property_readonly("name", &PyEnv::name)
      .def_property_readonly("id", [](const PyEnv& e) { return e.spec().id; })
      .def_property_readonly("obs_dim", [](const PyEnv& e) { return e.spec().obs_dim; })
      .def_property_readonly("goal_dim", [](const PyEnv& e) { return e.spec().goal_dim; })
      .def_property_readonly("action_dim", [](const PyEnv& e) { return e.spec().action_dim; })
      .def_property_readonly("max_steps", [](const PyEnv& e) { return e.spec().max_steps; })
      .def_property_readonly("action_scale", [](const PyEnv& e) { return e.spec().action_scale; })
      .def_property_readonly("headline",
                             [](const PyEnv& e) {
                               return std::string(sacher::envs::headline_name(e.spec().headline));
                             })
      .def_property_readonly("reward_reads_observation",
                             [](const PyEnv& e) { return e.spec().reward_reads_observation; })
      .def_property_readonly("resolved_yaml", &PyEnv::resolved_yaml)
      .def("reset", &PyEnv::reset, py::arg("seed") = py::none(), py::arg("task") = py::none())
      .def("step", &PyEnv::step, py::arg("action"))
      .def("compute_reward", &PyEnv::compute_reward, py::arg("reached_observation"),
           py::arg("achieved_goal"), py::arg("desired_goal"))
      .def("compute_terminated", &PyEnv::compute_terminated, py::arg("reached_observation"),
           py::arg("achieved_goal"), py::arg("desired_goal"))
      .def("sample_task", &PyEnv::sample_task, py::arg("seed"))
      .def("collision_forced", &PyEnv::collision_forced, py::arg("task"))
      .def("reference_controllers", &PyEnv::reference_controllers)
      .def("reference_controller", &PyEnv::reference_controller, py::arg("name"),
           py::arg("seed") = 0)
      .def("rng_state", &PyEnv::rng_state)
      .def("set_rng_state", &PyEnv::set_rng_state, py::arg("state"));

  py::class_<PyController>(m, "ReferenceController")
      .def_property_readonly("name", &PyController::name)
      .def("__call__", &PyController::act, py::arg("observation"));

  py::class_<PyVectorEnv>(m, "VectorEnv")
      .def(py::init<const std::string&, int, const py::dict&, bool>(), py::arg("name"),
           py::arg("n"), py::arg("options"), py::arg("next_step_autoreset"))
      .def_property_readonly("num_envs", &PyVectorEnv::num_envs)
      .def_property_readonly("obs_dim", [](const PyVectorEnv& e) { return e.spec().obs_dim; })
      .def_property_readonly("goal_dim", [](const PyVectorEnv& e) { return e.spec().goal_dim; })
      .def_property_readonly("action_dim", [](const PyVectorEnv& e) { return e.spec().action_dim; })
      .def_property_readonly("max_steps", [](const PyVectorEnv& e) { return e.spec().max_steps; })
      .def("reset", &PyVectorEnv::reset, py::arg("seed") = py::none(),
           py::arg("tasks") = py::none())
      .def("step", &PyVectorEnv::step, py::arg("actions"));
}
