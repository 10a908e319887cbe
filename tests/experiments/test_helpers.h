#pragma once
// Shared helpers of the experiment tests: temp folders and progress.csv comparison.
#include <filesystem>
#include <string>

#include "sacher/core/csv.h"

namespace sacher::experiments::testing {

inline std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sacher_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

/// The last eval_success of a progress.csv.
inline double last_eval_success(const std::string& progress_csv) {
  const auto table = core::read_csv(progress_csv);
  return table.rows.back()[table.column("eval_success")];
}

}  // namespace sacher::experiments::testing
