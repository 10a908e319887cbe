#include "sacher/core/rng.h"

#include <cmath>
#include <sstream>

#include "sacher/core/check.h"

namespace sacher::core {

uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

uint64_t fnv1a64(std::string_view text) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

uint64_t derive_seed(uint64_t trial_seed, std::string_view name) {
  return splitmix64(trial_seed ^ fnv1a64(name));
}

Rng make_rng(uint64_t trial_seed, std::string_view name) {
  return Rng(derive_seed(trial_seed, name));
}

std::string rng_state(const Rng& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

void set_rng_state(Rng& rng, const std::string& state) {
  std::istringstream in(state);
  Rng restored;
  in >> restored;
  SACHER_CHECK(!in.fail(), "malformed random generator state (" << state.size() << " characters)");
  rng = restored;
}

double normal01(Rng& rng) {
  // Box-Muller, one value per call: simple and reproducible across standard libraries.
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace sacher::core
