#pragma once
// Input preparation shared by the updates (flat_update.h); private to the library.
#include <cstdint>

#include "networks.h"
#include "sacher/core/replay.h"

namespace sacher::agents::detail {

/// out[i * out_stride + k] = the normaliser's value of x[i * dim + k] (x itself when disabled);
/// x: [rows, dim] row-major.
void normalized_rows(const float* x, int64_t rows, int64_t dim, const ObsNormalizer& normalizer,
                     float* out, int64_t out_stride);
/// The critic inputs of a batch: in = [normalised obs_goal, action] and the first D columns of
/// next_in = normalised next_obs_goal; both [B, D + A].
void critic_inputs(const core::Batch& batch, const ObsNormalizer& normalizer, float* in,
                   float* next_in);

}  // namespace sacher::agents::detail
