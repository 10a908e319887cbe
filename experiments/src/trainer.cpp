// The trial trainer: paper Algorithm 1 (collect an episode, store it with HER copies,
// N gradient steps), or one gradient step per env step as SB3 does.
#include "sacher/experiments/trainer.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/core/failpoint.h"
#include "sacher/core/files.h"
#include "sacher/core/replay_storage.h"
#include "sacher/core/rng.h"
#include "sacher/core/samplers.h"
#include "sacher/core/tensorboard.h"
#include "sacher/experiments/evaluation.h"
#include "sacher/experiments/heldout.h"
#include "sacher/experiments/metrics.h"
#include "sacher/experiments/run_folder.h"
#include "sacher/experiments/status.h"
#include "sacher/experiments/trial_checkpoint.h"

namespace sacher::experiments {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void copy_obs_goal(const envs::GoalObs& o, std::vector<float>& out) {
  out.clear();
  out.insert(out.end(), o.observation.begin(), o.observation.end());
  out.insert(out.end(), o.desired_goal.begin(), o.desired_goal.end());
}

}  // namespace

// Everything one trial owns; the checkpoint holds the agent, the storage and this trainer's
// counters and random streams.
struct Trainer::State {
  const ExperimentConfig& experiment;
  const TrialSpec& trial;
  const AlgorithmSpec& algo;
  const TrainConfig& train;
  std::string dir;
  std::shared_ptr<spdlog::logger> log;

  std::unique_ptr<envs::GoalEnv> env;       // training episodes
  std::unique_ptr<envs::GoalEnv> eval_env;  // evaluation episodes
  std::vector<envs::Task> eval_tasks;
  std::unique_ptr<agents::Agent> agent;
  std::unique_ptr<core::ReplayStorage> storage;
  std::unique_ptr<core::Sampler> sampler;
  std::unique_ptr<core::HerRelabeller> relabeller;
  core::Rng sampler_rng, warmup_rng;
  core::Batch batch;
  core::EpisodeData episode, expanded;
  std::vector<float> policy_inputs;  // the inputs of the agent's own actions this episode
  core::ReplayDims dims;

  int epoch = 0;           // epochs completed
  int epochs_planned = 0;  // train.epochs when the checkpoint was written (0: not recorded)
  int64_t env_steps = 0, episodes = 0;
  double wall_time = 0;  // training seconds before this process started
  std::unique_ptr<core::CsvWriter>
      progress;              // made at the first record: its columns are the header
  size_t progress_rows = 0;  // rows kept from the checkpoint, until then

  std::unique_ptr<core::EventWriter> events;  // TensorBoard log (train.tensorboard)

  // Per-epoch sums of the update statistics, one per UpdateStats::fields() entry (a statistic
  // added there reaches progress.csv and TensorBoard with no edit here), and the last alpha.
  std::vector<double> stat_sums = std::vector<double>(agents::UpdateStats::fields().size(), 0.0);
  double alpha_last = 0;
  int64_t epoch_updates = 0;
  // Per-epoch policy diagnostics over the steps the agent chose (not the warm-up's): actions
  // with |a| > 0.95 (bang-bang behaviour), and SAC's Gaussian (mean |mu|, mean sigma).
  int64_t policy_steps = 0, saturated_actions = 0, action_count = 0;
  double abs_mu_sum = 0, sigma_sum = 0;

  State(const ExperimentConfig& e, const TrialSpec& t, std::string d,
        std::shared_ptr<spdlog::logger> l)
      : experiment(e),
        trial(t),
        algo(*t.algorithm),
        train(t.algorithm->train),
        dir(std::move(d)),
        log(std::move(l)),
        sampler_rng(core::make_rng(t.seed, "sampler")),
        warmup_rng(core::make_rng(t.seed, "warmup")) {}

  std::string checkpoint_root() const { return run_folder::checkpoints(dir); }

  void update_once() {
    sampler->sample(*storage, algo.agent.batch_size, sampler_rng, batch);
    const agents::UpdateStats u = agent->update(batch);
    SACHER_CHECK(std::isfinite(u.critic_loss) && std::isfinite(u.actor_loss),
                 "update " << agent->update_count() << ": non-finite loss (critic " << u.critic_loss
                           << ", actor " << u.actor_loss << "); the trial stops here");
    const auto& fields = agents::UpdateStats::fields();
    for (size_t i = 0; i < fields.size(); ++i) stat_sums[i] += u.*(fields[i].value);
    alpha_last = u.alpha;
    ++epoch_updates;
  }

  bool learning() const { return env_steps >= train.learning_starts && storage->can_sample(); }

  // One training episode; returns (success, collision, return).
  void run_episode(double& success, double& collision, double& ret) {
    const auto& spec = env->spec();
    std::vector<float> input, next_input, action(spec.action_dim);
    const envs::GoalObs& start = env->reset();
    agent->start_episode();  // exploration that lasts an episode starts afresh
    copy_obs_goal(start, input);
    episode.clear();
    policy_inputs.clear();
    bool ok = false, hit = false;
    double total = 0;
    for (;;) {
      if (env_steps < train.random_steps) {
        for (auto& a : action) a = static_cast<float>(core::uniform(warmup_rng, -1.0, 1.0));
      } else {
        agent->act(input.data(), 1, false, action.data());
        for (float a : action) saturated_actions += std::abs(a) > 0.95f;
        action_count += spec.action_dim;
        policy_inputs.insert(policy_inputs.end(), input.begin(), input.end());
      }
      const envs::StepResult& r = env->step(action.data());
      ++env_steps;
      episode.add_step(dims, input.data(), action.data(), r.reward, r.obs.observation.data(),
                       r.obs.achieved_goal.data(), r.obs.desired_goal.data(), r.terminated,
                       r.truncated);
      total += r.reward;
      ok = ok || r.info.success;
      hit = hit || r.info.collision;
      const bool done = r.terminated || r.truncated;
      if (!done) copy_obs_goal(r.obs, input);
      if (train.schedule == Schedule::kPerStep && env_steps % train.train_freq == 0 && learning())
        for (int u = 0; u < train.updates_per_step * train.train_freq; ++u) update_once();
      if (done) break;
    }
    // The distribution the agent acted from, before the normaliser and the updates move it.
    if (!policy_inputs.empty()) {
      const int n = static_cast<int>(policy_inputs.size() / input.size());
      const agents::PolicyStats p = agent->policy_stats(policy_inputs.data(), n);
      abs_mu_sum += p.mean_abs_mu * n;
      sigma_sum += p.mean_sigma * n;
      policy_steps += n;
    }
    // The normaliser sees the inputs of the episode just flown (as the original HER code).
    std::vector<float> rows;
    const int obs_dim = dims.obs_dim, goal_dim = dims.goal_dim;
    for (int t = 0; t < episode.length(); ++t) {
      rows.insert(rows.end(), episode.obs.begin() + t * obs_dim,
                  episode.obs.begin() + (t + 1) * obs_dim);
      rows.insert(rows.end(), episode.desired_goal.begin() + t * goal_dim,
                  episode.desired_goal.begin() + (t + 1) * goal_dim);
    }
    agent->observe(rows.data(), episode.length());
    if (relabeller) {
      relabeller->expand_episode(episode, sampler_rng, expanded);
      storage->add_episode(expanded);
    } else {
      storage->add_episode(episode);
    }
    ++episodes;
    if (train.schedule == Schedule::kPerEpisode && learning())
      for (int u = 0; u < train.updates_per_episode; ++u) update_once();
    success = ok, collision = hit, ret = total;
  }

  // The final policy (policy.pt, as `sacher eval` loads it) on the held-out test tasks. A
  // failure here marks the evaluation failed in status.yaml; the trial and its curve stand.
  // Each evaluation is skipped when its files already hold this epoch, so a run killed between
  // the two repeats only the missing one.
  void evaluate_final_policy() {
    const EvalConfig& ev = experiment.evaluation;
    const auto done = [this, &ev](const char* name) {
      return held_out_current(read_held_out(dir, name), epoch, ev.validation_seed,
                              ev.validation_episodes);
    };
    try {
      const auto tasks = validation_tasks(*eval_env, ev);
      if (!done("heldout")) {
        const PolicyFn policy = load_policy_fn(run_folder::policy(dir), eval_env->spec());
        const HeldOut result =
            evaluate_held_out(*eval_env, tasks, policy, epoch, ev.validation_seed);
        write_held_out(dir, result);
        log->info("held-out test set: {}", held_out_line(result, eval_env->spec().headline));
      }
      if (!done("heldout_stochastic") &&
          std::isfinite(agent->policy_stats(tasks.empty() ? nullptr : first_input(tasks).data(), 1)
                            .mean_sigma)) {
        // SAC's stochastic policy too, sampled as in training: is it the one that learned? Its
        // draws come after the last checkpoint, so an extended run is not changed by them.
        const PolicyFn sampled = [this](const float* in, float* out) {
          agent->act(in, 1, false, out);
        };
        const HeldOut stochastic =
            evaluate_held_out(*eval_env, tasks, sampled, epoch, ev.validation_seed);
        write_held_out(dir, stochastic, "heldout_stochastic");
        log->info("held-out test set, stochastic policy: {}",
                  held_out_line(stochastic, eval_env->spec().headline));
      }
    } catch (const std::exception& e) {
      log->error("held-out evaluation failed: {}", e.what());
      TrialStatus st = read_status(dir);
      st.heldout_error = e.what();
      write_status(dir, st);
    }
  }

  // The raw input of a task's start, for a one-row query of the agent.
  std::vector<float> first_input(const std::vector<envs::Task>& tasks) {
    std::vector<float> input;
    copy_obs_goal(eval_env->reset(tasks.front()), input);
    return input;
  }

  PolicyFn deterministic_policy() {
    return [this](const float* in, float* out) { agent->act(in, 1, true, out); };
  }

  void save_checkpoint() {
    TrialCounters c;
    c.epoch = epoch;
    c.env_steps = env_steps;
    c.episodes = episodes;
    c.updates = agent->update_count();
    c.wall_time_s = wall_time;
    c.epochs_planned = train.epochs;
    c.progress_rows = progress ? progress->rows() : progress_rows;
    c.env_rng = env->rng_state();
    c.sampler_rng = core::rng_state(sampler_rng);
    c.warmup_rng = core::rng_state(warmup_rng);
    TrialCheckpoints(checkpoint_root()).save(c, [&](const std::string& folder) {
      agent->save(folder + "/agent.pt");
      storage->save(folder + "/replay.bin");
    });
  }

  // A new event file in <trial>/tb. Resumed: earlier files are cut back to the checkpoint's
  // env step first, so the log continues without duplicates. Fresh: earlier files (of a run
  // killed before its first checkpoint) are removed, and the trial's configuration is logged.
  void open_events(bool resumed, bool extended) {
    const std::string tb = run_folder::tensorboard(dir);
    if (resumed) {
      core::trim_events(tb, env_steps);
    } else {
      fs::remove_all(tb);
    }
    events = std::make_unique<core::EventWriter>(tb);
    // A TensorBoard already watching drops the killed attempt's points after this step.
    if (resumed) events->session_start(env_steps);
    if ((!resumed || extended) && core::path_exists(run_folder::trial_config(dir))) {
      // Indented by four spaces: a code block in TensorBoard's markdown text view.
      std::string text, line;
      std::istringstream in(core::read_file(run_folder::trial_config(dir)));
      while (std::getline(in, line)) text += "    " + line + "\n";
      events->text(resumed ? env_steps : 0, "config", text);
    }
    events->flush();
  }

  // Appends the epoch's row; the first record of this process sets the header and keeps the
  // checkpoint's rows of the file (an earlier version's file gains the new columns).
  void append_progress(const EpochRecord& r) {
    if (!progress) {
      progress = std::make_unique<core::CsvWriter>(run_folder::progress(dir), r.columns());
      progress->resume(progress_rows);
    }
    progress->append(r.values());
  }

  bool load_checkpoint() {
    const std::string folder = TrialCheckpoints(checkpoint_root()).latest();
    if (folder.empty()) return false;
    agent->load(folder + "/agent.pt");
    storage->load(folder + "/replay.bin");
    const TrialCounters c = TrialCheckpoints::read_counters(folder);
    epoch = c.epoch;
    env_steps = c.env_steps;
    episodes = c.episodes;
    wall_time = c.wall_time_s;
    env->set_rng_state(c.env_rng);
    core::set_rng_state(sampler_rng, c.sampler_rng);
    core::set_rng_state(warmup_rng, c.warmup_rng);
    progress_rows = c.progress_rows;
    if (c.epochs_planned > 0) epochs_planned = c.epochs_planned;
    log->info("resumed from {} (epoch {}, {} env steps, {} updates)", folder, epoch, env_steps,
              agent->update_count());
    return true;
  }
};

Trainer::Trainer(const ExperimentConfig& experiment, const TrialSpec& trial, std::string trial_dir,
                 std::shared_ptr<spdlog::logger> logger)
    : s_(std::make_unique<State>(experiment, trial, std::move(trial_dir), std::move(logger))) {
  State& s = *s_;
  core::make_dirs(s.dir);
  core::remove_stale_temporaries(s.dir);  // left by a process killed mid-write
  s.env = experiment.make_env();
  s.env->seed(core::derive_seed(trial.seed, "env"));
  s.eval_env = experiment.make_env();
  s.eval_tasks =
      evaluation_tasks(*s.eval_env, experiment.evaluation.seed, experiment.evaluation.episodes);
  const auto& spec = s.env->spec();
  s.dims = {spec.obs_dim, spec.goal_dim, spec.action_dim};
  // The agent computes the features its networks see from the raw inputs it is given.
  s.agent = agents::make_agent(s.algo.agent, {spec.obs_dim, spec.goal_dim, spec.action_dim},
                               trial.seed, s.env->input_features(s.algo.agent.input_features));
  s.storage = std::make_unique<core::ReplayStorage>(s.dims, s.algo.replay.capacity);
  const bool her = s.algo.replay.sampler == SamplerKind::kHer;
  const core::NStepConfig n_step{s.algo.replay.n_step, s.algo.agent.gamma};
  if (her && s.algo.replay.her_variant == HerVariant::kSampled) {
    s.sampler =
        std::make_unique<core::HerSampler>(s.algo.replay.her, envs::goal_functions(*s.env), n_step);
  } else {
    s.sampler = std::make_unique<core::UniformSampler>(n_step);
    if (her)
      s.relabeller = std::make_unique<core::HerRelabeller>(s.dims, s.algo.replay.her,
                                                           envs::goal_functions(*s.env));
  }
}

Trainer::~Trainer() = default;

void Trainer::run(const volatile std::sig_atomic_t* stop) {
  State& s = *s_;
  const auto& train = s.train;
  if (!s.load_checkpoint()) {
    const std::string per_epoch = train.steps_per_epoch > 0
                                      ? std::to_string(train.steps_per_epoch) + " env steps"
                                      : std::to_string(train.episodes_per_epoch) + " episodes";
    s.log->info("trial {} ({}, seed {}): {} epochs x {}, schedule {}", s.trial.index, s.algo.label,
                s.trial.seed, train.epochs, per_epoch, mode_name(train.schedule));
  }
  const auto started = Clock::now();
  const double wall_before = s.wall_time;
  const int first_epoch = s.epoch;
  // Extended: resumed with more epochs than the checkpoint's run planned (--resume --set
  // train.epochs=N); TensorBoard then shows the new configuration.
  const bool extended = first_epoch > 0 && s.epochs_planned > 0 && s.epochs_planned != train.epochs;
  if (train.tensorboard) s.open_events(first_epoch > 0, extended);
  auto stop_signal = [stop] { return stop ? static_cast<int>(*stop) : 0; };
  int checkpointed = first_epoch;
  agents::ExportInfo export_info;
  export_info.env_id = s.env->spec().id;
  export_info.action_scale = s.env->spec().action_scale;
  while (s.epoch < train.epochs) {
    std::fill(s.stat_sums.begin(), s.stat_sums.end(), 0.0);
    s.epoch_updates = 0;
    s.policy_steps = s.saturated_actions = s.action_count = 0;
    s.abs_mu_sum = s.sigma_sum = 0;
    const double lr_scale = lr_scale_at_epoch(train, s.epoch);
    s.agent->set_learning_rate_scale(lr_scale);
    double train_success = 0, train_collision = 0, train_return = 0;
    // The epoch's end: its episode count, or with an env-step budget the trial's step count
    // at the epoch's share of it (whole episodes: the last one may pass it).
    const int64_t steps_due = train.steps_per_epoch * (s.epoch + 1);
    int episodes = 0;
    const auto epoch_done = [&] {
      return train.steps_per_epoch > 0 ? s.env_steps >= steps_due
                                       : episodes >= train.episodes_per_epoch;
    };
    for (; !epoch_done(); ++episodes) {
      double ok, hit, ret;
      s.run_episode(ok, hit, ret);
      train_success += ok, train_collision += hit, train_return += ret;
      const int sig = stop_signal();
      if (sig != 0 && sig != SIGUSR1)
        throw Interrupted("stopped by signal " + std::to_string(sig) + " during epoch " +
                          std::to_string(s.epoch + 1) + "; the checkpoint of epoch " +
                          std::to_string(checkpointed) + " stands");
    }
    const EvalStats ev = evaluate(*s.eval_env, s.eval_tasks, s.deterministic_policy());
    ++s.epoch;
    s.wall_time = wall_before + seconds_since(started);
    const double n = std::max(episodes, 1);
    const double nu = std::max<int64_t>(s.epoch_updates, 1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // The epoch's metrics, once: progress.csv, TensorBoard, the log line and status read them.
    EpochRecord r;
    r.add("time", "epoch", s.epoch);
    r.add("time", "env_steps", static_cast<double>(s.env_steps));
    r.add("time", "updates", static_cast<double>(s.agent->update_count()));
    r.add("time", "wall_time_s", s.wall_time);
    r.add("train", "success", train_success / n);
    r.add("train", "collision", train_collision / n);
    r.add("train", "return", train_return / n);
    r.add("eval", "success", ev.success);
    r.add("eval", "collision", ev.collision);
    r.add("eval", "clean_success", ev.clean_success);
    r.add("eval", "return", ev.mean_return);
    r.add("eval", "final_distance", ev.final_distance);
    r.add("eval", "length", ev.length);
    const auto& stat_fields = agents::UpdateStats::fields();
    auto stat_mean = [&](const std::string& name) {
      for (size_t i = 0; i < stat_fields.size(); ++i)
        if (name == stat_fields[i].name) return s.stat_sums[i] / nu;
      return nan;
    };
    // The columns of earlier builds keep their places (a run resumes across versions only when
    // its progress.csv header is a prefix of this one's); every other statistic comes at the end.
    const std::vector<std::string> placed = {"critic_loss", "actor_loss", "alpha", "entropy"};
    r.add("losses", "critic_loss", stat_mean("critic_loss"));
    r.add("losses", "actor_loss", stat_mean("actor_loss"));
    r.add("losses", "alpha", s.alpha_last);  // the temperature at the epoch's end, not a mean
    r.add("losses", "entropy", stat_mean("entropy"));
    r.add("policy", "saturation",
          s.action_count ? static_cast<double>(s.saturated_actions) / s.action_count : nan);
    r.add("policy", "abs_mu", s.policy_steps ? s.abs_mu_sum / s.policy_steps : nan);
    r.add("policy", "sigma", s.policy_steps ? s.sigma_sum / s.policy_steps : nan);
    r.add("train", "lr_scale", lr_scale);  // after the columns of earlier builds
    for (const auto& f : stat_fields)
      if (std::find(placed.begin(), placed.end(), f.name) == placed.end())
        r.add("losses", f.name, stat_mean(f.name));
    s.append_progress(r);
    if (s.events) {
      s.events->scalars(s.env_steps, r.tags());
      s.events->flush();
    }
    const double per_epoch = (s.wall_time - wall_before) / (s.epoch - first_epoch);
    TrialStatus st;
    st.state = "running";
    st.epoch = s.epoch;
    st.epochs = train.epochs;
    st.eval_success = r.get("eval_success");
    st.eval_return = r.get("eval_return");
    st.wall_time_s = s.wall_time;
    st.eta_s = per_epoch * (train.epochs - s.epoch);
    st.pid = static_cast<long>(::getpid());
    st.host = host_name();
    st.heartbeat = unix_time();
    write_status(s.dir, st);
    s.log->info("epoch {}/{}: {}", s.epoch, train.epochs, r.line());
    const int sig = stop_signal();
    if (s.epoch % train.checkpoint_every == 0 || s.epoch == train.epochs || sig != 0) {
      s.save_checkpoint();
      if (s.epoch == train.epochs) core::failpoint("final_export");
      s.agent->export_policy(run_folder::policy(s.dir), export_info);
      checkpointed = s.epoch;
    }
    if (sig != 0 && s.epoch < train.epochs)
      throw Interrupted("stopped by signal " + std::to_string(sig) + " after epoch " +
                        std::to_string(s.epoch) + ", checkpoint written");
  }
  // The loop's last epoch exported the final policy. A run that resumes at the end exports it
  // again: a kill between the last checkpoint and its export leaves the previous checkpoint's
  // policy.pt (or none).
  if (s.epoch == first_epoch) s.agent->export_policy(run_folder::policy(s.dir), export_info);
  s.evaluate_final_policy();
}

}  // namespace sacher::experiments
