#pragma once
// Named points where a test may kill the process, to prove that a kill at that exact moment
// loses nothing (the kill-torture test, scripts/ci_kill_test.sh). With the environment variable
// SACHER_FAILPOINT=<name>:<n>, the n-th time the process passes failpoint("<name>") it sends
// itself SIGKILL; without it (always, outside that test) a failpoint is a string compare.
//
// Points: checkpoint_commit (a checkpoint's folder renamed, `latest` not yet rewritten),
// final_export (the last epoch's checkpoint written, its policy.pt not yet), heldout_write
// (heldout.csv written, heldout.yaml not yet), trial_end (the last epoch done, the trial not
// yet marked done), report_write (summary.csv written, summary.md not yet).
#include <string_view>

namespace sacher::core {

/// Kills the process here when SACHER_FAILPOINT names this point and this is its n-th pass.
void failpoint(std::string_view name);

}  // namespace sacher::core
