#include "sacher/core/check.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace sacher::core::detail {

namespace {
const char* short_path(const char* file) {
  // Keep the path from the project's top folder on, not the build machine's prefix.
  const char* best = nullptr;
  for (const char* top :
       {"/core/", "/envs/", "/agents/", "/control/", "/experiments/", "/tests/", "/bench/"}) {
    const char* at = std::strstr(file, top);
    if (at && (!best || at < best)) best = at;
  }
  return best ? best + 1 : file;
}
}  // namespace

void throw_error(const char* file, int line, const std::string& message) {
  throw Error(message + " [at " + short_path(file) + ":" + std::to_string(line) + "]");
}

void abort_invariant(const char* file, int line, const char* condition,
                     const std::string& message) {
  std::fprintf(stderr, "sacher: internal error at %s:%d: %s (%s)\n", short_path(file), line,
               message.c_str(), condition);
  std::abort();
}

}  // namespace sacher::core::detail
