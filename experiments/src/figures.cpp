// The figure scripts the report, compare and tracking stages call (scripts/*.py).
#include <cstdlib>

#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/experiments/report.h"

#ifndef SACHER_SOURCE_DIR
#define SACHER_SOURCE_DIR "."
#endif

namespace sacher::experiments {

std::string python_command() {
  if (const char* p = std::getenv("SACHER_PYTHON")) return p;
  if (core::path_exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

std::string scripts_dir() {
  if (const char* p = std::getenv("SACHER_SCRIPTS_DIR")) return p;
  return std::string(SACHER_SOURCE_DIR) + "/scripts";
}

void run_figure_script(const std::string& script, const std::vector<std::string>& args) {
  std::string cmd = python_command() + " '" + scripts_dir() + "/" + script + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " > /dev/null";
  const int rc = std::system(cmd.c_str());
  SACHER_CHECK(rc == 0, "figure script failed (exit " << rc << "): " << cmd);
}

}  // namespace sacher::experiments
