#include "sacher/core/failpoint.h"

#include <signal.h>

#include <cstdlib>
#include <string>

namespace sacher::core {

void failpoint(std::string_view name) {
  static const std::string spec = [] {
    const char* v = std::getenv("SACHER_FAILPOINT");
    return std::string(v ? v : "");
  }();
  if (spec.empty()) return;
  const auto colon = spec.rfind(':');
  const std::string_view wanted = std::string_view(spec).substr(0, colon);
  if (wanted != name) return;
  static int passes = 0;
  const int n = colon == std::string::npos ? 1 : std::atoi(spec.c_str() + colon + 1);
  if (++passes == n) ::raise(SIGKILL);
}

}  // namespace sacher::core
