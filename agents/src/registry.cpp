// The algorithms' registration table and make_agent (agent.h): one entry per algorithm.
#include "agent_io.h"
#include "algorithms.h"
#include "sacher/core/check.h"

namespace sacher::agents {

const std::vector<AlgorithmEntry>& algorithm_registry() {
  static const std::vector<AlgorithmEntry> table = {
      {"sac",
       "soft actor-critic (Haarnoja et al. 2018; paper Sec. 2.1, eqs. 2-6), learned temperature",
       [](const AgentConfig& c, const AgentDims& d, uint64_t seed) {
         return std::make_unique<SacAgent>(c, d, seed);
       }},
      {"ddpg",
       "deep deterministic policy gradient (Lillicrap et al. 2016): TD3 with one critic and no "
       "target smoothing",
       [](const AgentConfig& c, const AgentDims& d, uint64_t seed) {
         return std::make_unique<DeterministicAgent>(DeterministicRule::ddpg(), c, d, seed);
       }},
      {"td3",
       "twin delayed DDPG (Fujimoto et al. 2018): twin critics, target smoothing, delayed actor",
       [](const AgentConfig& c, const AgentDims& d, uint64_t seed) {
         return std::make_unique<DeterministicAgent>(DeterministicRule::td3(), c, d, seed);
       }},
  };
  return table;
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const auto& entry : algorithm_registry()) names.push_back(entry.name);
  return names;
}

std::unique_ptr<Agent> make_agent(const AgentConfig& config, const AgentDims& dims,
                                  uint64_t trial_seed) {
  check_agent_config(config);
  detail::check_dims(dims);
  for (const auto& entry : algorithm_registry())
    if (entry.name == config.algorithm) return entry.make(config, dims, trial_seed);
  SACHER_CHECK(false, "agent.algorithm: no algorithm '" << config.algorithm << "' is registered");
}

}  // namespace sacher::agents
