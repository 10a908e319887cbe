#pragma once
// Seeded random streams. Every random stream of a trial is derived from the one trial seed:
//   stream_seed = splitmix64(trial_seed XOR fnv1a64(stream_name))
// so adding a stream never shifts another, and the same (seed, name) always gives the same
// numbers. Names in use: "env" (training episodes), "sampler" (replay batches and HER goals),
// "torch" (network initialisation and policy noise), "exploration" (DDPG noise).
// The evaluation tasks use their own seed (evaluation.seed), shared by all trials.
#include <cstdint>
#include <random>
#include <string>
#include <string_view>

namespace sacher::core {

/// The generator used everywhere: 64-bit Mersenne twister, state saved as text.
using Rng = std::mt19937_64;

/// SplitMix64 finaliser: a bijective 64-bit mix.
uint64_t splitmix64(uint64_t x);
/// FNV-1a 64-bit hash of a name.
uint64_t fnv1a64(std::string_view text);
/// The seed of stream `name` of the trial seeded with `trial_seed` (formula above).
uint64_t derive_seed(uint64_t trial_seed, std::string_view name);
/// A generator for stream `name` of `trial_seed`.
Rng make_rng(uint64_t trial_seed, std::string_view name);

/// The full generator state as text (for checkpoints).
std::string rng_state(const Rng& rng);
/// Restores a state written by rng_state; throws Error on malformed text.
void set_rng_state(Rng& rng, const std::string& state);

/// Uniform double in [0, 1) with 53 random bits (same on every platform, unlike
/// std::uniform_real_distribution).
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
/// Uniform double in [lo, hi).
inline double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }
/// Uniform integer in [0, n) by Lemire's multiply-shift (n > 0; bias < n / 2^64).
__extension__ typedef unsigned __int128 Uint128;
inline uint64_t uniform_index(Rng& rng, uint64_t n) {
  return static_cast<uint64_t>((static_cast<Uint128>(rng()) * n) >> 64);
}
/// Standard normal by Box-Muller (platform-independent).
double normal01(Rng& rng);

}  // namespace sacher::core
