#include "sacher/experiments/slurm.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/experiments/run_folder.h"

namespace sacher::experiments {
namespace {

namespace fs = std::filesystem;

core::Rule<std::string> matches(const std::string& pattern, const std::string& expected) {
  const std::regex re(pattern);
  return {[re](const std::string& v) { return std::regex_match(v, re); }, expected};
}

// Text placed inside a double-quoted #SBATCH value: sbatch does not undo backslash escapes
// there, and newlines would end the directive.
bool fits_directive(const std::string& text) {
  return text.find_first_of("\"\\\n\r") == std::string::npos;
}

std::string absolute_path(const std::string& path, const std::string& what) {
  SACHER_CHECK(!path.empty(), what << ": the path is empty");
  std::string out = fs::absolute(path).lexically_normal().string();
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  return out;
}

struct CommandResult {
  int exit_status = 0;  // exit code, or 128 + signal number when killed
  bool signaled = false;
  std::string out;
  std::string err;
};

// The executable that `command` names: itself when it contains '/', else the first match on
// PATH; empty when there is none.
std::string find_executable(const std::string& command) {
  if (command.find('/') != std::string::npos)
    return ::access(command.c_str(), X_OK) == 0 && !fs::is_directory(command) ? command : "";
  const char* path_env = std::getenv("PATH");
  std::stringstream dirs(path_env ? path_env : "/usr/local/bin:/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + command;
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
  }
  return "";
}

// Runs `exe` with `args` (no shell), capturing stdout and stderr.
CommandResult run_command(const std::string& exe, const std::vector<std::string>& args) {
  int out_pipe[2], err_pipe[2], exec_pipe[2];
  SACHER_CHECK(::pipe2(out_pipe, O_CLOEXEC) == 0 && ::pipe2(err_pipe, O_CLOEXEC) == 0 &&
                   ::pipe2(exec_pipe, O_CLOEXEC) == 0,
               "cannot create pipes to run " << exe << " (" << std::strerror(errno) << ")");
  std::vector<std::string> argv_text{exe};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  const pid_t pid = ::fork();
  SACHER_CHECK(pid >= 0, "cannot start " << exe << " (" << std::strerror(errno) << ")");
  if (pid == 0) {
    ::dup2(out_pipe[1], STDOUT_FILENO);
    ::dup2(err_pipe[1], STDERR_FILENO);
    const int null_in = ::open("/dev/null", O_RDONLY);
    if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
    ::execv(exe.c_str(), argv.data());
    const int err = errno;  // exec failed: tell the parent why through the close-on-exec pipe
    [[maybe_unused]] ssize_t n = ::write(exec_pipe[1], &err, sizeof err);
    ::_exit(127);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  ::close(exec_pipe[1]);

  CommandResult result;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  int open_count = 2;
  char buffer[4096];
  while (open_count > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open_count;
      }
    }
  }
  for (auto& fd : fds)
    if (fd.fd >= 0) ::close(fd.fd);

  int exec_errno = 0;
  const bool exec_failed = ::read(exec_pipe[0], &exec_errno, sizeof exec_errno) ==
                           static_cast<ssize_t>(sizeof exec_errno);
  ::close(exec_pipe[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  SACHER_CHECK(!exec_failed, "cannot run " << exe << " (" << std::strerror(exec_errno) << ")");
  if (WIFSIGNALED(status)) {
    result.signaled = true;
    result.exit_status = 128 + WTERMSIG(status);
  } else {
    result.exit_status = WEXITSTATUS(status);
  }
  return result;
}

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

// squeue beside sbatch when sbatch is given as a path (a private Slurm install), else on PATH.
std::string squeue_command(const SlurmOptions& options) {
  if (options.sbatch.find('/') == std::string::npos) return "squeue";
  return (fs::path(options.sbatch).parent_path() / "squeue").string();
}

std::vector<int> first_trials(int n_trials) {
  SACHER_CHECK(n_trials >= 1, "a Slurm job array needs at least one trial, got " << n_trials);
  std::vector<int> trials(static_cast<size_t>(n_trials));
  for (int i = 0; i < n_trials; ++i) trials[static_cast<size_t>(i)] = i;
  return trials;
}

}  // namespace

SlurmOptions load_slurm_options(core::Config& node) {
  SlurmOptions defaults;
  SlurmOptions o;
  const auto name_rule =
      matches(R"([A-Za-z0-9_.,:@+-]*)", "letters, digits and _ . , : @ + - only");
  o.cpus_per_task = node.get<int>("cpus_per_task", defaults.cpus_per_task, core::at_least(1));
  o.mem = node.get<std::string>(
      "mem", defaults.mem,
      matches(R"([0-9]+[KMGTkmgt]?)", "a memory size like 2G, 500M or 4096 (MB)"));
  o.time = node.get<std::string>(
      "time", defaults.time,
      matches(
          R"([0-9]+(:[0-9]+){0,2}|[0-9]+-[0-9]+(:[0-9]+){0,2}|INFINITE|UNLIMITED)",
          "a Slurm time limit: minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS or INFINITE"));
  o.partition = node.get<std::string>("partition", defaults.partition, name_rule);
  o.account = node.get<std::string>("account", defaults.account, name_rule);
  o.extra_lines = node.get<std::vector<std::string>>(
      "extra_lines", defaults.extra_lines,
      core::Rule<std::string>{
          [](const std::string& v) { return v.find_first_of("\n\r") == std::string::npos; },
          "one line of text per list item (no line breaks)"});
  o.sbatch = node.get<std::string>(
      "sbatch", defaults.sbatch,
      core::Rule<std::string>{[](const std::string& v) { return !trim(v).empty(); },
                              "an sbatch command name or path"});
  o.job_name = node.get<std::string>(
      "job_name", defaults.job_name,
      core::Rule<std::string>{fits_directive,
                              "a job name without quotes, backslashes or line breaks"});
  o.signal_lead = node.get<int>("signal_lead", defaults.signal_lead, core::at_least(0));
  o.max_requeues = node.get<int>("max_requeues", defaults.max_requeues, core::at_least(0));
  const auto limit = slurm_time_seconds(o.time);
  if (limit && o.signal_lead >= *limit)
    node.fail("signal_lead", "expected fewer seconds than the time limit (" + o.time + " = " +
                                 std::to_string(*limit) + " s), got " +
                                 std::to_string(o.signal_lead) +
                                 ": the warning would come before the task starts");
  return o;
}

std::optional<long> slurm_time_seconds(const std::string& time) {
  if (time == "INFINITE" || time == "UNLIMITED") return std::nullopt;
  // minutes | MM:SS | HH:MM:SS | D-HH | D-HH:MM | D-HH:MM:SS
  long days = 0;
  std::string rest = time;
  const auto dash = time.find('-');
  if (dash != std::string::npos) {
    days = std::stol(time.substr(0, dash));
    rest = time.substr(dash + 1);
  }
  std::vector<long> parts;
  std::stringstream ss(rest);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(std::stol(p));
  long seconds = 0;
  if (dash != std::string::npos) {
    const long h = parts.size() > 0 ? parts[0] : 0, m = parts.size() > 1 ? parts[1] : 0,
               sec = parts.size() > 2 ? parts[2] : 0;
    seconds = ((days * 24 + h) * 60 + m) * 60 + sec;
  } else if (parts.size() == 1) {
    seconds = parts[0] * 60;
  } else if (parts.size() == 2) {
    seconds = parts[0] * 60 + parts[1];
  } else {
    seconds = (parts[0] * 60 + parts[1]) * 60 + parts[2];
  }
  return seconds;
}

std::string array_spec(const std::vector<int>& trials) {
  SACHER_CHECK(!trials.empty(), "a Slurm job array needs at least one trial");
  std::vector<int> sorted = trials;
  std::sort(sorted.begin(), sorted.end());
  SACHER_CHECK(sorted.front() >= 0, "trial indices must be >= 0, got " << sorted.front());
  SACHER_CHECK(
      std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end(),
      "trial index " << *std::adjacent_find(sorted.begin(), sorted.end()) << " is listed twice");
  std::string out;
  for (size_t i = 0; i < sorted.size();) {
    size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(sorted[i]);
    if (j > i) out += "-" + std::to_string(sorted[j]);
    i = j + 1;
  }
  return out;
}

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

std::string make_batch_script(const SlurmOptions& options, const std::string& sacher_exe,
                              const std::string& run_dir, int n_trials, int threads_per_trial) {
  return make_batch_script(options, sacher_exe, run_dir, first_trials(n_trials), threads_per_trial);
}

std::string make_batch_script(const SlurmOptions& options, const std::string& sacher_exe,
                              const std::string& run_dir, const std::vector<int>& trials,
                              int threads_per_trial) {
  SACHER_CHECK(threads_per_trial >= 1, "threads per trial must be >= 1, got " << threads_per_trial);
  SACHER_CHECK(options.cpus_per_task >= 1,
               "Slurm cpus_per_task must be >= 1, got " << options.cpus_per_task);
  const std::string exe = absolute_path(sacher_exe, "the sacher executable");
  const std::string dir = absolute_path(run_dir, "the run folder");
  // '%' would be read as a Slurm file name pattern in --output.
  SACHER_CHECK(fits_directive(dir) && dir.find('%') == std::string::npos,
               dir << ": a run folder for Slurm must not contain quotes, backslashes, '%' or "
                      "line breaks (it appears in an #SBATCH line)");
  const std::string job_name =
      options.job_name.empty() ? "sacher-" + fs::path(dir).filename().string() : options.job_name;
  SACHER_CHECK(
      fits_directive(job_name),
      "Slurm job name '" << job_name << "' must not contain quotes, backslashes or line breaks");

  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Slurm job array of a sacher run: array task k runs trial k of the run folder.\n"
    << "#SBATCH --job-name=\"" << job_name << "\"\n"
    << "#SBATCH --array=" << array_spec(trials) << "\n"
    << "#SBATCH --cpus-per-task=" << options.cpus_per_task << "\n"
    << "#SBATCH --mem=" << options.mem << "\n"
    << "#SBATCH --time=" << options.time << "\n";
  if (options.signal_lead > 0) {
    s << "#SBATCH --signal=B:USR1@" << options.signal_lead << "\n"
      << "#SBATCH --requeue\n"
      << "#SBATCH --open-mode=append\n";  // a requeued task's log keeps every attempt
  }
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.account.empty()) s << "#SBATCH --account=" << options.account << "\n";
  s << "#SBATCH --output=\"" << run_folder::slurm_dir(dir) << "/%A_%a.out\"\n";
  for (const auto& line : options.extra_lines) {
    SACHER_CHECK(line.find_first_of("\n\r") == std::string::npos,
                 "Slurm extra line '" << line << "' contains a line break");
    s << line << "\n";
  }
  s << "set -euo pipefail\n"
    << "export OMP_NUM_THREADS=" << threads_per_trial << "\n";
  if (options.signal_lead == 0) {
    s << "exec " << shell_quote(exe) << " run-trial " << shell_quote(dir)
      << " --trial \"$SLURM_ARRAY_TASK_ID\"\n";
    return s.str();
  }
  // The trial runs beside this shell, which passes Slurm's warning (USR1) and preemption
  // (TERM) on; a trial stopped that way keeps its checkpoint and exits 75, and the task
  // requeues itself to go on from it, at most max_requeues times.
  s << shell_quote(exe) << " run-trial " << shell_quote(dir)
    << " --trial \"$SLURM_ARRAY_TASK_ID\" &\n"
    << "trial=$!\n"
    << "trap 'kill -USR1 \"$trial\" 2>/dev/null || true' USR1\n"
    << "trap 'kill -TERM \"$trial\" 2>/dev/null || true' TERM\n"
    << "rc=0\n"
    << "wait \"$trial\" || rc=$?\n"
    << "while kill -0 \"$trial\" 2>/dev/null; do rc=0; wait \"$trial\" || rc=$?; done\n"
    << "if [ \"$rc\" -eq 75 ] && [ \"${SLURM_RESTART_COUNT:-0}\" -lt " << options.max_requeues
    << " ]; then\n"
    << "  echo \"sacher: trial $SLURM_ARRAY_TASK_ID stopped with its checkpoint; requeueing "
       "(restart "
       "${SLURM_RESTART_COUNT:-0})\"\n"
    << "  scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"\n"
    << "fi\n"
    << "exit \"$rc\"\n";
  return s.str();
}

std::string submit_batch_script(const SlurmOptions& options, const std::string& script_path) {
  const std::string sbatch = find_executable(options.sbatch);
  SACHER_CHECK(!sbatch.empty(), "sbatch not found ('"
                                    << options.sbatch
                                    << (options.sbatch.find('/') == std::string::npos
                                            ? "' is not on PATH"
                                            : "' is missing or not executable")
                                    << "): install Slurm or use --launcher local");
  SACHER_CHECK(core::path_exists(script_path), script_path << ": the batch script does not exist");
  const CommandResult r = run_command(sbatch, {"--parsable", script_path});
  SACHER_CHECK(r.exit_status == 0,
               "sbatch refused the job "
                   << script_path << " (" << (r.signaled ? "killed by signal " : "exit status ")
                   << (r.signaled ? r.exit_status - 128 : r.exit_status) << "): " << trim(r.err));
  // --parsable prints "<job id>" or "<job id>;<cluster>".
  const std::string first_line = trim(r.out.substr(0, r.out.find('\n')));
  const std::string job_id = first_line.substr(0, first_line.find(';'));
  SACHER_CHECK(!job_id.empty() && job_id.find_first_not_of("0123456789") == std::string::npos,
               "sbatch accepted " << script_path << " but printed no job id (stdout: '"
                                  << trim(r.out) << "', stderr: '" << trim(r.err) << "')");
  return job_id;
}

std::string launch_slurm(const SlurmOptions& options, const std::string& sacher_exe,
                         const std::string& run_dir, int n_trials, int threads_per_trial,
                         bool dry_run, std::ostream& out) {
  return launch_slurm(options, sacher_exe, run_dir, first_trials(n_trials), threads_per_trial,
                      dry_run, out);
}

std::string launch_slurm(const SlurmOptions& options, const std::string& sacher_exe,
                         const std::string& run_dir, const std::vector<int>& trials,
                         int threads_per_trial, bool dry_run, std::ostream& out) {
  const std::string script =
      make_batch_script(options, sacher_exe, run_dir, trials, threads_per_trial);
  const std::string slurm_dir = run_folder::slurm_dir(absolute_path(run_dir, "the run folder"));
  const std::string script_path = slurm_dir + "/job.sh";
  if (dry_run) {
    out << "# dry run: would write " << script_path << " and submit it with '" << options.sbatch
        << " --parsable':\n"
        << script;
    return "";
  }
  core::make_dirs(slurm_dir);
  core::write_file_atomic(script_path, script);
  ::chmod(script_path.c_str(), 0755);
  const std::string job_id = submit_batch_script(options, script_path);
  core::write_file_atomic(slurm_dir + "/job_id", job_id + "\n");
  out << "Submitted Slurm job array " << job_id << " (" << trials.size() << " task"
      << (trials.size() == 1 ? "" : "s") << ", script " << script_path << ")\n"
      << "Follow it with: squeue -j " << job_id << "   task logs: " << slurm_dir << "/" << job_id
      << "_<trial>.out\n";
  return job_id;
}

std::string read_slurm_job_id(const std::string& run_dir) {
  const std::string path = run_folder::slurm_job_id(run_dir);
  SACHER_CHECK(core::path_exists(path),
               path << ": no Slurm job id (the run was not submitted with --launcher slurm)");
  const std::string job_id = trim(core::read_file(path));
  SACHER_CHECK(!job_id.empty() && job_id.find_first_not_of("0123456789") == std::string::npos,
               path << ": expected a Slurm job id, got '" << job_id << "'");
  return job_id;
}

std::optional<std::vector<SlurmTaskState>> squeue_states(const SlurmOptions& options,
                                                         const std::string& job_id) {
  SACHER_CHECK(!job_id.empty() && job_id.find_first_not_of("0123456789") == std::string::npos,
               "expected a numeric Slurm job id, got '" << job_id << "'");
  const std::string squeue = find_executable(squeue_command(options));
  if (squeue.empty()) return std::nullopt;
  CommandResult r;
  try {
    r = run_command(squeue, {"-h", "-r", "--jobs=" + job_id, "-o", "%i %T"});
  } catch (const core::Error&) {
    return std::nullopt;
  }
  // A job purged from the controller's memory after it finished is "invalid".
  if (r.exit_status != 0)
    return r.err.find("Invalid job id") != std::string::npos
               ? std::optional<std::vector<SlurmTaskState>>(std::vector<SlurmTaskState>{})
               : std::nullopt;
  std::vector<SlurmTaskState> tasks;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    SlurmTaskState t;
    if (fields >> t.task >> t.state) tasks.push_back(t);
  }
  return tasks;
}

std::string summarize_states(const std::vector<SlurmTaskState>& tasks) {
  std::vector<std::string> order;
  std::map<std::string, int> counts;
  for (const auto& t : tasks)
    if (counts[t.state]++ == 0) order.push_back(t.state);
  std::string out;
  for (const auto& state : order)
    out += (out.empty() ? "" : ", ") + std::to_string(counts[state]) + " " + state;
  return out.empty() ? "no tasks" : out;
}

}  // namespace sacher::experiments
