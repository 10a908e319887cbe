// sacher_bench: every figure of design/performance.md in one single-threaded run, printed as a
// table and written as JSON (bench/README.md explains each figure and how it is measured).
//
//   build/bench/sacher_bench [--quick] [--json bench_results.json]
//
// Figures are medians over repeats. Ratios to the machine's ceiling pair each update
// measurement with a GEMM measurement taken just before it, so that load from other processes
// on a shared machine affects both alike.
#include <ATen/Parallel.h>
#include <dlfcn.h>
#include <spdlog/sinks/null_sink.h>
#include <time.h>
#include <torch/torch.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "autograd_learners.h"  // the autograd oracle, from tests/agents
#include "sacher/agents/agent.h"
#include "sacher/control/reference.h"
#include "sacher/control/tracking.h"
#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/core/files.h"
#include "sacher/core/replay_storage.h"
#include "sacher/core/rng.h"
#include "sacher/core/samplers.h"
#include "sacher/core/tensorboard.h"
#include "sacher/envs/uav_env.h"
#include "sacher/experiments/experiment_config.h"
#include "sacher/experiments/trainer.h"

namespace sacher::bench {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  SACHER_DEMAND(!v.empty(), "median of nothing");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// ---------------------------------------------------------------------------------------------
// Results: an ordered list of figures, printed as a table and written as JSON.

struct Figure {
  std::string section, key;
  double value = 0;
  std::string text;  // set for text figures (then value is unused)
  std::string unit, note;
};

class Results {
 public:
  void number(const std::string& section, const std::string& key, double value,
              const std::string& unit, const std::string& note = "") {
    figures_.push_back({section, key, value, "", unit, note});
    print(figures_.back());
  }
  void text(const std::string& section, const std::string& key, const std::string& value,
            const std::string& note = "") {
    figures_.push_back({section, key, 0, value, "", note});
    print(figures_.back());
  }
  double get(const std::string& section, const std::string& key) const {
    for (const auto& f : figures_)
      if (f.section == section && f.key == key) return f.value;
    SACHER_DEMAND(false, "no figure " << section << "." << key);
  }
  void write_json(const std::string& path) const {
    // Sections in the order they first appear, each with all its figures.
    std::vector<std::string> sections;
    for (const Figure& f : figures_)
      if (std::find(sections.begin(), sections.end(), f.section) == sections.end())
        sections.push_back(f.section);
    std::vector<const Figure*> ordered;
    for (const std::string& section : sections)
      for (const Figure& f : figures_)
        if (f.section == section) ordered.push_back(&f);
    std::ostringstream out;
    out << "{\n";
    std::string section;
    for (const Figure* figure : ordered) {
      const Figure& f = *figure;
      if (f.section != section) {
        if (!section.empty()) out << "\n  },\n";
        section = f.section;
        out << "  " << quote(section) << ": {\n";
      } else {
        out << ",\n";
      }
      out << "    " << quote(f.key) << ": ";
      if (!f.text.empty()) {
        if (f.note.empty()) {
          out << quote(f.text);
        } else {
          out << "{\"value\": " << quote(f.text) << ", \"note\": " << quote(f.note) << "}";
        }
      } else if (f.unit.empty() && f.note.empty()) {
        out << number_text(f.value);
      } else {
        out << "{\"value\": " << number_text(f.value) << ", \"unit\": " << quote(f.unit);
        if (!f.note.empty()) out << ", \"note\": " << quote(f.note);
        out << "}";
      }
    }
    if (!section.empty()) out << "\n  }\n";
    out << "}\n";
    core::write_file_atomic(path, out.str());
  }

 private:
  static std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') {
        out += '\\';
        out += c;
      } else if (c == '\n') {
        out += "\\n";
      } else {
        out += c;
      }
    }
    return out + "\"";
  }
  static std::string number_text(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
  }
  void print(const Figure& f) {
    if (f.section != printed_section_) {
      std::printf("\n[%s]\n", f.section.c_str());
      printed_section_ = f.section;
    }
    std::string value = f.text;
    if (value.empty()) {
      char buf[64];
      const double a = std::abs(f.value);
      std::snprintf(buf, sizeof buf, a >= 1e6 ? "%.4g" : (a >= 100 ? "%.1f" : "%.3g"), f.value);
      value = buf;
    }
    std::printf("  %-38s %14s %-12s %s\n", f.key.c_str(), value.c_str(), f.unit.c_str(),
                f.note.c_str());
    std::fflush(stdout);
  }

  std::vector<Figure> figures_;
  std::string printed_section_;
};

// ---------------------------------------------------------------------------------------------
// The machine

std::string env_or_unset(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "unset";
}

std::string openblas_core() {
  using CoreName = char* (*)();
  auto f = reinterpret_cast<CoreName>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  return f ? f() : "not OpenBLAS";
}

int openblas_threads() {
  using Get = int (*)();
  auto f = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  return f ? f() : 0;
}

void set_openblas_threads(int threads) {
  using Set = void (*)(int);
  if (auto f = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(threads);
}

// One BLAS thread too: OpenBLAS's own pool (one thread per core by default) would otherwise
// split large products and spin between them.
void single_threaded() {
  at::set_num_threads(1);
  set_openblas_threads(1);
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

// ---------------------------------------------------------------------------------------------
// GEMM rate and FLOP counts

/// GFLOP/s of 256x256x256 float products (torch::mm into a preallocated output) over about
/// `seconds`.
double gemm_rate(double seconds) {
  static const torch::Tensor a = torch::randn({256, 256}), b = torch::randn({256, 256});
  static torch::Tensor c = torch::empty({256, 256});
  at::mm_out(c, a, b);
  int64_t n = 0;
  const auto t0 = Clock::now();
  double dt = 0;
  do {
    for (int i = 0; i < 10; ++i) at::mm_out(c, a, b);
    n += 10;
    dt = seconds_since(t0);
  } while (dt < seconds);
  return 2.0 * 256 * 256 * 256 * n / dt / 1e9;
}

/// FLOP of one forward pass of an MLP in -> hidden -> out over `batch` rows: 2 B sum in_l out_l.
double mlp_flop(int64_t in, const std::vector<int>& hidden, int64_t out, int64_t batch) {
  double macs = 0;
  int64_t prev = in;
  for (int h : hidden) {
    macs += static_cast<double>(prev) * h;
    prev = h;
  }
  macs += static_cast<double>(prev) * out;
  return 2.0 * batch * macs;
}

/// FLOP per update counted from the layer sizes, a backward pass costing 2 forward passes (1
/// for an input-only backward). F_pi: SAC actor (two heads, 2A outputs) or deterministic actor
/// (A outputs); F_Q: a critic on [s, a].
///  SAC  = critic target (F_pi + 2 F_Q) + critics (2 x 3 F_Q) + actor step (F_pi + 2 F_Q + 2 F_Q
///         input-only backward + 2 F_pi) = 4 F_pi + 12 F_Q (~16 F);
///  DDPG = target (F_pi + F_Q) + critic 3 F_Q + actor (F_pi + F_Q + F_Q + 2 F_pi) = 4 F_pi + 6 F_Q;
///  TD3  = target (F_pi + 2 F_Q) + critics 6 F_Q + actor every 2nd update (3 F_pi + 2 F_Q) / 2
///       = 2.5 F_pi + 9 F_Q on average.
struct FlopCounts {
  double f_sac_actor, f_det_actor, f_critic, sac, ddpg, td3;
};
FlopCounts flop_counts(const agents::AgentDims& dims, const agents::AgentConfig& c) {
  const int64_t d = dims.obs_dim + dims.goal_dim, a = dims.action_dim, b = c.batch_size;
  FlopCounts f;
  f.f_sac_actor = mlp_flop(d, c.hidden, 2 * a, b);
  f.f_det_actor = mlp_flop(d, c.hidden, a, b);
  f.f_critic = mlp_flop(d + a, c.hidden, 1, b);
  f.sac = 4 * f.f_sac_actor + 12 * f.f_critic;
  f.ddpg = 4 * f.f_det_actor + 6 * f.f_critic;
  f.td3 = (1 + 1.5) * f.f_det_actor + (8 + 1) * f.f_critic;
  return f;
}

// ---------------------------------------------------------------------------------------------
// Replay data from the UAV environment

/// One random-action episode of `env` into `episode`.
void random_episode(envs::GoalEnv& env, core::Rng& rng, core::EpisodeData& episode) {
  const envs::EnvSpec& spec = env.spec();
  const core::ReplayDims dims{spec.obs_dim, spec.goal_dim, spec.action_dim};
  episode.clear();
  envs::GoalObs obs = env.reset();
  std::vector<float> action(spec.action_dim);
  for (;;) {
    for (float& a : action) a = static_cast<float>(core::uniform(rng, -1.0, 1.0));
    const envs::StepResult& r = env.step(action.data());
    episode.add_step(dims, obs.observation.data(), action.data(), r.reward,
                     r.obs.observation.data(), r.obs.achieved_goal.data(),
                     r.obs.desired_goal.data(), r.terminated, r.truncated);
    if (r.terminated || r.truncated) break;
    obs = r.obs;
  }
}

/// Replay storages filled to capacity from random-action UAV episodes: plain episodes, and
/// the same episodes expanded with k relabelled copies (Algorithm 1).
struct ReplayData {
  envs::UavEnv env;
  core::ReplayDims dims;
  core::HerConfig her;
  std::unique_ptr<core::ReplayStorage> plain, expanded;
  std::unique_ptr<core::HerRelabeller> relabeller;
  core::Rng rng{core::make_rng(1, "bench-replay")};
  int64_t episodes = 0;

  explicit ReplayData(int64_t capacity) {
    env.seed(7);
    const envs::EnvSpec& spec = env.spec();
    dims = {spec.obs_dim, spec.goal_dim, spec.action_dim};
    plain = std::make_unique<core::ReplayStorage>(dims, capacity);
    expanded = std::make_unique<core::ReplayStorage>(dims, capacity);
    relabeller = std::make_unique<core::HerRelabeller>(dims, her, envs::goal_functions(env));
    core::EpisodeData episode, copies;
    while (plain->transitions_added() < capacity || expanded->transitions_added() < capacity) {
      random_episode(env, rng, episode);
      ++episodes;
      if (plain->transitions_added() < capacity) plain->add_episode(episode);
      if (expanded->transitions_added() < capacity) {
        relabeller->expand_episode(episode, rng, copies);
        expanded->add_episode(copies);
      }
    }
  }
};

// ---------------------------------------------------------------------------------------------
// Measurements

struct UpdateFigures {
  double updates_per_s, fraction, gemm;
};

/// Updates per second of `agent` cycling through `batches`, each of `repeats` samples paired
/// with a GEMM measurement just before it.
UpdateFigures measure_updates(agents::Agent& agent, const std::vector<core::Batch>& batches,
                              int repeats, int per_repeat, double flop) {
  for (int i = 0; i < 5; ++i) agent.update(batches[i % batches.size()]);
  std::vector<double> rates, fractions, gemms;
  for (int r = 0; r < repeats; ++r) {
    const double gemm = gemm_rate(0.1);
    const auto t0 = Clock::now();
    for (int i = 0; i < per_repeat; ++i) agent.update(batches[i % batches.size()]);
    const double rate = per_repeat / seconds_since(t0);
    rates.push_back(rate);
    gemms.push_back(gemm);
    fractions.push_back(rate * flop / (gemm * 1e9));
  }
  return {median(rates), median(fractions), median(gemms)};
}

/// Batches per second drawn by `sampler` from `storage`, median of `repeats`.
double measure_sampling(core::Sampler& sampler, const core::ReplayStorage& storage, int batch_size,
                        int repeats, int per_repeat) {
  core::Rng rng = core::make_rng(3, "bench-sampling");
  core::Batch batch;
  for (int i = 0; i < 20; ++i) sampler.sample(storage, batch_size, rng, batch);
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < per_repeat; ++i) sampler.sample(storage, batch_size, rng, batch);
    rates.push_back(per_repeat / seconds_since(t0));
  }
  return median(rates);
}

/// Seconds to expand one 200-step episode with k copies and store it (HER stored variant).
double measure_expansion(ReplayData& data, int repeats, int per_repeat) {
  core::EpisodeData episode, copies;
  std::vector<core::EpisodeData> episodes(per_repeat);
  for (auto& e : episodes) random_episode(data.env, data.rng, e);
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    for (const auto& e : episodes) {
      data.relabeller->expand_episode(e, data.rng, copies);
      data.expanded->add_episode(copies);
    }
    times.push_back(seconds_since(t0) / per_repeat);
  }
  return median(times);
}

/// UAV environment steps per second with random actions (resets included).
double measure_env(int repeats, int64_t per_repeat) {
  envs::UavEnv env;
  env.seed(11);
  env.reset();
  core::Rng rng = core::make_rng(5, "bench-env");
  std::vector<float> actions(4096);
  for (float& a : actions) a = static_cast<float>(core::uniform(rng, -1.0, 1.0));
  std::vector<double> rates;
  double sink = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    for (int64_t i = 0; i < per_repeat; ++i) {
      const envs::StepResult& s = env.step(&actions[i & 4095]);
      sink += s.reward;
      if (s.terminated || s.truncated) env.reset();
    }
    rates.push_back(per_repeat / seconds_since(t0));
  }
  if (sink == 42.0) std::printf(" ");  // keeps the loop's work observable
  return median(rates);
}

/// Single-observation act() calls per second.
double measure_act(agents::Agent& agent, const core::Batch& batch, bool deterministic, int repeats,
                   int per_repeat) {
  const int d = batch.obs_dim + batch.goal_dim;
  std::vector<float> action(batch.action_dim);
  for (int i = 0; i < 100; ++i)
    agent.act(&batch.obs_goal[(i % batch.size) * d], 1, deterministic, action.data());
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < per_repeat; ++i)
      agent.act(&batch.obs_goal[(i % batch.size) * d], 1, deterministic, action.data());
    rates.push_back(per_repeat / seconds_since(t0));
  }
  return median(rates);
}

/// The S-turn planner path (eq. 7 with tau = 0.3 cos(2 pi t / 8), 200 steps of 0.1 s).
std::vector<control::PathSample> s_turn_path() {
  const double pi = 3.14159265358979323846;
  const envs::UavConfig config;
  std::vector<control::PathSample> path;
  envs::UavState s{0.0, 0.0, 10.0, 0.0, 0.0};
  for (int k = 0; k <= 200; ++k) {
    const double t = k * config.dt;
    path.push_back({t, s.x, s.y, s.z, s.psi});
    s = envs::uav_kinematics_step(config, s, 0.3 * std::cos(2.0 * pi * t / 8.0));
  }
  return path;
}

struct TrainingFigures {
  double env_steps_per_s = 0, updates_per_env_step = 0;
  int64_t env_steps = 0, updates = 0;
  int first_epoch = 0, last_epoch = 0;
};

/// Trains one trial with the real Trainer on the UAV env and measures the epochs after
/// learning has started (from progress.csv: env_steps and wall_time_s per epoch).
TrainingFigures measure_training(const std::string& preset, const std::string& schedule, int epochs,
                                 int episodes, const fs::path& dir) {
  const int warmup = 200 * episodes;  // the first epoch acts at random and does not learn
  std::ostringstream yaml;
  yaml << "name: bench\nenv:\n  name: uav\nalgorithms:\n  - name: " << preset << "\nseeds: [0]\n"
       << "train:\n  epochs: " << epochs << "\n  episodes_per_epoch: " << episodes
       << "\n  schedule: " << schedule << "\n  updates_per_step: 1\n  updates_per_episode: 50\n"
       << "  random_steps: " << warmup << "\n  learning_starts: " << warmup
       << "\n  checkpoint_every: " << epochs << "\n  threads: 1\n"
       << "evaluation:\n  episodes: 1\n";
  const experiments::ExperimentConfig experiment =
      experiments::parse_experiment(yaml.str(), "sacher_bench (training)");
  const std::vector<experiments::TrialSpec> trials = experiment.trials();
  const fs::path trial_dir = dir / (preset + "_" + schedule);
  fs::remove_all(trial_dir);
  auto logger =
      std::make_shared<spdlog::logger>("bench", std::make_shared<spdlog::sinks::null_sink_mt>());
  {
    experiments::Trainer trainer(experiment, trials.at(0), trial_dir.string(), logger);
    trainer.run();
  }
  const core::CsvTable progress = core::read_csv((trial_dir / "progress.csv").string());
  const size_t steps = progress.column("env_steps"), wall = progress.column("wall_time_s");
  const size_t updates = progress.column("updates"), epoch = progress.column("epoch");
  // The window starts at the end of the first epoch that learned: every later step learns.
  size_t first = progress.rows.size();
  for (size_t i = 0; i < progress.rows.size(); ++i)
    if (progress.rows[i][updates] > 0) {
      first = i;
      break;
    }
  SACHER_CHECK(first + 1 < progress.rows.size(),
               "training benchmark: too few learning epochs (raise --epochs)");
  const auto& a = progress.rows[first];
  const auto& b = progress.rows.back();
  TrainingFigures f;
  f.env_steps = static_cast<int64_t>(b[steps] - a[steps]);
  f.updates = static_cast<int64_t>(b[updates] - a[updates]);
  // The median over the measured epochs of each epoch's env steps / wall time.
  std::vector<double> rates;
  for (size_t i = first + 1; i < progress.rows.size(); ++i) {
    const auto& r0 = progress.rows[i - 1];
    const auto& r1 = progress.rows[i];
    rates.push_back((r1[steps] - r0[steps]) / (r1[wall] - r0[wall]));
  }
  f.env_steps_per_s = median(rates);
  f.updates_per_env_step = static_cast<double>(f.updates) / f.env_steps;
  f.first_epoch = static_cast<int>(a[epoch]) + 1;
  f.last_epoch = static_cast<int>(b[epoch]);
  fs::remove_all(trial_dir);
  return f;
}

// ---------------------------------------------------------------------------------------------
// Parallel trials: the same fixed work in one process, then in two at once.

agents::AgentConfig table1(const std::string& algorithm) {
  return agents::default_agent_config(algorithm);
}

std::vector<core::Batch> fake_batches(const ReplayData& data, int count, int batch_size) {
  core::UniformSampler sampler;
  core::Rng rng = core::make_rng(2, "bench-batches");
  std::vector<core::Batch> out(count);
  for (auto& b : out) sampler.sample(*data.plain, batch_size, rng, b);
  return out;
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/// The work of one parallel trial: `updates` SAC updates (Table 1) on synthetic batches;
/// prints "work_s <seconds>".
int parallel_worker(int updates) {
  single_threaded();
  const agents::AgentDims dims{5, 2, 1};
  auto agent = agents::make_agent(table1("sac"), dims, 1);
  core::Rng rng = core::make_rng(9, "bench-worker");
  core::Batch batch;
  batch.resize(256, dims.obs_dim, dims.goal_dim, dims.action_dim);
  for (auto* v : {&batch.obs_goal, &batch.next_obs_goal, &batch.action, &batch.reward})
    for (float& x : *v) x = static_cast<float>(core::uniform(rng, -1.0, 1.0));
  for (int i = 0; i < 5; ++i) agent->update(batch);
  const double cpu0 = process_cpu_seconds();
  const auto t0 = Clock::now();
  for (int i = 0; i < updates; ++i) agent->update(batch);
  std::printf("work_s %.6f cpu_s %.6f\n", seconds_since(t0), process_cpu_seconds() - cpu0);
  return 0;
}

struct WorkerTime {
  double wall, cpu;
};

/// Runs `count` workers at once; returns each one's work time (wall clock and CPU).
std::vector<WorkerTime> run_workers(int count, int updates) {
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  const std::string command = "'" + exe + "' --parallel-worker " + std::to_string(updates);
  std::vector<FILE*> pipes;
  for (int i = 0; i < count; ++i) {
    FILE* p = popen(command.c_str(), "r");
    SACHER_CHECK(p, "cannot start " << command);
    pipes.push_back(p);
  }
  std::vector<WorkerTime> times;
  for (FILE* p : pipes) {
    char line[128] = {0};
    WorkerTime t{NAN, NAN};
    while (std::fgets(line, sizeof line, p))
      if (std::sscanf(line, "work_s %lf cpu_s %lf", &t.wall, &t.cpu) == 2) break;
    const int status = pclose(p);
    SACHER_CHECK(status == 0 && std::isfinite(t.wall),
                 "parallel worker failed (" << command << ")");
    times.push_back(t);
  }
  return times;
}

// ---------------------------------------------------------------------------------------------

struct Options {
  bool quick = false;
  std::string json = "bench_results.json";
  bool skip_training = false;
};

int run(const Options& o) {
  const int default_openblas_threads = openblas_threads();
  single_threaded();
  torch::manual_seed(0);
  Results res;
  const int repeats = o.quick ? 3 : 7;
  std::printf("sacher_bench: %s run, single-threaded; medians of %d repeats\n",
              o.quick ? "quick" : "full", repeats);

  res.text("machine", "cpu", cpu_model());
  res.text("machine", "OPENBLAS_CORETYPE", env_or_unset("OPENBLAS_CORETYPE"));
  res.text("machine", "OPENBLAS_L2_SIZE", env_or_unset("OPENBLAS_L2_SIZE"));
  res.text("machine", "openblas_core", openblas_core(), "the kernels OpenBLAS runs");
  res.number("machine", "openblas_threads", openblas_threads(), "threads",
             "OpenBLAS default here: " + std::to_string(default_openblas_threads));
  res.number("machine", "torch_threads", at::get_num_threads(), "threads");
  res.text("machine", "load_average_start", load_average(), "1, 5, 15 min (shared machine)");
  res.text("machine", "mode", o.quick ? "quick" : "full");

  // Ceiling.
  std::vector<double> gemms;
  for (int r = 0; r < repeats; ++r) gemms.push_back(gemm_rate(0.2));
  const double gemm = median(gemms);
  res.number("ceiling", "gemm_256_gflops", gemm, "GFLOP/s", "torch::mm 256x256x256 float");

  // FLOP per update at Table 1 sizes on the UAV dims.
  const agents::AgentDims dims{5, 2, 1};
  const agents::AgentConfig sac_config = table1("sac");
  const FlopCounts flop = flop_counts(dims, sac_config);
  res.number("flop", "F_critic", flop.f_critic / 1e6, "MFLOP", "one 2x256 critic forward, B 256");
  res.number("flop", "F_sac_actor", flop.f_sac_actor / 1e6, "MFLOP", "SAC actor forward");
  res.number("flop", "sac_per_update", flop.sac / 1e9, "GFLOP", "4 F_pi + 12 F_Q (~16 F)");
  res.number("flop", "ddpg_per_update", flop.ddpg / 1e9, "GFLOP", "4 F_mu + 6 F_Q (~10 F)");
  res.number("flop", "td3_per_update", flop.td3 / 1e9, "GFLOP", "2.5 F_mu + 9 F_Q (~11.5 F)");
  res.number("flop", "sac_ceiling_updates_per_s", gemm * 1e9 / flop.sac, "updates/s",
             "GEMM rate / SAC FLOP");

  // Replay data.
  const int64_t capacity = o.quick ? 200000 : 1000000;
  const auto fill_start = Clock::now();
  ReplayData data(capacity);
  res.number("replay", "storage_capacity", static_cast<double>(capacity), "rows",
             "filled from random-action UAV episodes");
  res.number("replay", "fill_time", seconds_since(fill_start), "s",
             std::to_string(data.episodes) + " episodes, plain and HER-expanded (k=4)");
  const std::vector<core::Batch> batches = fake_batches(data, 16, sac_config.batch_size);

  // Updates.
  const int per_repeat = o.quick ? 20 : 50;
  struct Case {
    std::string key, algorithm;
    double flop;
  };
  // Keys keep their names of the runs before the autograd updates moved to tests/ as oracles.
  const std::vector<Case> cases = {{"sac_fast", "sac", flop.sac},
                                   {"ddpg_fast", "ddpg", flop.ddpg},
                                   {"td3_fast", "td3", flop.td3}};
  std::map<std::string, UpdateFigures> updates;
  for (const Case& c : cases) {
    auto agent = agents::make_agent(table1(c.algorithm), dims, 1);
    const UpdateFigures u = measure_updates(*agent, batches, repeats, per_repeat, c.flop);
    updates[c.key] = u;
    res.number("updates", c.key + "_updates_per_s", u.updates_per_s, "updates/s",
               c.key == "sac_fast" ? "SAC = SACHER's update" : "");
    res.number(
        "updates", c.key + "_fraction_of_ceiling", u.fraction, "",
        "GEMM " + std::to_string(static_cast<int>(std::lround(u.gemm))) + " GFLOP/s alongside");
  }
  const double sac_ups = updates["sac_fast"].updates_per_s;
  {
    // The autograd learner (tests/agents/autograd_learners.cpp) on the same batches: what the
    // explicit-gradient update buys.
    auto oracle = agents::testing::make_reference_agent(sac_config, dims, 1);
    const UpdateFigures u = measure_updates(*oracle, batches, repeats, per_repeat, flop.sac);
    res.number("updates", "sac_autograd_updates_per_s", u.updates_per_s, "updates/s",
               "the autograd oracle");
    res.number("updates", "sac_autograd_fraction_of_ceiling", u.fraction, "");
    res.number("updates", "sac_speedup_over_autograd", sac_ups / u.updates_per_s, "x");
  }
  if (default_openblas_threads > 1) {
    // What a process gets that leaves OpenBLAS at its default thread count.
    set_openblas_threads(default_openblas_threads);
    auto agent = agents::make_agent(sac_config, dims, 1);
    const UpdateFigures u = measure_updates(*agent, batches, repeats, per_repeat, flop.sac);
    set_openblas_threads(1);
    res.number("updates", "sac_fast_updates_per_s_openblas_default_threads", u.updates_per_s,
               "updates/s",
               "OpenBLAS with " + std::to_string(default_openblas_threads) + " threads");
    res.number("updates", "sac_fast_fraction_openblas_default_threads", u.fraction, "");
  }

  // Sampling.
  {
    const int n = o.quick ? 500 : 2000;
    core::UniformSampler uniform;
    core::HerSampler her(data.her, envs::goal_functions(data.env));
    const double uniform_rate = measure_sampling(uniform, *data.plain, 256, repeats, n);
    const double her_rate = measure_sampling(her, *data.plain, 256, repeats, n);
    const double stored_rate = measure_sampling(uniform, *data.expanded, 256, repeats, n);
    const double expand_s = measure_expansion(data, repeats, o.quick ? 20 : 50);
    res.number("sampling", "uniform_batches_per_s", uniform_rate, "batches/s",
               "B 256, plain storage");
    res.number("sampling", "uniform_share_of_update", sac_ups / uniform_rate, "",
               "sample time / update time");
    res.number("sampling", "her_sampled_batches_per_s", her_rate, "batches/s",
               "episode strategy, k=4, relabel when sampled");
    res.number("sampling", "her_sampled_share_of_update", sac_ups / her_rate, "");
    res.number("sampling", "her_stored_batches_per_s", stored_rate, "batches/s",
               "Algorithm 1: uniform over stored copies");
    res.number("sampling", "her_stored_expand_per_episode", expand_s * 1e6, "us",
               "expand 200 steps x 4 copies and store");
    const double stored_share = sac_ups * (1.0 / stored_rate + expand_s / 50.0);
    res.number("sampling", "her_stored_share_of_update", stored_share, "",
               "incl. expansion over 50 updates per episode");
  }

  // Environment and acting.
  {
    const double env_rate = measure_env(repeats, o.quick ? 500000 : 2000000);
    res.number("env", "uav_steps_per_s", env_rate, "steps/s", "random actions, resets included");
    res.number("env", "uav_step_share_of_update", sac_ups / env_rate, "",
               "at 1 update per env step");
    const int n = o.quick ? 2000 : 10000;
    auto sac = agents::make_agent(sac_config, dims, 1);
    auto ddpg = agents::make_agent(table1("ddpg"), dims, 1);
    res.number("act", "sac_act_per_s", measure_act(*sac, batches[0], false, repeats, n), "calls/s",
               "one observation, stochastic");
    res.number("act", "sac_act_deterministic_per_s",
               measure_act(*sac, batches[0], true, repeats, n), "calls/s",
               "one observation, mean action");
    res.number("act", "ddpg_act_per_s", measure_act(*ddpg, batches[0], false, repeats, n),
               "calls/s", "one observation, with noise");
  }

  // Tracking flight.
  {
    const std::vector<control::PathSample> path = s_turn_path();
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = Clock::now();
      const control::TrackingResult flight = control::track_path(path, control::TrackingConfig{});
      times.push_back(seconds_since(t0));
      SACHER_CHECK(flight.metrics.steps == 20000, "the tracking flight did not fly 20 s at 1 kHz");
    }
    res.number("tracking", "flight_20s_wall", median(times) * 1e3, "ms",
               "S-turn, 20000 RK4 steps at 1 kHz");
  }

  // End-to-end training with the real Trainer.
  double sacher_per_step = NAN;
  if (!o.skip_training) {
    const int epochs = o.quick ? 3 : 5, episodes = o.quick ? 1 : 2;
    const fs::path dir = fs::temp_directory_path() / ("sacher_bench_" + std::to_string(::getpid()));
    struct Run {
      std::string preset, schedule;
    };
    const std::vector<Run> runs = {{"sacher", "per_step"}, {"sac", "per_step"},
                                   {"ddpg", "per_step"},   {"sacher", "per_episode"},
                                   {"sac", "per_episode"}, {"ddpg", "per_episode"}};
    res.text("training", "window",
             std::to_string(epochs) + " epochs x " + std::to_string(episodes) +
                 " episodes; epoch 1 random warm-up; measured from the end of the first "
                 "learning epoch to the last");
    for (const Run& r : runs) {
      const TrainingFigures f = measure_training(r.preset, r.schedule, epochs, episodes, dir);
      const std::string key = r.preset + "_" + r.schedule;
      char note[160];
      std::snprintf(note, sizeof note, "median of epochs %d-%d: %lld env steps, %.2f updates/step",
                    f.first_epoch, f.last_epoch, static_cast<long long>(f.env_steps),
                    f.updates_per_env_step);
      res.number("training", key + "_env_steps_per_s", f.env_steps_per_s, "steps/s", note);
      if (key == "sacher_per_step") sacher_per_step = f.env_steps_per_s;
    }
    fs::remove_all(dir);
    res.number("training", "sacher_per_step_vs_peer", sacher_per_step / 65.0, "x",
               "SB3 SAC+HER: 65 env steps/s at 1 update per step");
  }

  // TensorBoard: what the trainer writes after each epoch (16 scalars, then a flush), against
  // an epoch of the reduced experiment (10 episodes of 200 steps at the per_episode rate).
  {
    const fs::path dir =
        fs::temp_directory_path() / ("sacher_bench_tb_" + std::to_string(::getpid()));
    std::vector<std::pair<std::string, double>> scalars;
    for (const char* tag :
         {"eval/success_rate", "eval/clean_success_rate", "eval/collision_rate", "eval/mean_return",
          "eval/final_distance", "eval/mean_ep_length", "train/success_rate",
          "train/collision_rate", "train/episode_return", "losses/critic_loss", "losses/actor_loss",
          "losses/alpha", "losses/entropy", "time/env_steps_per_second", "time/updates",
          "time/epoch"})
      scalars.push_back({tag, 0.5});
    std::vector<double> times;
    const int epochs = o.quick ? 200 : 1000;
    for (int r = 0; r < repeats; ++r) {
      core::EventWriter writer(dir.string());
      const auto t0 = Clock::now();
      for (int e = 0; e < epochs; ++e) {
        writer.scalars(2000 * (e + 1), scalars);
        writer.flush();
      }
      times.push_back(seconds_since(t0) / epochs);
    }
    fs::remove_all(dir);
    const double per_epoch = median(times);
    res.number("tensorboard", "epoch_events", per_epoch * 1e6, "us",
               "16 scalars written and flushed, per epoch");
    if (!o.skip_training) {
      const double epoch_seconds =
          2000.0 / res.get("training", "sacher_per_episode_env_steps_per_s");
      res.number("tensorboard", "share_of_an_epoch", 100.0 * per_epoch / epoch_seconds, "%",
                 "of a reduced-experiment epoch (2000 env steps, 500 updates; target < 1 %)");
    }
  }

  // Parallel trials.
  double parallel_ratio = NAN;
  {
    const int n = o.quick ? 60 : 200;
    std::vector<double> one, two, one_cpu, two_cpu;
    for (int r = 0; r < (o.quick ? 1 : 3); ++r) {
      const WorkerTime single = run_workers(1, n)[0];
      one.push_back(single.wall);
      one_cpu.push_back(single.cpu);
      const std::vector<WorkerTime> pair = run_workers(2, n);
      two.push_back(std::max(pair[0].wall, pair[1].wall));
      two_cpu.push_back(std::max(pair[0].cpu, pair[1].cpu));
    }
    parallel_ratio = median(two) / median(one);
    res.number("parallel", "one_trial_work", median(one), "s",
               std::to_string(n) + " SAC updates in one process (wall clock)");
    res.number("parallel", "two_trials_work", median(two), "s",
               "the same in two processes at once (the slower one)");
    res.number("parallel", "two_over_one", parallel_ratio, "x",
               "wall clock; 1.0 = perfect scaling");
    res.number("parallel", "two_over_one_cpu_time", median(two_cpu) / median(one_cpu), "x",
               "CPU time: > 1 when the trials slow each other, not the other load");
  }
  res.text("machine", "load_average_end", load_average());

  // Targets.
  const auto verdict = [&](const std::string& key, bool met, const std::string& detail) {
    res.text("targets", key, met ? "met" : "NOT met", detail);
  };
  char buf[200];
  const double sac_fraction = updates["sac_fast"].fraction;
  std::snprintf(buf, sizeof buf, "%.1f %% of the ceiling (target 85 %%)", 100 * sac_fraction);
  verdict("sac_update_85pct_of_ceiling", sac_fraction >= 0.85, buf);
  if (!o.skip_training) {
    std::snprintf(buf, sizeof buf, "%.0f env steps/s = %.2f x the peer's 65 (target 2x)",
                  sacher_per_step, sacher_per_step / 65.0);
    verdict("sacher_training_2x_peer", sacher_per_step >= 130.0, buf);
  }
  const double her_share = std::max(res.get("sampling", "her_sampled_share_of_update"),
                                    res.get("sampling", "her_stored_share_of_update"));
  std::snprintf(buf, sizeof buf, "worst variant %.2f %% of an update (target < 5 %%)",
                100 * her_share);
  verdict("her_sampling_under_5pct", her_share < 0.05, buf);
  const double env_share = res.get("env", "uav_step_share_of_update");
  std::snprintf(buf, sizeof buf, "%.4f %% of an update (target < 1 %%)", 100 * env_share);
  verdict("env_step_under_1pct", env_share < 0.01, buf);
  const double env_rate = res.get("env", "uav_steps_per_s");
  std::snprintf(buf, sizeof buf, "%.1f M steps/s (target 10 M)", env_rate / 1e6);
  verdict("uav_env_10M_steps_per_s", env_rate >= 1e7, buf);
  const double flight_ms = res.get("tracking", "flight_20s_wall");
  std::snprintf(buf, sizeof buf, "%.1f ms (target < 20 ms)", flight_ms);
  verdict("tracking_flight_under_20ms", flight_ms < 20.0, buf);
  std::snprintf(buf, sizeof buf,
                "2 trials take %.2f x the wall time of 1 (target <= 1.15 x), %.2f x its CPU time",
                parallel_ratio, res.get("parallel", "two_over_one_cpu_time"));
  verdict("two_trials_scale", parallel_ratio <= 1.15, buf);

  res.write_json(o.json);
  std::printf("\nwrote %s\n", o.json.c_str());
  return 0;
}

}  // namespace
}  // namespace sacher::bench

int main(int argc, char** argv) {
  CLI::App app{"sacher_bench: the performance figures of design/performance.md, single-threaded"};
  sacher::bench::Options o;
  int worker_updates = 0;
  app.add_flag("--quick", o.quick, "fewer repeats, a 2e5 storage and shorter training runs");
  app.add_option("--json", o.json, "where to write the figures (default bench_results.json)");
  app.add_flag("--skip-training", o.skip_training, "leave out the end-to-end training runs");
  app.add_option("--parallel-worker", worker_updates, "internal: one parallel-trial worker")
      ->group("");
  CLI11_PARSE(app, argc, argv);
  try {
    if (worker_updates > 0) return sacher::bench::parallel_worker(worker_updates);
    return sacher::bench::run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sacher_bench: %s\n", e.what());
    return 1;
  }
}
