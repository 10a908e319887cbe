// Slurm launcher: options, batch script, submission through fake sbatch/squeue programs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "sacher/core/check.h"
#include "sacher/core/config.h"
#include "sacher/core/files.h"
#include "sacher/experiments/slurm.h"

namespace sacher::experiments {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool has_line(const std::string& text, const std::string& line) {
  for (const auto& l : lines_of(text))
    if (l == line) return true;
  return false;
}

size_t line_index(const std::string& text, const std::string& line) {
  const auto lines = lines_of(text);
  for (size_t i = 0; i < lines.size(); ++i)
    if (lines[i] == line) return i;
  return std::string::npos;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "(no error)";
}

// A fresh temporary folder, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "sacher_slurm_test.XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Writes an executable shell script.
std::string write_program(const std::string& path, const std::string& body) {
  core::write_file_atomic(path, "#!/bin/sh\n" + body);
  ::chmod(path.c_str(), 0755);
  return path;
}

SlurmOptions load(const std::string& yaml) {
  auto config = core::Config::from_string(yaml, "exp.yaml");
  auto node = config.child("launcher").child("slurm");
  SlurmOptions o = load_slurm_options(node);
  config.finish();
  return o;
}

TEST(SlurmOptionsTest, DefaultsWhenAbsent) {
  const SlurmOptions o = load("launcher: {}\n");
  EXPECT_EQ(o.cpus_per_task, 1);
  EXPECT_EQ(o.mem, "2G");
  EXPECT_EQ(o.time, "24:00:00");
  EXPECT_EQ(o.partition, "");
  EXPECT_EQ(o.account, "");
  EXPECT_TRUE(o.extra_lines.empty());
  EXPECT_EQ(o.sbatch, "sbatch");
  EXPECT_EQ(o.job_name, "");
}

TEST(SlurmOptionsTest, ReadsEveryKey) {
  const SlurmOptions o = load(
      "launcher:\n"
      "  slurm:\n"
      "    cpus_per_task: 4\n"
      "    mem: 4096\n"
      "    time: 2-12:00:00\n"
      "    partition: gpu,cpu\n"
      "    account: rl-lab\n"
      "    extra_lines: ['#SBATCH --qos=high', 'module load gcc']\n"
      "    sbatch: /opt/slurm/bin/sbatch\n"
      "    job_name: fig 2\n");
  EXPECT_EQ(o.cpus_per_task, 4);
  EXPECT_EQ(o.mem, "4096");
  EXPECT_EQ(o.time, "2-12:00:00");
  EXPECT_EQ(o.partition, "gpu,cpu");
  EXPECT_EQ(o.account, "rl-lab");
  EXPECT_EQ(o.extra_lines, (std::vector<std::string>{"#SBATCH --qos=high", "module load gcc"}));
  EXPECT_EQ(o.sbatch, "/opt/slurm/bin/sbatch");
  EXPECT_EQ(o.job_name, "fig 2");
}

TEST(SlurmOptionsTest, AcceptsSlurmTimeFormats) {
  for (const char* t : {"30", "30:00", "1:00:00", "3-0", "3-12:30", "3-12:30:00", "INFINITE"})
    EXPECT_EQ(load(std::string("launcher: {slurm: {time: '") + t + "'}}\n").time, t);
}

TEST(SlurmOptionsTest, BadValuesNameTheKey) {
  const auto bad = [](const std::string& slurm_yaml) {
    return error_of([&] { load("launcher:\n  slurm:\n" + slurm_yaml); });
  };
  std::string e = bad("    cpus_per_task: 0\n");
  EXPECT_NE(e.find("exp.yaml:3: launcher.slurm.cpus_per_task"), std::string::npos) << e;
  EXPECT_NE(e.find(">= 1"), std::string::npos) << e;
  e = bad("    mem: 2 GB\n");
  EXPECT_NE(e.find("launcher.slurm.mem"), std::string::npos) << e;
  EXPECT_NE(e.find("memory size"), std::string::npos) << e;
  e = bad("    time: one day\n");
  EXPECT_NE(e.find("launcher.slurm.time"), std::string::npos) << e;
  e = bad("    partition: 'debug; rm -rf'\n");
  EXPECT_NE(e.find("launcher.slurm.partition"), std::string::npos) << e;
  e = bad("    account: 'a b'\n");
  EXPECT_NE(e.find("launcher.slurm.account"), std::string::npos) << e;
  e = bad("    extra_lines: '#SBATCH --qos=high'\n");
  EXPECT_NE(e.find("launcher.slurm.extra_lines"), std::string::npos) << e;
  EXPECT_NE(e.find("list"), std::string::npos) << e;
  e = bad("    extra_lines: [\"a\\nb\"]\n");
  EXPECT_NE(e.find("launcher.slurm.extra_lines"), std::string::npos) << e;
  e = bad("    job_name: 'say \"hi\"'\n");
  EXPECT_NE(e.find("launcher.slurm.job_name"), std::string::npos) << e;
  e = bad("    sbatch: ''\n");
  EXPECT_NE(e.find("launcher.slurm.sbatch"), std::string::npos) << e;
  e = bad("    memory: 2G\n");
  EXPECT_NE(e.find("launcher.slurm.memory: unknown key"), std::string::npos) << e;
}

TEST(SlurmScriptTest, ArraySpecMergesRanges) {
  EXPECT_EQ(array_spec({0}), "0");
  EXPECT_EQ(array_spec({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(array_spec({8, 7, 5, 2, 0, 1}), "0-2,5,7-8");
  EXPECT_NE(error_of([] { array_spec({}); }).find("at least one trial"), std::string::npos);
  EXPECT_NE(error_of([] { array_spec({1, 1}); }).find("listed twice"), std::string::npos);
  EXPECT_NE(error_of([] { array_spec({-1, 0}); }).find(">= 0"), std::string::npos);
}

TEST(SlurmScriptTest, LinesForDefaultOptions) {
  const std::string s =
      make_batch_script(SlurmOptions{}, "/opt/sacher/bin/sacher", "/data/runs/fig2", 12, 1);
  const auto lines = lines_of(s);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "#!/bin/bash");
  EXPECT_TRUE(has_line(s, "#SBATCH --job-name=\"sacher-fig2\""));
  EXPECT_TRUE(has_line(s, "#SBATCH --array=0-11"));
  EXPECT_TRUE(has_line(s, "#SBATCH --cpus-per-task=1"));
  EXPECT_TRUE(has_line(s, "#SBATCH --mem=2G"));
  EXPECT_TRUE(has_line(s, "#SBATCH --time=24:00:00"));
  EXPECT_TRUE(has_line(s, "#SBATCH --output=\"/data/runs/fig2/slurm/%A_%a.out\""));
  EXPECT_TRUE(has_line(s, "set -euo pipefail"));
  EXPECT_TRUE(has_line(s, "export OMP_NUM_THREADS=1"));
  // Slurm warns 120 s before the limit; the task requeues itself while under the cap.
  EXPECT_TRUE(has_line(s, "#SBATCH --signal=B:USR1@120"));
  EXPECT_TRUE(has_line(s, "#SBATCH --requeue"));
  EXPECT_TRUE(has_line(
      s,
      "'/opt/sacher/bin/sacher' run-trial '/data/runs/fig2' --trial \"$SLURM_ARRAY_TASK_ID\" &"));
  EXPECT_TRUE(
      has_line(s, "if [ \"$rc\" -eq 75 ] && [ \"${SLURM_RESTART_COUNT:-0}\" -lt 20 ]; then"));
  EXPECT_EQ(lines.back(), "exit \"$rc\"");
  // Without the warning signal the trial is the batch shell itself, as before.
  SlurmOptions plain;
  plain.signal_lead = 0;
  const std::string p =
      make_batch_script(plain, "/opt/sacher/bin/sacher", "/data/runs/fig2", 12, 1);
  EXPECT_EQ(
      lines_of(p).back(),
      "exec '/opt/sacher/bin/sacher' run-trial '/data/runs/fig2' --trial \"$SLURM_ARRAY_TASK_ID\"");
  EXPECT_EQ(p.find("--signal"), std::string::npos);
  EXPECT_EQ(p.find("--requeue"), std::string::npos);
  EXPECT_EQ(s.find("--partition"), std::string::npos);
  EXPECT_EQ(s.find("--account"), std::string::npos);
  // sbatch reads #SBATCH lines only before the first command.
  EXPECT_LT(line_index(s, "#SBATCH --output=\"/data/runs/fig2/slurm/%A_%a.out\""),
            line_index(s, "set -euo pipefail"));
}

TEST(SlurmScriptTest, SetOptionsAndExtraLines) {
  SlurmOptions o;
  o.cpus_per_task = 3;
  o.mem = "8G";
  o.time = "2-00:00:00";
  o.partition = "long";
  o.account = "rl";
  o.job_name = "paper fig 2";
  o.extra_lines = {"#SBATCH --qos=high", "module load gcc"};
  const std::string s = make_batch_script(o, "/bin/sacher", "/runs/x", {1, 2, 3, 6}, 3);
  EXPECT_TRUE(has_line(s, "#SBATCH --job-name=\"paper fig 2\""));
  EXPECT_TRUE(has_line(s, "#SBATCH --array=1-3,6"));
  EXPECT_TRUE(has_line(s, "#SBATCH --cpus-per-task=3"));
  EXPECT_TRUE(has_line(s, "#SBATCH --mem=8G"));
  EXPECT_TRUE(has_line(s, "#SBATCH --time=2-00:00:00"));
  EXPECT_TRUE(has_line(s, "#SBATCH --partition=long"));
  EXPECT_TRUE(has_line(s, "#SBATCH --account=rl"));
  EXPECT_TRUE(has_line(s, "export OMP_NUM_THREADS=3"));
  const size_t qos = line_index(s, "#SBATCH --qos=high");
  const size_t module = line_index(s, "module load gcc");
  ASSERT_NE(qos, std::string::npos);
  EXPECT_EQ(module, qos + 1);
  EXPECT_GT(qos, line_index(s, "#SBATCH --output=\"/runs/x/slurm/%A_%a.out\""));
  EXPECT_LT(module, line_index(s, "set -euo pipefail"));
}

TEST(SlurmScriptTest, RelativePathsBecomeAbsolute) {
  const std::string s = make_batch_script(SlurmOptions{}, "build/sacher", "runs/a/", 2, 1);
  const std::string cwd = fs::current_path().string();
  EXPECT_TRUE(has_line(s, "#SBATCH --output=\"" + cwd + "/runs/a/slurm/%A_%a.out\""));
  EXPECT_NE(s.find("'" + cwd + "/build/sacher' run-trial '" + cwd + "/runs/a' --trial"),
            std::string::npos);
}

TEST(SlurmScriptTest, RejectsBadInput) {
  const SlurmOptions o;
  EXPECT_NE(
      error_of([&] { make_batch_script(o, "/s", "/runs/x", 0, 1); }).find("at least one trial"),
      std::string::npos);
  EXPECT_NE(
      error_of([&] { make_batch_script(o, "/s", "/runs/x", 2, 0); }).find("threads per trial"),
      std::string::npos);
  EXPECT_NE(error_of([&] { make_batch_script(o, "/s", "/runs/100%", 2, 1); }).find("'%'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { make_batch_script(o, "/s", "/runs/a\"b", 2, 1); }).find("quotes"),
            std::string::npos);
}

// The script run by bash passes a path with spaces and quotes intact to the program.
TEST(SlurmScriptTest, QuotedPathsSurviveBash) {
  TempDir tmp;
  const std::string dir = tmp.path() + "/run dir/it's";
  fs::create_directories(dir);
  const std::string args_file = tmp.path() + "/args";
  const std::string exe =
      write_program(tmp.path() + "/fake sacher",
                    "for a in \"$@\"; do printf '%s\\n' \"$a\"; done > '" + args_file +
                        "'\n"
                        "echo \"threads=$OMP_NUM_THREADS\" >> '" +
                        args_file + "'\n");
  const std::string s = make_batch_script(SlurmOptions{}, exe, dir, 4, 2);
  EXPECT_TRUE(has_line(s, "#SBATCH --output=\"" + dir + "/slurm/%A_%a.out\""));
  EXPECT_NE(s.find("run-trial '" + tmp.path() + "/run dir/it'\\''s' --trial"), std::string::npos);
  const std::string script = tmp.path() + "/job.sh";
  core::write_file_atomic(script, s);
  const std::string command = "SLURM_ARRAY_TASK_ID=3 bash " + shell_quote(script);
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(lines_of(core::read_file(args_file)),
            (std::vector<std::string>{"run-trial", dir, "--trial", "3", "threads=2"}));
}

// The batch script run by bash with a fake trial and a fake scontrol on PATH.
std::string requeue_calls(const std::string& trial_body, int restart_count, int* exit_code,
                          bool send_usr1 = false) {
  TempDir tmp;
  const std::string log = tmp.path() + "/scontrol.log";
  fs::create_directories(tmp.path() + "/bin");
  write_program(tmp.path() + "/bin/scontrol", "echo \"$@\" >> '" + log + "'\n");
  const std::string exe = write_program(tmp.path() + "/fake sacher", trial_body);
  SlurmOptions o;
  o.max_requeues = 3;
  const std::string script = tmp.path() + "/job.sh";
  core::write_file_atomic(script, make_batch_script(o, exe, tmp.path() + "/run", 4, 1));
  std::string command =
      "PATH=" + shell_quote(tmp.path() + "/bin") + ":$PATH SLURM_ARRAY_JOB_ID=77 " +
      "SLURM_ARRAY_TASK_ID=2 SLURM_RESTART_COUNT=" + std::to_string(restart_count) + " bash " +
      shell_quote(script) + " > /dev/null";
  if (send_usr1)
    command = "(" + command + ") & job=$!; sleep 0.5; pkill -USR1 -f " +
              shell_quote("^bash " + script) + "; wait $job";
  const int rc = std::system(command.c_str());
  *exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return fs::exists(log) ? core::read_file(log) : "";
}

TEST(SlurmScriptTest, AStoppedTrialRequeuesItsTaskUpToTheCap) {
  int rc = 0;
  EXPECT_EQ(requeue_calls("exit 75\n", 0, &rc), "requeue 77_2\n");
  EXPECT_EQ(rc, 75);
  EXPECT_EQ(requeue_calls("exit 75\n", 3, &rc), "");  // the cap
  EXPECT_EQ(requeue_calls("exit 0\n", 0, &rc), "");   // done
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(requeue_calls("exit 1\n", 0, &rc), "");  // failed: not retried
  EXPECT_EQ(rc, 1);
  // Slurm's warning reaches the trial, which stops with its checkpoint (75): requeued.
  EXPECT_EQ(requeue_calls("trap 'exit 75' USR1\nfor i in $(seq 100); do sleep 0.05; done\nexit 0\n",
                          1, &rc, true),
            "requeue 77_2\n");
  EXPECT_EQ(rc, 75);
}

TEST(SlurmOptionsTest, SignalLeadAndRequeueCap) {
  EXPECT_EQ(slurm_time_seconds("30"), 1800);
  EXPECT_EQ(slurm_time_seconds("1:30"), 90);
  EXPECT_EQ(slurm_time_seconds("1:00:00"), 3600);
  EXPECT_EQ(slurm_time_seconds("2-12"), 216000);
  EXPECT_EQ(slurm_time_seconds("1-0:01:05"), 86465);
  EXPECT_EQ(slurm_time_seconds("INFINITE"), std::nullopt);
  const SlurmOptions o =
      load("launcher: {slurm: {time: '10', signal_lead: 60, max_requeues: 2}}\n");
  EXPECT_EQ(o.signal_lead, 60);
  EXPECT_EQ(o.max_requeues, 2);
  std::string e = error_of([] { load("launcher: {slurm: {max_requeues: -1}}\n"); });
  EXPECT_NE(e.find("launcher.slurm.max_requeues: expected a value >= 0, got -1"), std::string::npos)
      << e;
  e = error_of([] { load("launcher: {slurm: {time: '1', signal_lead: 90}}\n"); });
  EXPECT_NE(e.find("launcher.slurm.signal_lead: expected fewer seconds than the time limit (1 = 60 "
                   "s), got 90"),
            std::string::npos)
      << e;
}

TEST(SlurmScriptTest, ShellQuote) {
  EXPECT_EQ(shell_quote("plain"), "'plain'");
  EXPECT_EQ(shell_quote("a b's"), "'a b'\\''s'");
  EXPECT_EQ(shell_quote(""), "''");
}

TEST(SlurmSubmitTest, ReturnsTheJobId) {
  TempDir tmp;
  const std::string args_file = tmp.path() + "/args";
  SlurmOptions o;
  o.sbatch =
      write_program(tmp.path() + "/sbatch", "printf '%s\\n' \"$@\" > '" + args_file +
                                                "'\n"
                                                "echo 'sbatch: warning: something harmless' >&2\n"
                                                "echo 4242\n");
  const std::string script = tmp.path() + "/job.sh";
  core::write_file_atomic(script, "#!/bin/bash\n");
  EXPECT_EQ(submit_batch_script(o, script), "4242");
  EXPECT_EQ(lines_of(core::read_file(args_file)), (std::vector<std::string>{"--parsable", script}));
}

TEST(SlurmSubmitTest, JobIdWithClusterName) {
  TempDir tmp;
  SlurmOptions o;
  o.sbatch = write_program(tmp.path() + "/sbatch", "echo '977;cluster-a'\n");
  const std::string script = tmp.path() + "/job.sh";
  core::write_file_atomic(script, "#!/bin/bash\n");
  EXPECT_EQ(submit_batch_script(o, script), "977");
}

TEST(SlurmSubmitTest, RefusalPassesStderrOn) {
  TempDir tmp;
  SlurmOptions o;
  o.sbatch = write_program(
      tmp.path() + "/sbatch",
      "echo 'sbatch: error: Batch job submission failed: Invalid account' >&2\nexit 1\n");
  const std::string script = tmp.path() + "/job.sh";
  core::write_file_atomic(script, "#!/bin/bash\n");
  const std::string e = error_of([&] { submit_batch_script(o, script); });
  EXPECT_NE(e.find("sbatch: error: Batch job submission failed: Invalid account"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("exit status 1"), std::string::npos) << e;
}

TEST(SlurmSubmitTest, NoJobIdIsAnError) {
  TempDir tmp;
  SlurmOptions o;
  o.sbatch = write_program(tmp.path() + "/sbatch", "echo 'Submitted batch job'\n");
  const std::string script = tmp.path() + "/job.sh";
  core::write_file_atomic(script, "#!/bin/bash\n");
  const std::string e = error_of([&] { submit_batch_script(o, script); });
  EXPECT_NE(e.find("printed no job id"), std::string::npos) << e;
}

TEST(SlurmSubmitTest, MissingSbatch) {
  TempDir tmp;
  const std::string script = tmp.path() + "/job.sh";
  core::write_file_atomic(script, "#!/bin/bash\n");
  SlurmOptions o;
  o.sbatch = tmp.path() + "/no/sbatch";
  std::string e = error_of([&] { submit_batch_script(o, script); });
  EXPECT_NE(e.find("sbatch not found"), std::string::npos) << e;
  EXPECT_NE(e.find("install Slurm or use --launcher local"), std::string::npos) << e;
  o.sbatch = "sacher-test-no-such-sbatch";
  e = error_of([&] { submit_batch_script(o, script); });
  EXPECT_NE(e.find("sbatch not found"), std::string::npos) << e;
  EXPECT_NE(e.find("not on PATH"), std::string::npos) << e;
}

TEST(SlurmLaunchTest, WritesScriptAndJobId) {
  TempDir tmp;
  const std::string run_dir = tmp.path() + "/run";
  SlurmOptions o;
  o.sbatch = write_program(tmp.path() + "/sbatch",
                           "cp \"$2\" '" + tmp.path() + "/submitted.sh'\necho 31\n");
  std::ostringstream out;
  EXPECT_EQ(launch_slurm(o, "/bin/sacher", run_dir, 3, 1, false, out), "31");
  const std::string script = core::read_file(run_dir + "/slurm/job.sh");
  EXPECT_EQ(script, make_batch_script(o, "/bin/sacher", run_dir, 3, 1));
  EXPECT_EQ(core::read_file(tmp.path() + "/submitted.sh"), script);
  EXPECT_EQ(core::read_file(run_dir + "/slurm/job_id"), "31\n");
  EXPECT_EQ(read_slurm_job_id(run_dir), "31");
  EXPECT_NE(out.str().find("Submitted Slurm job array 31 (3 tasks"), std::string::npos)
      << out.str();
}

TEST(SlurmLaunchTest, DryRunPrintsAndSubmitsNothing) {
  TempDir tmp;
  const std::string run_dir = tmp.path() + "/run";
  const std::string marker = tmp.path() + "/called";
  SlurmOptions o;
  o.sbatch = write_program(tmp.path() + "/sbatch", "touch '" + marker + "'\necho 1\n");
  std::ostringstream out;
  EXPECT_EQ(launch_slurm(o, "/bin/sacher", run_dir, {0, 2}, 1, true, out), "");
  EXPECT_NE(out.str().find(make_batch_script(o, "/bin/sacher", run_dir, {0, 2}, 1)),
            std::string::npos);
  EXPECT_NE(out.str().find("#SBATCH --array=0,2"), std::string::npos);
  EXPECT_FALSE(core::path_exists(marker));
  EXPECT_FALSE(core::path_exists(run_dir));
}

TEST(SlurmLaunchTest, MissingJobIdFile) {
  TempDir tmp;
  const std::string e = error_of([&] { read_slurm_job_id(tmp.path()); });
  EXPECT_NE(e.find("no Slurm job id"), std::string::npos) << e;
}

TEST(SlurmQueueTest, ParsesSqueueBesideSbatch) {
  TempDir tmp;
  const std::string args_file = tmp.path() + "/args";
  SlurmOptions o;
  o.sbatch = tmp.path() + "/sbatch";  // squeue is looked up in the same folder
  write_program(tmp.path() + "/squeue",
                "printf '%s\\n' \"$@\" > '" + args_file +
                    "'\n"
                    "printf '55_0 RUNNING\\n55_1 RUNNING\\n55_2 PENDING\\n'\n");
  const auto tasks = squeue_states(o, "55");
  ASSERT_TRUE(tasks.has_value());
  ASSERT_EQ(tasks->size(), 3u);
  EXPECT_EQ((*tasks)[0].task, "55_0");
  EXPECT_EQ((*tasks)[2].state, "PENDING");
  EXPECT_EQ(summarize_states(*tasks), "2 RUNNING, 1 PENDING");
  EXPECT_EQ(lines_of(core::read_file(args_file)),
            (std::vector<std::string>{"-h", "-r", "--jobs=55", "-o", "%i %T"}));
}

TEST(SlurmQueueTest, FinishedAndPurgedJobsAreEmpty) {
  TempDir tmp;
  SlurmOptions o;
  o.sbatch = tmp.path() + "/sbatch";
  write_program(tmp.path() + "/squeue", "exit 0\n");
  auto tasks = squeue_states(o, "55");
  ASSERT_TRUE(tasks.has_value());
  EXPECT_TRUE(tasks->empty());
  EXPECT_EQ(summarize_states(*tasks), "no tasks");
  write_program(tmp.path() + "/squeue",
                "echo 'slurm_load_jobs error: Invalid job id specified' >&2\nexit 1\n");
  tasks = squeue_states(o, "55");
  ASSERT_TRUE(tasks.has_value());
  EXPECT_TRUE(tasks->empty());
}

TEST(SlurmQueueTest, MissingOrFailingSqueue) {
  TempDir tmp;
  SlurmOptions o;
  o.sbatch = tmp.path() + "/sbatch";
  EXPECT_FALSE(squeue_states(o, "55").has_value());
  write_program(tmp.path() + "/squeue",
                "echo 'squeue: error: Unable to contact slurm controller' >&2\nexit 1\n");
  EXPECT_FALSE(squeue_states(o, "55").has_value());
  EXPECT_NE(error_of([&] { squeue_states(o, "55; rm"); }).find("numeric Slurm job id"),
            std::string::npos);
}

}  // namespace
}  // namespace sacher::experiments
