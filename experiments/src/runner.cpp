#include "sacher/experiments/runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/core/failpoint.h"
#include "sacher/core/files.h"
#include "sacher/core/logging.h"
#include "sacher/experiments/experiment_config.h"
#include "sacher/experiments/run_folder.h"
#include "sacher/experiments/slurm.h"
#include "sacher/experiments/status.h"
#include "sacher/experiments/trainer.h"

namespace sacher::experiments {

namespace fs = std::filesystem;

namespace {

// The signal that asked this process to stop (SIGTERM, SIGINT, SIGUSR1), 0 while none did.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

void catch_stop_signals() {
  struct sigaction action = {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  for (int sig : {SIGTERM, SIGINT, SIGUSR1}) sigaction(sig, &action, nullptr);
}

std::string format_duration(double seconds) {
  if (!(seconds >= 0) || seconds > 1e8) return "-";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

ExperimentConfig load_run_config(const std::string& run_dir) {
  const std::string path = run_folder::config(run_dir);
  SACHER_CHECK(core::path_exists(path), run_dir << ": not a run folder (no config.yaml)");
  return load_experiment(path);
}

// Writes the resolved experiment and each trial's own resolved part.
void prepare_run_dir(const ExperimentConfig& e, const std::string& run_dir) {
  core::make_dirs(run_dir);
  core::write_file_atomic(run_folder::config(run_dir), e.resolved_yaml);
  const YAML::Node resolved = YAML::Load(e.resolved_yaml);
  for (const auto& t : e.trials()) {
    const std::string dir = trial_dir(run_dir, t.dir_name());
    core::make_dirs(dir);
    YAML::Node n;
    n["experiment"] = e.name;
    n["trial"] = t.index;
    n["algorithm"] = resolved["algorithms"][t.index / e.seeds.size()];
    n["seed"] = t.seed;
    for (const char* key : {"env", "train", "evaluation"}) n[key] = resolved[key];
    core::write_file_atomic(run_folder::trial_config(dir), core::to_yaml_text(n));
  }
}

// The saved epochs when `now` is `saved` extended on --resume, else -1. An extension raises
// (or keeps) train.epochs and may give the epochs to come another learning-rate schedule
// (train.lr_decay_start, train.lr_final_scale), as long as every epoch already run (the first
// `epochs_run`, the most any trial of the folder completed) keeps the scale it ran with:
// otherwise the resolved config would describe updates that did not happen. Epochs of the saved
// plan that no trial reached may change. A schedule that would change a past epoch's scale is
// explained in `why`.
int extended_epochs(const ExperimentConfig& saved, const ExperimentConfig& now, int epochs_run,
                    std::string& why) {
  YAML::Node before = YAML::Load(saved.resolved_yaml), after = YAML::Load(now.resolved_yaml);
  const int old_epochs = saved.train.epochs;
  if (!before["train"] || !after["train"] || now.train.epochs < old_epochs) return -1;
  for (const char* key : {"epochs", "lr_decay_start", "lr_final_scale"})
    before["train"][key] = after["train"][key];
  if (core::to_yaml_text(before) != core::to_yaml_text(after)) return -1;
  for (int epoch = 0; epoch < std::min(old_epochs, epochs_run); ++epoch) {
    const double ran = lr_scale_at_epoch(saved.train, epoch);
    const double planned = lr_scale_at_epoch(now.train, epoch);
    if (std::abs(ran - planned) > 1e-12) {
      why = "with train.epochs " + std::to_string(now.train.epochs) + ", train.lr_decay_start " +
            core::format_number(now.train.lr_decay_start) + " and train.lr_final_scale " +
            core::format_number(now.train.lr_final_scale) + ", epoch " + std::to_string(epoch + 1) +
            " would have learning-rate scale " + core::format_number(planned) +
            ", but it ran with " + core::format_number(ran);
      return -1;
    }
  }
  return old_epochs;
}

std::string one_line(std::string s) {
  for (auto& c : s)
    if (c == '\n') c = ' ';
  return s;
}

// Local trial processes (forked copies of this one), at most `workers` at a time, with a live
// progress view.
int run_local(const ExperimentConfig& e, const std::string& run_dir,
              const std::vector<int>& pending_trials, int workers) {
  const auto trials = e.trials();
  std::map<pid_t, int> running;
  size_t next = 0;
  int failed = 0;
  const bool tty = isatty(STDOUT_FILENO);
  std::map<int, std::string> last_line;
  int drawn = 0;
  const envs::Headline headline = e.make_env()->spec().headline;
  auto draw = [&](bool force) {
    std::vector<std::string> lines;
    bool changed = force;
    for (const auto& t : trials) {
      const std::string dir = trial_dir(run_dir, t.dir_name());
      const TrialStatus st = read_status(dir);
      char buf[256];
      std::snprintf(buf, sizeof buf, "  %-28s %-8s epoch %4d/%-4d  %s  elapsed %-8s ETA %s",
                    t.dir_name().c_str(), st.state.c_str(), st.epoch,
                    st.epochs ? st.epochs : e.train.epochs, eval_cell(st, headline).c_str(),
                    format_duration(st.wall_time_s).c_str(),
                    st.state == "running" ? format_duration(st.eta_s).c_str() : "-");
      std::string line = buf;
      if (st.state == "failed") line += "  error: " + one_line(st.error).substr(0, 120);
      if (last_line[t.index] != line) changed = true;
      last_line[t.index] = line;
      lines.push_back(line);
    }
    if (!changed) return;
    if (tty && drawn > 0) std::printf("\033[%dA", drawn);
    for (const auto& l : lines) std::printf(tty ? "\033[2K%s\n" : "%s\n", l.c_str());
    if (!tty) std::printf("\n");
    drawn = static_cast<int>(lines.size());
    std::fflush(stdout);
  };
  std::printf("%s: %zu trials (%zu to run), %d workers, folder %s\n", e.name.c_str(), trials.size(),
              pending_trials.size(), workers, run_dir.c_str());
  catch_stop_signals();
  draw(true);
  if (pending_trials.size() == 1) {
    // One trial to run: it runs in this process. A process of its own would load LibTorch a
    // second time (about 0.5 s, most of a short trial's fixed cost), and nothing runs beside it
    // that its crash could take down. A thread redraws the progress view meanwhile.
    std::mutex mutex;
    std::condition_variable wake;
    bool trial_over = false;
    std::thread view([&] {
      std::unique_lock<std::mutex> lock(mutex);
      while (!wake.wait_for(lock, std::chrono::seconds(tty ? 1 : 30), [&] { return trial_over; }))
        draw(false);
    });
    const int code = run_trial(run_dir, pending_trials.front());
    {
      std::lock_guard<std::mutex> lock(mutex);
      trial_over = true;
    }
    wake.notify_one();
    view.join();
    draw(true);
    if (g_stop_signal != 0 || code == kInterruptedExit) {
      std::printf("stopped by signal %d: the trial kept its checkpoint; --resume continues\n",
                  static_cast<int>(g_stop_signal));
      return -1;
    }
    return code == 0 ? 0 : 1;
  }
  int forwarded = 0;  // the stop signal passed on to the running trials
  auto last_draw = std::chrono::steady_clock::now();
  while ((next < pending_trials.size() && g_stop_signal == 0) || !running.empty()) {
    if (g_stop_signal != 0 && forwarded == 0) {
      // Asked to stop: each running trial stops at its next safe point; none starts.
      forwarded = g_stop_signal;
      for (const auto& [pid, index] : running) ::kill(pid, forwarded);
    }
    while (g_stop_signal == 0 && next < pending_trials.size() &&
           static_cast<int>(running.size()) < workers) {
      const int index = pending_trials[next++];
      const std::string dir = trial_dir(run_dir, trials[index].dir_name());
      const std::string console = run_folder::console_log(dir);
      const pid_t runner_pid = ::getpid();
      std::fflush(nullptr);  // else the child would write the runner's buffered output again
      const pid_t pid = fork();
      SACHER_CHECK(pid >= 0, "cannot start a trial process (fork failed)");
      if (pid == 0) {
        // The trial dies with the runner: a killed experiment leaves no orphan writing files
        // (and a runner killed before this line was reached is noticed here).
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != runner_pid) _exit(1);
        const int fd = ::open(console.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd >= 0) {
          dup2(fd, STDOUT_FILENO);
          dup2(fd, STDERR_FILENO);
          ::close(fd);
        }
        // The trial runs in the forked copy of this process, not in a new `sacher run-trial`:
        // LibTorch is loaded already (a new process would spend ~0.5 s loading it again), and
        // the runner has run no parallel work whose threads the copy would lack (OpenBLAS
        // stops its pool on fork and restarts it when asked). _exit: the runner's destructors
        // and atexit handlers are the runner's, not the trial's.
        int code = 1;
        try {
          code = run_trial(run_dir, index);
        } catch (const std::exception& ex) {
          std::fprintf(stderr, "sacher: error: %s\n", ex.what());
          code = 2;
        }
        std::fflush(nullptr);
        _exit(code);
      }
      running[pid] = index;
    }
    int wstatus = 0;
    const pid_t done = waitpid(-1, &wstatus, WNOHANG);
    if (done > 0 && running.count(done)) {
      const int index = running[done];
      running.erase(done);
      const std::string dir = trial_dir(run_dir, trials[index].dir_name());
      const bool ok = WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0;
      const bool interrupted =
          (WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == kInterruptedExit) ||
          (forwarded != 0 && WIFSIGNALED(wstatus) && WTERMSIG(wstatus) == forwarded);
      if (interrupted && read_status(dir).state != "interrupted") {
        // Stopped before it could catch the signal (while starting): nothing was lost.
        TrialStatus st = read_status(dir);
        st.state = "interrupted";
        st.error = "stopped by signal " + std::to_string(forwarded) + " while starting";
        write_status(dir, st);
      }
      if (!ok && !interrupted) {
        ++failed;
        TrialStatus st = read_status(dir);
        if (st.state != "failed") {
          st.state = "failed";
          st.error = WIFSIGNALED(wstatus)
                         ? "killed by signal " + std::to_string(WTERMSIG(wstatus))
                         : "exited with status " + std::to_string(WEXITSTATUS(wstatus));
          st.error += " (see " + dir + "/console.log)";
          write_status(dir, st);
        }
      }
      draw(false);
      continue;
    }
    if (std::chrono::steady_clock::now() - last_draw > std::chrono::seconds(tty ? 1 : 30)) {
      draw(false);
      last_draw = std::chrono::steady_clock::now();
    }
    // Short enough that a finished run's report follows at once (the view redraws on its own
    // clock above).
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  draw(true);
  if (g_stop_signal != 0) {
    std::printf("stopped by signal %d: each trial kept its checkpoint; --resume continues\n",
                static_cast<int>(g_stop_signal));
    return -1;
  }
  return failed;
}

}  // namespace

std::string trial_dir(const std::string& run_dir, const std::string& name) {
  return run_folder::trial(run_dir, name);
}

RunOutcome run_experiment(const RunOptions& o) {
  ExperimentConfig e = load_experiment(o.experiment, o.overrides);
  const std::string run_dir = o.out.empty() ? "runs/" + e.name : o.out;
  const Launcher launcher = o.launcher.empty() ? e.runner.launcher : parse_launcher(o.launcher);
  // A local run has no script to print: without this it would train for real.
  SACHER_CHECK(!o.dry_run || launcher == Launcher::kSlurm,
               "--dry-run prints the Slurm batch script only: it needs --launcher slurm (or "
               "runner.launcher: slurm in "
                   << o.experiment << "); a local run would start training");
  std::string labels;  // --only names labels of the file: checked before anything is written
  for (const auto& a : e.algorithms) labels += (labels.empty() ? "" : ", ") + a.label;
  for (const auto& name : o.only) {
    const bool known = std::any_of(e.algorithms.begin(), e.algorithms.end(),
                                   [&](const AlgorithmSpec& a) { return a.label == name; });
    SACHER_CHECK(known, "--only " << name << ": " << e.source << " has no algorithm of that label"
                                  << " (its algorithms: " << labels << ")");
  }
  std::string listed;  // --seeds names seeds of the file, checked the same way
  for (uint64_t s : e.seeds) listed += (listed.empty() ? "" : ", ") + std::to_string(s);
  for (uint64_t seed : o.seeds) {
    SACHER_CHECK(std::find(e.seeds.begin(), e.seeds.end(), seed) != e.seeds.end(),
                 "--seeds " << seed << ": " << e.source
                            << " has no trial of that seed (its seeds: " << listed << ")");
  }
  const bool exists = core::path_exists(run_folder::config(run_dir));
  if (exists && o.resume) {
    // Compared by meaning: the saved config is read again by this build (keys added since take
    // their defaults, retired ones are dropped by the loader), so only a change the user made
    // counts.
    const std::string saved_path = run_folder::config(run_dir);
    ExperimentConfig saved;
    try {
      saved = load_experiment(saved_path);
    } catch (const core::Error& err) {
      SACHER_CHECK(
          false,
          saved_path << " does not read with this build of sacher (" << err.what()
                     << "); resume it with the build that wrote it, or use --force to start again");
    }
    if (saved.resolved_yaml != e.resolved_yaml) {
      int epochs_run = 0;
      for (const auto& t : saved.trials())
        epochs_run = std::max(epochs_run, read_status(trial_dir(run_dir, t.dir_name())).epoch);
      std::string why;
      const int saved_epochs = extended_epochs(saved, e, epochs_run, why);
      SACHER_CHECK(why.empty(), run_dir << ": its trials cannot be extended so: " << why
                                        << " (epochs already run keep their scale); or use "
                                           "--force to start again");
      SACHER_CHECK(saved_epochs >= 0,
                   run_dir << "/config.yaml differs from " << o.experiment
                           << " with these overrides: resume with the same file and --set values "
                              "(only train.epochs may grow, to extend the trials, and "
                              "train.lr_decay_start and train.lr_final_scale change for the "
                              "epochs to come), or use --force to start again");
      if (saved_epochs < e.train.epochs)
        std::printf("extending %s from %d to %d epochs per trial\n", run_dir.c_str(), saved_epochs,
                    e.train.epochs);
      else
        std::printf("%s: the epochs not yet run take the new learning-rate schedule\n",
                    run_dir.c_str());
    }
  } else if (exists && !o.force) {
    SACHER_CHECK(false,
                 run_dir << " already holds a run: use --resume to continue it or --force to "
                            "replace it");
  } else if (core::path_exists(run_dir) && o.force && !o.dry_run) {
    fs::remove_all(run_dir);
  }
  if (!(launcher == Launcher::kSlurm && o.dry_run)) {
    if (core::path_exists(run_dir) && !fs::is_directory(run_dir))
      SACHER_CHECK(false, run_dir << ": exists and is not a folder");
    core::make_dirs(run_dir);
    prepare_run_dir(e, run_dir);
  }
  std::vector<int> pending_trials;
  for (const auto& t : e.trials()) {
    if (!o.only.empty() &&
        std::find(o.only.begin(), o.only.end(), t.algorithm->label) == o.only.end())
      continue;
    if (!o.seeds.empty() && std::find(o.seeds.begin(), o.seeds.end(), t.seed) == o.seeds.end())
      continue;
    // A done trial with fewer epochs than asked for is extended from its last checkpoint.
    const TrialStatus st = read_status(trial_dir(run_dir, t.dir_name()));
    if (st.state != "done" || st.epoch < e.train.epochs) pending_trials.push_back(t.index);
  }

  if (launcher == Launcher::kSlurm) {
    auto node = core::Config::from_string(e.slurm_yaml, run_dir + "/config.yaml (runner.slurm)");
    const SlurmOptions slurm = load_slurm_options(node);
    node.finish();
    if (pending_trials.empty()) {
      std::printf("every trial is done; nothing to submit\n");
      return {0, run_dir, false};
    }
    const std::string abs_run_dir = fs::absolute(run_dir).lexically_normal().string();
    const std::string job = launch_slurm(slurm, o.sacher_exe, abs_run_dir, pending_trials,
                                         e.train.threads, o.dry_run, std::cout);
    if (!o.dry_run)
      std::printf("submitted job array %s (%zu trials); follow it with: sacher status %s\n",
                  job.c_str(), pending_trials.size(), run_dir.c_str());
    return {0, run_dir, false};
  }
  int workers = o.workers >= 0 ? o.workers : e.runner.workers;
  if (workers == 0) workers = std::max(1u, std::thread::hardware_concurrency());
  const int failed = pending_trials.empty() ? 0 : run_local(e, run_dir, pending_trials, workers);
  if (failed < 0) return {kInterruptedExit, run_dir, false};  // stopped: no report of a half run
  return {failed == 0 ? 0 : 1, run_dir, true};
}

int run_trial(const std::string& run_dir, int index) {
  catch_stop_signals();
  const ExperimentConfig e = load_run_config(run_dir);
  const auto trials = e.trials();
  SACHER_CHECK(index >= 0 && index < static_cast<int>(trials.size()),
               "--trial: expected an index in [0, " << trials.size() << "), got " << index);
  const TrialSpec& t = trials[index];
  const std::string dir = trial_dir(run_dir, t.dir_name());
  core::make_dirs(dir);
  set_torch_threads(e.train.threads);
  auto log = core::make_logger("trial_" + std::to_string(index), run_folder::train_log(dir), false);
  TrialStatus st = read_status(dir);
  st.state = "running";
  st.epochs = e.train.epochs;
  st.error.clear();
  st.heldout_error.clear();
  st.pid = static_cast<long>(::getpid());
  st.host = host_name();
  st.heartbeat = unix_time();
  write_status(dir, st);
  try {
    Trainer trainer(e, t, dir, log);
    trainer.run(&g_stop_signal);
  } catch (const Interrupted& ex) {
    log->warn("trial interrupted: {}", ex.what());
    st = read_status(dir);
    st.state = "interrupted";
    st.error = ex.what();
    st.eta_s = 0;
    write_status(dir, st);
    std::fprintf(stderr, "sacher: trial %d (%s) interrupted: %s\n", index, t.dir_name().c_str(),
                 ex.what());
    return kInterruptedExit;
  } catch (const std::exception& ex) {
    log->error("trial failed: {}", ex.what());
    st = read_status(dir);
    st.state = "failed";
    st.error = ex.what();
    write_status(dir, st);
    std::fprintf(stderr, "sacher: trial %d (%s) failed: %s\n", index, t.dir_name().c_str(),
                 ex.what());
    return 1;
  }
  core::failpoint("trial_end");
  st = read_status(dir);
  st.state = "done";
  st.eta_s = 0;
  write_status(dir, st);
  log->info("trial done");
  return 0;
}

int show_status(const std::string& run_dir) {
  const ExperimentConfig e = load_run_config(run_dir);
  int done = 0, failed = 0;
  const envs::Headline headline = e.make_env()->spec().headline;
  for (const auto& t : e.trials()) {
    const TrialStatus st = read_status(trial_dir(run_dir, t.dir_name()));
    const std::string state = shown_state(st);
    done += state == "done";
    failed += state == "failed";
    std::string note;
    if (state == "failed" || state == "interrupted") note = "  " + one_line(st.error);
    if (state == "dead")
      note =
          "  the trial's process is gone (killed?) without a word; --resume continues from its "
          "checkpoint";
    std::printf("%-28s %-11s epoch %4d/%-4d %s  ETA %s%s\n", t.dir_name().c_str(), state.c_str(),
                st.epoch, e.train.epochs, eval_cell(st, headline).c_str(),
                state == "running" ? format_duration(st.eta_s).c_str() : "-", note.c_str());
  }
  std::printf("%d of %zu trials done, %d failed\n", done, e.trials().size(), failed);
  if (core::path_exists(run_folder::slurm_job_id(run_dir))) {
    auto node = core::Config::from_string(e.slurm_yaml, run_dir + "/config.yaml (runner.slurm)");
    const SlurmOptions slurm = load_slurm_options(node);
    const std::string job = read_slurm_job_id(run_dir);
    const auto states = squeue_states(slurm, job);
    if (!states)
      std::printf("slurm job %s: squeue is not available here\n", job.c_str());
    else if (states->empty())
      std::printf("slurm job %s: no task pending or running\n", job.c_str());
    else
      std::printf("slurm job %s: %s\n", job.c_str(), summarize_states(*states).c_str());
  }
  return 0;
}

}  // namespace sacher::experiments
