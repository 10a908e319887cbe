#pragma once
// Agent checkpoints (private to the library): a header naming the algorithm, dims and network
// sizes, then each agent's entries by name, written atomically.
#include <torch/torch.h>

#include <string>
#include <vector>

#include "flat_update.h"
#include "networks.h"
#include "parameter_store.h"
#include "sacher/agents/agent.h"
#include "sacher/core/rng.h"

namespace sacher::agents::detail {

/// The entry name of critic j of `count` (SAC, DDPG and TD3 alike): `base` for a single critic,
/// base1 and base2 for twins ("critic1", "target_critic2").
inline std::string critic_entry(const std::string& base, size_t j, size_t count) {
  return count == 1 ? base : base + std::to_string(j + 1);
}

/// A checkpoint being written: a header naming the algorithm, dims and network sizes, then
/// the agent's entries; write() stores it atomically. Each agent lists its parts once, in a
/// checkpoint_parts(archive) template that save() runs on a writer and load() on a reader.
/// Format version 2 stores each optimiser as its steps and per-parameter moments (AdamMoments);
/// version 1 stored torch::optim::Adam's own archive, which the reader still reads.
class CheckpointWriter {
 public:
  CheckpointWriter(const std::string& algorithm, const AgentDims& dims, const AgentConfig& config);
  void module(const std::string& key, const torch::nn::Module& module);
  /// A stepped group's Adam under its optimiser key (its moments in the group's order).
  void adam(const ParameterGroup& group);
  void tensor(const std::string& key, const torch::Tensor& tensor);
  void generator(const std::string& key, const at::Generator& generator);
  void integer(const std::string& key, int64_t value);
  void number(const std::string& key, double value);
  void text(const std::string& key, const std::string& value);
  /// A list of numbers that may be empty (e.g. an exploration process's state), as float64.
  void numbers(const std::string& key, const std::vector<double>& values);
  void stats(const std::string& key, const UpdateStats& stats);
  void rng(const std::string& key, const core::Rng& rng) { text(key, core::rng_state(rng)); }
  void normalizer(const ObsNormalizer& normalizer) { normalizer.save(archive_); }
  torch::serialize::OutputArchive& archive() { return archive_; }
  /// Serialises to memory, then core::write_file_atomic(path); throws Error naming the path.
  void write(const std::string& path);

 private:
  torch::serialize::OutputArchive archive_;
};

/// A checkpoint being read: the constructor opens `path` and checks its header against the
/// agent (Error naming the file for an unreadable file, another algorithm, other dims or
/// other network sizes); every read throws Error naming the file and the entry.
class CheckpointReader {
 public:
  CheckpointReader(const std::string& path, const std::string& algorithm, const AgentDims& dims,
                   const AgentConfig& config);
  void module(const std::string& key, torch::nn::Module& module);
  /// Reads a stepped group's Adam from its optimiser key, in place (Error naming the file and
  /// the entry).
  void adam(ParameterGroup& group);
  /// The Adam moments stored under `key` for `params` (in the order they were written).
  AdamMoments adam_moments(const std::string& key, const std::vector<torch::Tensor>& params);
  /// Reads a tensor with the shape and dtype of `into` and copies it in (NoGradGuard).
  void tensor(const std::string& key, const torch::Tensor& into);
  void generator(const std::string& key, at::Generator& generator);
  int64_t integer(const std::string& key);
  double number(const std::string& key);
  std::string text(const std::string& key);
  UpdateStats stats(const std::string& key);
  /// The list numbers() wrote; empty when the checkpoint has no entry `key` (one written before
  /// the entry existed).
  void numbers(const std::string& key, std::vector<double>& into);
  // The same reads as the writer's calls, so one list of parts serves save and load.
  void integer(const std::string& key, int64_t& into) { into = integer(key); }
  void stats(const std::string& key, UpdateStats& into) { into = stats(key); }
  void rng(const std::string& key, core::Rng& into) { core::set_rng_state(into, text(key)); }
  void normalizer(ObsNormalizer& normalizer) { normalizer.load(archive_, path_); }
  torch::serialize::InputArchive& archive() { return archive_; }
  const std::string& path() const { return path_; }

 private:
  c10::IValue value(const std::string& key);

  std::string path_;
  int64_t version_ = 0;
  torch::serialize::InputArchive archive_;
};

}  // namespace sacher::agents::detail
