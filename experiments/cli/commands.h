#pragma once
// The subcommands of the `sacher` program, one file each: every add_* function declares its
// subcommand's options on `app` and a callback that runs it (a function of the library) and
// leaves the process's exit status in `exit_code`.
#include <CLI/CLI.hpp>

namespace sacher::cli {

void add_run(CLI::App& app, int& exit_code);        // run.cpp: trials, report, tracking
void add_run_trial(CLI::App& app, int& exit_code);  // run.cpp: one trial (used by run)
void add_config(CLI::App& app, int& exit_code);     // config.cpp
void add_status(CLI::App& app, int& exit_code);     // status.cpp
void add_report(CLI::App& app, int& exit_code);     // report.cpp
void add_compare(CLI::App& app, int& exit_code);    // compare.cpp
void add_eval(CLI::App& app, int& exit_code);       // eval.cpp
void add_track(CLI::App& app, int& exit_code);      // track.cpp

}  // namespace sacher::cli
