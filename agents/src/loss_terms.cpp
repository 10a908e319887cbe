#include "loss_terms.h"

namespace sacher::agents {

std::vector<std::unique_ptr<CriticTerm>> critic_terms(const AgentConfig& config) {
  std::vector<std::unique_ptr<CriticTerm>> terms;
  if (config.sac.cql_weight > 0) terms.push_back(make_cql_penalty(config));
  return terms;
}

std::vector<std::unique_ptr<ActorTerm>> actor_terms(const AgentConfig& config) {
  std::vector<std::unique_ptr<ActorTerm>> terms;
  if (config.action_penalty > 0) terms.push_back(make_action_penalty(config));
  return terms;
}

}  // namespace sacher::agents
